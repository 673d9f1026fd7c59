// The tone abstraction's result at a pixel of the output (passes/tone_abstraction.h): the reduced-resolution
// abstracted intensity upsampled bilinearly, each of the four texels weighted also by whether it covers
// any surface and by how close its own intensity and normal are to this pixel's (the edge-stops of the
// blur, edge_stop.glsl): a joint bilateral upsampling (Kopf, Cohen, Lischinski, Uyttendaele, SIGGRAPH 2007), so
// a silhouette or a step of tone is as sharp as the G-buffer, not as the reduced-resolution blur. Where no
// texel qualifies (a sliver of surface between background texels) the pixel keeps its own intensity.
// Needs: abstractTone (binding), pc (CharcoalPushConstants), edge_stop.glsl, shared/abstraction_params.h.
struct AbstractTone {
    float intensity;
    vec2 gradient; // of the abstracted intensity, per output pixel: the form's isophotes for the marks
};

AbstractTone abstractedTone(ivec2 pixel, float own, vec3 ownNormal) {
    const int scale = int(kAbstractionDownsample);
    ivec2 last = (ivec2(pc.frame.yz) + scale - 1) / scale - 1;
    // Texel t's centre is output pixel (scale t)'s: the position of this pixel in texels.
    vec2 at = vec2(pixel) * (1.0 / float(scale));
    ivec2 base = ivec2(floor(at));
    vec2 f = at - vec2(base);
    float sum = 0.0, weights = 0.0;
    vec4 corner[4];
    bool allCovered = true;
    for (int j = 0; j <= 1; ++j)
        for (int i = 0; i <= 1; ++i) {
            ivec2 t = clamp(base + ivec2(i, j), ivec2(0), last);
            vec4 texel = texelFetch(abstractTone, t, 0);
            corner[j * 2 + i] = texel;
            if (texel.g < 0.0) {
                allCovered = false;
                continue;
            }
            float bilinear = (i == 0 ? 1.0 - f.x : f.x) * (j == 0 ? 1.0 - f.y : f.y);
            // The tone's edge-stop at a quarter of the blur's (sigma_r twice as wide): a step of tone a
            // third of the range wide still keeps 90 % of its weight apart, but the pixel's own value no
            // longer picks out texels as noisy as itself (a path-traced render's shadows).
            float w = bilinear * rangeWeight(texel.g - own, 0.25 * pc.abstraction.w) *
                      normalWeight(ownNormal, decodeOctahedralNormal(texel.ba));
            sum += w * texel.r;
            weights += w;
        }
    AbstractTone tone;
    tone.intensity = weights > 1e-4 ? sum / weights : own;
    // The bilinear interpolation's own derivative (the texels are kAbstractionDownsample pixels apart):
    // smooth at the blur's scale, where a pixel's quad derivatives would carry its noise. None at the
    // silhouette, where a texel is off the surface.
    tone.gradient = vec2(0.0);
    if (allCovered) {
        float dx = mix(corner[1].r - corner[0].r, corner[3].r - corner[2].r, f.y);
        float dy = mix(corner[2].r - corner[0].r, corner[3].r - corner[1].r, f.x);
        tone.gradient = vec2(dx, dy) * (1.0 / float(scale));
    }
    return tone;
}
