#version 330 core
// A wall band: a pixel rectangle covered by two triangles (triangle strip of 4 vertices).
uniform vec4 u_rect;       // x0, y0, x1, y1 in pixels, bottom-left origin
uniform vec2 u_viewport;
void main() {
    vec2 t = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1));
    vec2 px = mix(u_rect.xy, u_rect.zw, t);
    gl_Position = vec4(px / u_viewport * 2.0 - 1.0, 0.0, 1.0);
}
