#version 450 core
// Dear ImGui's vertices (pixel position, atlas coordinate, colour) in the image's pixel space:
// x right and y down from the top-left corner, mapped to clip space.
layout(location = 0) in vec2 a_position;
layout(location = 1) in vec2 a_uv;
layout(location = 2) in vec4 a_color;  // straight alpha, from RGBA8

uniform vec2 u_size;  // image width and height in pixels

out vec2 v_uv;
out vec4 v_color;

void main() {
  v_uv = a_uv;
  v_color = a_color;
  gl_Position = vec4(2.0 * a_position.x / u_size.x - 1.0, 1.0 - 2.0 * a_position.y / u_size.y, 0.0, 1.0);
}
