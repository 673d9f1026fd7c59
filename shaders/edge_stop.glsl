// The tone abstraction's edge-stop (tone_abstraction_rows.frag, tone_abstraction_columns.frag): a Gaussian
// of a neighbour's tone difference, exp(-step^2 / (2 sigma_r^2)); `inverseTwoSigma2` is 1 / (2 sigma_r^2).
// A kernel without a tail (Tukey's biweight) was tried: it keeps a step sharper but it also keeps the
// bunny's ripples, whose shading differs by more than half the tone range within a few pixels (18 % of the
// shading's high-frequency energy removed at the default, against 71 % with this Gaussian).
float rangeWeight(float step, float inverseTwoSigma2) {
    return exp(-step * step * inverseTwoSigma2);
}
