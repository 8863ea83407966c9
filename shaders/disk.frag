#version 330 core
// Disk with an anti-aliased edge (coverage from the distance to the rim) and, unless the disk is
// tiny, a darker one-pixel outline so that touching disks and pale colours stay readable. A ring
// disk (v_ring = 1: a species shown only by its outline) keeps a rim of its colour (1.5 px, a tenth of the radius on large disks).
in vec2 v_local_px;
in float v_radius_px;
in vec4 v_colour;
in float v_ring;
uniform float u_outline_px;  // outline width: the frame's ui scale (1 px at 1280x720, 6 at 8192 px)
out vec4 frag;

void main() {
    float d = length(v_local_px);
    float coverage = clamp(v_radius_px - d + 0.5, 0.0, 1.0);
    if (coverage <= 0.0) discard;
    if (v_ring > 0.5) {
        float inner = clamp(d - (v_radius_px - max(1.5 * u_outline_px, 0.1 * v_radius_px)) + 0.5, 0.0, 1.0);  // 0 inside the rim
        if (inner <= 0.0) discard;
        frag = vec4(v_colour.rgb, v_colour.a * coverage * inner);
        return;
    }
    vec3 rgb = v_colour.rgb;
    if (v_radius_px >= 1.5) {
        // An outline of u_outline_px (at most a fifth of the radius), its inner edge a pixel soft.
        float w = max(1.0, min(u_outline_px, 0.2 * v_radius_px));
        float rim = smoothstep(v_radius_px - 0.75 - w, v_radius_px + 0.25 - w, d);
        rgb = mix(rgb, rgb * 0.45, rim);
    }
    frag = vec4(rgb, v_colour.a * coverage);
}
