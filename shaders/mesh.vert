#version 450 core
// Lit meshes: positions and normals to camera space.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;

uniform mat4 u_model;
uniform mat3 u_normal_matrix;  // inverse transpose of view * model (non-uniform scales)
uniform mat4 u_view;
uniform mat4 u_projection;
// Coincident geometry (scene/coincidence.hpp): the depth of a point moved this far towards the
// eye along its view ray (camera space; 0 for all but a later one of coincident primitives).
uniform float u_depth_bias;

out vec3 v_position;  // camera space
out vec3 v_normal;    // camera space

void main() {
  vec4 p = u_view * u_model * vec4(a_position, 1.0);
  v_position = p.xyz;
  v_normal = u_normal_matrix * a_normal;
  gl_Position = u_projection * p;
  if (u_depth_bias != 0.0) {
    // Only z changes, so coverage is exactly the unbiased one. Perspective (P[3][3] = 0):
    // p (1 + b / z) lies on the same ray with z + b; orthographic: z + b.
    vec3 q = u_projection[3][3] == 0.0 ? p.xyz * (1.0 + u_depth_bias / p.z)
                                       : p.xyz + vec3(0.0, 0.0, u_depth_bias);
    vec4 c = u_projection * vec4(q, 1.0);
    gl_Position.z = c.z / c.w * gl_Position.w;
  }
}
