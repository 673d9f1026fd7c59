// offline/imagediff/grain_metrics.h — numbers for how a drawing's grain looks and holds still, for the
// coherence benchmark (bench/bench_coherence.cpp) and the look tests: which pixels change between two
// frames, the grain's dominant wavelength, its local contrast.
#pragma once

#include <cstdint>
#include <vector>

namespace charcoal::imagediff {

// One 8-bit channel (the drawing's grey) and a per-pixel mask of the same size, rows top-down.
struct GrayImage {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> values;
};
using Mask = std::vector<uint8_t>; // non-zero: selected

// The mask shrunk by `radius` pixels (square neighbourhood): a pixel stays when every pixel within
// `radius` is selected. Figure pixels eroded 3 px keep silhouettes, whose motion is geometry, not grain,
// out of a coherence figure.
Mask erode(const Mask& mask, uint32_t width, uint32_t height, int radius);

// The fraction of the selected pixels whose value differs by more than `threshold` (in 8-bit steps).
double changedFraction(const GrayImage& a, const GrayImage& b, const Mask& mask, int threshold);

// The grain's dominant wavelength in pixels: the largest power-of-two square inside the mask around its
// centre (at most `maxSide`), high-passed (minus its 9x9 box mean), its power spectrum's radial centroid
// frequency f, and 1 / f. 0 when the mask holds no 16x16 square.
double grainWavelength(const GrayImage& image, const Mask& mask, uint32_t maxSide = 256);

// Mean over the selected pixels of the standard deviation in the 5x5 window around each (in [0, 1]).
double meanLocalStdDev(const GrayImage& image, const Mask& mask);

} // namespace charcoal::imagediff
