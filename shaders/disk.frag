#version 330 core
// Disk with an anti-aliased edge (coverage from the distance to the rim) and, unless the disk is
// tiny, a darker one-pixel outline so that touching disks and pale colours stay readable.
in vec2 v_local_px;
in float v_radius_px;
in vec4 v_colour;
out vec4 frag;

void main() {
    float d = length(v_local_px);
    float coverage = clamp(v_radius_px - d + 0.5, 0.0, 1.0);
    if (coverage <= 0.0) discard;
    vec3 rgb = v_colour.rgb;
    if (v_radius_px >= 1.5) {
        float rim = smoothstep(v_radius_px - 1.75, v_radius_px - 0.75, d);
        rgb = mix(rgb, rgb * 0.45, rim);
    }
    frag = vec4(rgb, v_colour.a * coverage);
}
