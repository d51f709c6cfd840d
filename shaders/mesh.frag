#version 450 core
// Soft studio lighting for figures: directional lights fixed to the camera, a sky/ground
// ambient term and a gentle Blinn-Phong highlight. Lighting is computed in linear RGB; the
// output is sRGB, premultiplied by alpha (blending is ONE, ONE_MINUS_SRC_ALPHA).
in vec3 v_position;
in vec3 v_normal;

const int k_max_lights = 4;
uniform vec4 u_color;  // sRGB, straight alpha
uniform int u_light_count;
uniform vec3 u_light_direction[k_max_lights];  // camera space, towards the light, unit
uniform float u_light_intensity[k_max_lights];
uniform float u_ambient;

out vec4 o_color;

vec3 to_linear(vec3 c) { return pow(c, vec3(2.2)); }
vec3 to_srgb(vec3 c) { return pow(clamp(c, 0.0, 1.0), vec3(1.0 / 2.2)); }

void main() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;  // the inside of open or translucent shapes
  vec3 v = normalize(-v_position);
  vec3 base = to_linear(u_color.rgb);

  // Hemisphere ambient: brighter from above the screen, darker from below.
  vec3 light = base * u_ambient * (0.8 + 0.2 * n.y);
  for (int i = 0; i < u_light_count; ++i) {
    vec3 l = u_light_direction[i];
    float diffuse = max(dot(n, l), 0.0);
    float specular = pow(max(dot(n, normalize(l + v)), 0.0), 40.0) * step(0.0, dot(n, l));
    light += u_light_intensity[i] * (base * diffuse + vec3(0.18) * specular);
  }
  o_color = vec4(to_srgb(light) * u_color.a, u_color.a);
}
