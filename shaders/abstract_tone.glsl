// The tone abstraction's result at a pixel of the output (passes/tone_abstraction.h): the reduced-resolution
// abstracted intensity upsampled bilinearly, each of the four texels weighted also by whether it covers
// any surface and by how close its own intensity is to this pixel's (the edge-stop of the blur,
// edge_stop.glsl): a joint bilateral upsampling (Kopf, Cohen, Lischinski, Uyttendaele, SIGGRAPH 2007), so
// a silhouette or a step of tone is as sharp as the G-buffer, not as the reduced-resolution blur. Where no
// texel qualifies (a sliver of surface between background texels) the pixel keeps its own intensity.
// Needs: abstractTone (binding), pc (CharcoalPushConstants), edge_stop.glsl, shared/abstraction_params.h.
float abstractedIntensity(ivec2 pixel, float own) {
    const int scale = int(kAbstractionDownsample);
    ivec2 last = (ivec2(pc.frame.yz) + scale - 1) / scale - 1;
    // Texel t's centre is output pixel (scale t)'s: the position of this pixel in texels.
    vec2 at = vec2(pixel) * (1.0 / float(scale));
    ivec2 base = ivec2(floor(at));
    vec2 f = at - vec2(base);
    float sum = 0.0, weights = 0.0;
    for (int j = 0; j <= 1; ++j)
        for (int i = 0; i <= 1; ++i) {
            ivec2 t = clamp(base + ivec2(i, j), ivec2(0), last);
            vec2 texel = texelFetch(abstractTone, t, 0).rg;
            if (texel.g < 0.0) continue;
            float bilinear = (i == 0 ? 1.0 - f.x : f.x) * (j == 0 ? 1.0 - f.y : f.y);
            float w = bilinear * rangeWeight(texel.g - own, pc.abstraction.w);
            sum += w * texel.r;
            weights += w;
        }
    return weights > 1e-4 ? sum / weights : own;
}
