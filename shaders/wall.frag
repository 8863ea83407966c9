#version 330 core
// Walls are drawn so that their kind can be told at a glance:
//   0 vibrating (sawtooth): orange band whose teeth point into the box;
//   1 thermal: red and pink diagonal hatching;
//   2 elastic: plain grey band;
//   3 periodic: a dashed grey line at the box edge;
//   4 sinusoidal (moving, finite amplitude): blue band with a wavy edge, drawn where the wall is now.
uniform vec4 u_rect;
uniform int u_kind;
uniform float u_inward;    // +1: the box lies above the band (bottom wall), -1: below (top wall)
out vec4 frag;

void main() {
    float thickness = u_rect.w - u_rect.y;
    float u = gl_FragCoord.x - u_rect.x;
    // v: distance from the box edge, growing away from the box.
    float v = u_inward > 0.0 ? (u_rect.w - gl_FragCoord.y) : (gl_FragCoord.y - u_rect.y);
    if (u_kind == 0) {
        float teeth = 0.6 * thickness;
        float period = 1.2 * thickness;
        if (v < teeth && v < teeth * (1.0 - fract(u / period))) discard;
        frag = vec4(0.85, 0.45, 0.10, 1.0);
    } else if (u_kind == 1) {
        bool stripe = fract((u + v) / 8.0) < 0.5;
        frag = stripe ? vec4(0.75, 0.13, 0.13, 1.0) : vec4(0.97, 0.72, 0.72, 1.0);
    } else if (u_kind == 2) {
        frag = vec4(0.35, 0.35, 0.38, 1.0);
    } else if (u_kind == 4) {
        float wave = 0.6 * thickness * (0.5 + 0.5 * sin(6.2831853 * u / (2.0 * thickness)));
        if (v < wave) discard;
        frag = vec4(0.16, 0.42, 0.72, 1.0);
    } else {
        if (v > 2.0 || fract(u / 10.0) > 0.5) discard;
        frag = vec4(0.45, 0.45, 0.45, 1.0);
    }
}
