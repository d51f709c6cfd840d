#version 450 core
// Glyph coverage from the one-channel font atlas times the vertex colour. Blending is
// (SRC_ALPHA, ONE_MINUS_SRC_ALPHA) for colour and (ONE, ONE_MINUS_SRC_ALPHA) for alpha, so the
// premultiplied frame stays premultiplied.
in vec2 v_uv;
in vec4 v_color;

uniform sampler2D u_atlas;
uniform bool u_image;  // an RGBA picture (the viewer's figure) instead of glyph coverage

out vec4 o_color;

void main() {
  vec4 t = texture(u_atlas, v_uv);
  o_color = u_image ? t : vec4(v_color.rgb, v_color.a * t.r);
}
