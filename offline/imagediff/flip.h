// offline/imagediff/flip.h — LDR-FLIP, NVIDIA's perceptual difference metric (Andersson et al., "FLIP: A
// Difference Evaluator for Alternating Images", HPG 2020), as defined by its reference implementation
// (NVlabs/flip, cpp/FLIP.h, v1.3+ separable filters), float arithmetic and constants included.
//
// Per pixel, in [0, 1]:
//   1. sRGB -> linear RGB -> XYZ -> YCxCz (D65);
//   2. colour pipeline: contrast-sensitivity filtering of Y, Cx, Cz (Gaussians whose size follows the
//      pixels per degree of visual angle), back to linear RGB clamped to [0, 1], to CIELab with the Hunt
//      adjustment (a, b scaled by L / 100), HyAB distance, raised to 0.7 and remapped so that 95 % of the
//      range covers differences up to 40 % of the largest one (green against blue);
//   3. feature pipeline: edges (1st derivative of Gaussian) and points (2nd derivative) of the normalized
//      achromatic channel, the larger difference of the two, scaled by 1/sqrt(2) and raised to 0.5;
//   4. FLIP = colourDifference ^ (1 - featureDifference).
// Inputs: the R, G, B (or Y) channels of two comparable images. sRGB images are decoded as FLIP does;
// linear (EXR) images are clamped to [0, 1] and taken as linear RGB: this is LDR-FLIP, not HDR-FLIP.
// Colour is associated with alpha (offline/imagediff/image.h), i.e. each image is seen composited over black.
#pragma once

#include "offline/imagediff/image.h"

#include <cstdint>
#include <vector>

namespace charcoal::imagediff {

// FLIP's default observer: 0.7 m from a 0.7 m wide monitor of 3840 pixels, i.e. 3840 * pi / 180 pixels
// per degree (the reference's calculatePPD(0.7, 3840, 0.7), printed as 67).
double defaultPixelsPerDegree();

struct FlipResult {
    std::vector<float> errors; // one FLIP value per pixel, rows top-down
    double mean = 0;
    // Nearest-rank: the smallest value that at least 99 % of the pixels do not exceed.
    double percentile99 = 0;
    double max = 0;
    uint32_t maxX = 0, maxY = 0;
};

// FLIP between `test` and `reference` (symmetric in practice). Both images must be comparable and have
// R, G, B or Y channels; throws charcoal::Error otherwise. pixelsPerDegree must be > 0.
FlipResult computeFlip(const Image& test, const Image& reference,
                       double pixelsPerDegree = defaultPixelsPerDegree());

} // namespace charcoal::imagediff
