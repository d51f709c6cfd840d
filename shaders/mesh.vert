#version 450 core
// Lit meshes: positions and normals to camera space.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;

uniform mat4 u_model;
uniform mat3 u_normal_matrix;  // inverse transpose of view * model (non-uniform scales)
uniform mat4 u_view;
uniform mat4 u_projection;

out vec3 v_position;  // camera space
out vec3 v_normal;    // camera space

void main() {
  vec4 p = u_view * u_model * vec4(a_position, 1.0);
  v_position = p.xyz;
  v_normal = u_normal_matrix * a_normal;
  gl_Position = u_projection * p;
}
