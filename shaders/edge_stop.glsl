// The tone abstraction's edge-stops (tone_abstraction_rows.frag, tone_abstraction_columns.frag,
// abstract_tone.glsl). The tone's: a Gaussian
// of a neighbour's tone difference, exp(-step^2 / (2 sigma_r^2)); `inverseTwoSigma2` is 1 / (2 sigma_r^2).
// A kernel without a tail (Tukey's biweight) was tried: it keeps a step sharper but it also keeps the
// bunny's ripples, whose shading differs by more than half the tone range within a few pixels (18 % of the
// shading's high-frequency energy removed at the default, against 71 % with this Gaussian).
float rangeWeight(float step, float inverseTwoSigma2) {
    return exp(-step * step * inverseTwoSigma2);
}

// The form's edge-stops (Params::abstraction keeps features, docs/drawing.md): a neighbour across a fold of
// the surface (its normal turned from this pixel's) or across a step in depth takes little part, so an eye's
// rim or a crease stays sharp while the shading's ripples blur. Gaussians of 1 - cos(angle) (45 degrees
// weighs 1/2, 60 degrees 0.3, 90 degrees 0.09: a scanned mesh's bumps still blur) and of the relative depth
// step (sigma 0.05).
float normalWeight(vec3 a, vec3 b) {
    if (dot(a, a) == 0.0 || dot(b, b) == 0.0) return 1.0; // a G-buffer without normals
    float fold = 1.0 - clamp(dot(a, b), -1.0, 1.0);
    return exp(-fold * (1.0 / 0.42));
}
float depthWeight(float a, float b) {
    if (a <= 0.0 || b <= 0.0) return 1.0; // no depth
    float step = (b - a) / min(a, b);
    return exp(-step * step * (1.0 / (2.0 * 0.05 * 0.05)));
}

// A unit normal in two numbers (octahedral, Cigolle et al. 2014) for the abstraction's images, and back.
vec2 encodeOctahedral(vec3 n) {
    n /= abs(n.x) + abs(n.y) + abs(n.z);
    vec2 e = n.xy;
    if (n.z < 0.0) e = (1.0 - abs(e.yx)) * vec2(e.x >= 0.0 ? 1.0 : -1.0, e.y >= 0.0 ? 1.0 : -1.0);
    return e;
}
vec3 decodeOctahedralNormal(vec2 e) {
    vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
    if (n.z < 0.0) n.xy = (1.0 - abs(n.yx)) * vec2(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0);
    return normalize(n);
}
