#version 450 core
// Soft studio lighting for figures: directional lights fixed to the camera, a sky/ground
// ambient term and a gentle highlight from the key light. Lighting is computed in linear RGB
// with gamma 2 (the base colour arrives squared from the CPU; the output is its square root:
// within a few levels of sRGB's 2.2 and far cheaper on llvmpipe than pow). The output is
// premultiplied by alpha (blending is ONE, ONE_MINUS_SRC_ALPHA).
in vec3 v_position;
in vec3 v_normal;

const int k_max_lights = 4;
uniform vec3 u_base;   // linear colour: the sRGB colour squared
uniform float u_alpha;  // straight alpha
uniform int u_light_count;  // the first light is the key light, which makes the highlight
uniform vec3 u_light_direction[k_max_lights];  // camera space, towards the light, unit
uniform float u_light_intensity[k_max_lights];
uniform float u_ambient;

out vec4 o_color;

void main() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;  // the inside of open or translucent shapes

  // Hemisphere ambient: brighter from above the screen, darker from below.
  float diffuse = u_ambient * (0.8 + 0.2 * n.y);
  for (int i = 0; i < u_light_count; ++i) {
    diffuse += u_light_intensity[i] * max(dot(n, u_light_direction[i]), 0.0);
  }
  // Blinn-Phong highlight (cos^32 by repeated squaring) from the key light.
  vec3 h = normalize(u_light_direction[0] + normalize(-v_position));
  float s = max(dot(n, h), 0.0);
  s *= s; s *= s; s *= s; s *= s; s *= s;
  vec3 light = u_base * diffuse + vec3(0.18 * u_light_intensity[0]) * s;
  o_color = vec4(sqrt(clamp(light, 0.0, 1.0)) * u_alpha, u_alpha);
}
