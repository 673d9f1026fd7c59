// The coherent grain (GrainModel::Coherent, docs/grain.md): the grain of the article made to hold still.
// Included by charcoal.frag, which declares grainNoise, toneCurve and the push constants (smooth_uv.glsl before).
//
//  * On the surface: a noise field anchored on the surface UV, so it moves with the surface.
//  * Its size on screen kept: of the octaves p, p/2, p/4... of the field, the two whose texels are nearest
//    the wanted screen size are blended by the log2 of the UV's screen footprint (Benard et al. 2009's
//    infinite zoom), so the grain neither magnifies into swirls close up nor minifies into static far away;
//    the noise is never minified, so it never aliases and needs no mips.
//  * The field stays grain: Gaussian fields blended with weights renormalised to unit variance are Gaussian
//    again (Heitz and Neyret's variance-preserving blend), so the mix of two octaves has the contrast of
//    one.
//  * Nested by tone: ink lands where the field is below the tone's threshold, so a darker tone only adds
//    grains (tonal art maps' nesting, Praun et al. 2001) and a small tone change flips only the few pixels
//    at the threshold. The thresholds and the ink's depth per tone are the tone curve
//    (shaders/tone_curve.frag): their mean is the classic grain's, so both models draw the same tones.

// A standard-normal value of field `channel` (0: R, 1: G) at texel coordinates q (level 0: the octave
// choice keeps it magnified, so no derivatives or mip selection are needed), bilinear between its four
// texels by hand and wrapped as the field tiles: llvmpipe's filtered lookup costs more (docs/performance.md).
float gaussianField(vec2 q, float channel) {
    vec2 t = q - 0.5;
    vec2 cell = floor(t);
    vec2 f = t - cell;
    const int wrap = int(kGrainNoiseSize) - 1;
    ivec2 i = ivec2(cell) & wrap, j = (i + 1) & wrap;
    vec2 texel = mix(mix(texelFetch(grainNoise, i, 0).rg, texelFetch(grainNoise, ivec2(j.x, i.y), 0).rg, f.x),
                     mix(texelFetch(grainNoise, ivec2(i.x, j.y), 0).rg, texelFetch(grainNoise, j, 0).rg, f.x), f.y);
    float stored = channel < 0.5 ? texel.r : texel.g;
    return (stored * 255.0 - float(kGrainNoiseZero)) * (1.0 / float(kGrainNoiseStepsPerSigma));
}

// The squared texels of the field per screen pixel: the larger of the two axes (a floor at a grazing angle
// blurs along the compressed axis rather than alias), from the axes whose 2x2-quad neighbour is on the
// surface too (across a silhouette the anchor jumps to the background's).
float squaredFootprint(float fx, float fy, float coverage) {
    bool xAcross = dFdxFine(coverage) != 0.0, yAcross = dFdyFine(coverage) != 0.0;
    if (xAcross && yAcross) return min(fx, fy);
    if (xAcross) return fy;
    if (yAcross) return fx;
    return max(fx, fy);
}

// 2^-k for a whole k in [-126, 126], from the float's exponent bits: no exp2 per pixel.
float exp2Negative(float k) {
    return uintBitsToFloat(uint(127 - int(k)) << 23);
}

// The octave whose texels measure the wanted screen size: scale 2^-k with 2^k = footprint * size, split into
// the whole octave k0 (its scale s0 = 2^-k0) and the blend t towards the next.
struct Octaves {
    float k0, t, s0;
};

Octaves octavesFor(float footprint2) {
    float k = clamp(0.5 * log2(max(footprint2 * pc.grain.y, 1e-30)), -pc.grain.z, pc.grain.z);
    Octaves o;
    o.k0 = floor(k);
    o.t = k - o.k0;
    o.s0 = exp2Negative(o.k0);
    return o;
}

// The field at texel coordinates p: the two octaves blended, renormalised to unit variance. Each octave has
// its own field (alternating channels) and offset, so neighbours are independent; the offsets depend on
// the octave only, so an octave keeps its grains as the blend moves between octaves.
float octaveField(vec2 p, Octaves o) {
    float c0 = mod(o.k0, 2.0), c1 = 1.0 - c0;
    vec2 q0 = p * o.s0 + fract(vec2(kR2StepX, kR2StepY) * o.k0) * 256.0;
    vec2 q1 = p * (0.5 * o.s0) + fract(vec2(kR2StepX, kR2StepY) * (o.k0 + 1.0)) * 256.0;
    float w0 = 1.0 - o.t, w1 = o.t;
    return (w0 * gaussianField(q0, c0) + w1 * gaussianField(q1, c1)) * inversesqrt(w0 * w0 + w1 * w1);
}

// Paper (1) or ink (1 - depth) for the field's value g at the enhanced tone. The paper's tooth takes part
// in where the ink lands: charcoal catches on the ridges of the page first and fills its valleys as the
// tone darkens (Sousa and Buchanan's graphite on paper; Curtis's paper height), so the threshold field is
// the surface's grain and the page's height (in standard deviations, ridges lower so they ink first)
// blended variance-preserving by the tooth.
float grainOfField(float g, float enhanced, ivec2 pixel) {
    float tooth = pc.tone.w;
    if (tooth > 0.0) {
        float ridge = imageLoad(paperHeight, pixel).r;
        g = ((1.0 - tooth) * g - tooth * ridge) * inversesqrt((1.0 - tooth) * (1.0 - tooth) + tooth * tooth);
    }
#ifdef CHARCOAL_BENCH_WITHOUT_TONE_CURVE
    vec2 curve = vec2(enhanced * 4.0 - 2.0, 1.0 - enhanced);
#else
    // Linear between the two texels about the tone, by hand: llvmpipe filters a float texture on its slow
    // path, and two point fetches and a mix cost 6 ms less at 1080p (docs/performance.md) for the same
    // curve (one pixel of the bunny at 800x600 moved by one code).
    float at = clamp(enhanced, 0.0, 1.0) * float(kToneCurveSize - 1u);
    int i0 = min(int(at), int(kToneCurveSize) - 2);
    vec2 curve = mix(texelFetch(toneCurve, ivec2(i0, 0), 0).rg, texelFetch(toneCurve, ivec2(i0 + 1, 0), 0).rg,
                     at - float(i0));
#endif
    // A soft threshold: at least a pixel's worth of the field's change wide, so grain edges antialias and
    // move smoothly under sub-pixel motion.
    float softness = max(0.15, 0.75 * fwidth(g));
    return 1.0 - curve.y * (1.0 - smoothstep(curve.x - softness, curve.x + softness, g));
}

// The grain anchored on the surface UV (smooth_uv.glsl).
float coherentGrain(SmoothUv anchorUv, float enhanced, float coverage, ivec2 pixel) {
#ifdef CHARCOAL_BENCH_WITHOUT_GRAIN_NOISE
    float g = fract(anchorUv.uv.x * 61.0 + anchorUv.uv.y * 37.0) * 4.0 - 2.0;
#else
    vec2 p = anchorUv.uv * pc.grain.x; // grain-noise texels
    vec2 dx = anchorUv.dx * pc.grain.x, dy = anchorUv.dy * pc.grain.x;
    float g = octaveField(p, octavesFor(squaredFootprint(dot(dx, dx), dot(dy, dy), coverage)));
#endif
    return grainOfField(g, enhanced, pixel);
}

// The grain anchored on a surface position, triplanar: the field on the three axis planes, weighted by the
// position's own geometric normal (so no normal, and no space for it, is needed), blended with the weights
// renormalised to unit variance as the octaves are. Planes of negligible weight are not sampled.
float coherentGrainOnPosition(vec3 position, float enhanced, float coverage, ivec2 pixel) {
    vec3 p = position * pc.grain.x; // grain-noise texels
    vec3 dx = dFdxFine(p), dy = dFdyFine(p);
    Octaves o = octavesFor(squaredFootprint(dot(dx, dx), dot(dy, dy), coverage));
    vec3 n = quadCrossesSilhouette(coverage) ? vec3(1.0) : abs(cross(dx, dy));
    vec3 w = n / max(max(n.x, n.y), max(n.z, 1e-30));
    w = w * w;
    w = w * w; // sharp: one plane over most of a surface, a short blend where the dominant axis changes
    w /= w.x + w.y + w.z;
    float g = 0.0;
    if (w.x > 0.01) g += w.x * octaveField(p.yz, o);
    if (w.y > 0.01) g += w.y * octaveField(p.zx, o);
    if (w.z > 0.01) g += w.z * octaveField(p.xy, o);
    g *= inversesqrt(dot(w, w));
    return grainOfField(g, enhanced, pixel);
}
