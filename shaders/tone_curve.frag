#version 460
// The coherent grain's tone curve, one texel per enhanced tone E = x / 255 (shaders/shared/tone_curve_params.h):
//   R: the threshold in the Gaussian grain field below which ink lands, Phi^-1(inked(E));
//   G: the depth of that ink.
// The grain's mean tone at E is the classic grain's, 1 - inked * depth (grain_coherent.glsl explains it).
#extension GL_GOOGLE_include_directive : require
#include "shared/tone_curve_params.h"

layout(push_constant) uniform Push { ToneCurvePushConstants pc; };

layout(location = 0) out vec2 outCurve;

// Mean tone of the article's contrast-enhanced noise at row v: spots crowd by the density p(v) of
// y = x^alpha, and each row's tone is exp(-k p(v)); k = 0.40 fits the generated texture at alpha 0.5, 1, 2
// and 4.5 (textures/noise_textures.cpp). Rows past v = 1 are the sampler's white border, which the classic
// lookups reach over the last vScale of tone (0.05, the article's): the grain fades to bare paper there
// (closure).
float classicMeanTone(float enhanced, float alpha, float vScale) { // vScale: the classic default
    float v = max(enhanced, 1e-4);
    float density = pow(v, 1.0 / alpha - 1.0) / alpha;
    float row = exp(-0.40 * density);
    float fade = vScale > 0.0 ? clamp((enhanced - (1.0 - vScale)) / vScale, 0.0, 1.0) : step(1.0, enhanced);
    return mix(row, 1.0, fade);
}

// The standard normal quantile, to within 4.5e-4 (Abramowitz and Stegun 26.2.23); +-8 at the ends.
float normalQuantile(float p) {
    if (p <= 0.0) return -8.0;
    if (p >= 1.0) return 8.0;
    float q = min(p, 1.0 - p);
    float t = sqrt(-2.0 * log(q));
    float x = t - (2.515517 + t * (0.802853 + t * 0.010328)) / (1.0 + t * (1.432788 + t * (0.189269 + t * 0.001308)));
    return p < 0.5 ? -x : x;
}

void main() {
    float enhanced = floor(gl_FragCoord.x) / float(kToneCurveSize - 1u);
    // Charcoal deposits as pressure rises: light tones are a faint veil broken by the paper, dark tones
    // dense ink broken by specks of paper. The darkening D = 1 - mean splits into the grains' coverage
    // c = D^(0.2 + 0.6 D) and their depth D / c, so the mean tone is the classic grain's. Both grow with D
    // (their derivatives are positive on (0, 1]), so the grains of a lighter tone stay, only deepening, in a
    // darker one. The split puts the grain's contrast, depth * sqrt(c (1 - c)), in the darks: 0.09 at
    // D = 0.1, 0.32 at D = 0.5, as the article's grain is "much more visible in the darker areas".
    float darkening = max(1.0 - classicMeanTone(enhanced, pc.tone.x, 0.05), 0.0);
    float coverage = pow(darkening, 0.2 + 0.6 * darkening);
    float depth = coverage > 0.0 ? darkening / coverage : 0.0;
    outCurve = vec2(normalQuantile(coverage), depth);
}
