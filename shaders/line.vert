#version 330 core
// Line segments in box coordinates (velocity arrows, trails), same mapping as disk.vert.
layout(location = 0) in vec2 a_pos;
layout(location = 1) in vec4 a_colour;
uniform vec2 u_origin;
uniform float u_scale;
uniform vec2 u_viewport;
out vec4 v_colour;
void main() {
    vec2 px = u_origin + a_pos * u_scale;
    gl_Position = vec4(px / u_viewport * 2.0 - 1.0, 0.0, 1.0);
    v_colour = a_colour;
}
