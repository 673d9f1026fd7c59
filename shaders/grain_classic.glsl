// The article's grain (GrainModel::Classic), step by step: random values at the surface UV index the rows of
// the contrast-enhanced noise, around the row of the enhanced intensity. Included by charcoal.frag, which
// declares randomNoise, contrastNoise and the push constants.

float classicGrain(vec2 surfaceUv, float enhanced) {
    // 3. Random values at the surface UV. White noise needs no prefilter: any subsampling of it is still
    // white noise, while mip averaging would collapse it to 0.5 and let the structure of the enhanced
    // noise show as contours of the intensity, the artefact the random offsets exist to prevent.
#ifdef CHARCOAL_BENCH_WITHOUT_RANDOM_NOISE
    vec4 rnd = vec4(fract(surfaceUv * 7.0), 0.5, 0.5);
#else
    vec4 rnd = textureLod(randomNoise, surfaceUv * pc.noise.z, 0.0);
#endif
    // 4. The enhanced noise, indexed by the enhanced intensity plus the random offsets. Its footprint is
    // the intensity's screen gradient only: the random offsets decorrelate neighbours, they are not a
    // footprint, and letting them pick the mip level would blur the grain away.
    vec2 lookup = vec2(rnd.x * pc.noise.x, enhanced + rnd.y * pc.noise.y);
#ifdef CHARCOAL_BENCH_WITHOUT_CONTRAST_NOISE
    return fract(lookup.x + lookup.y);
#else
    return textureGrad(contrastNoise, lookup, vec2(0.0, dFdx(enhanced)), vec2(0.0, dFdy(enhanced))).r;
#endif
}
