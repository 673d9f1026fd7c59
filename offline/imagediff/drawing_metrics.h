// offline/imagediff/drawing_metrics.h — numbers for whether a picture reads as a drawing of its scene, for
// the drawing benchmark (bench/bench_drawing.cpp) and the drawing tests: does it draw the scene's edges, are
// its marks directional, is the ground lighter than the subject, do its darks reach the ink and its lights
// the paper. Every figure takes the picture's tone (display-referred grey in [0, 1], 1 the paper) and what
// the G-buffer says is where (DrawingTruth), so any picture of the scene can be measured: ours, another
// filter's, the beauty itself.
//
// Sizes are in pixels of a 1080-line image (`scale` = height / 1080 turns them into the picture's).
#pragma once

#include "offline/imagediff/grain_metrics.h"

#include <cstdint>
#include <vector>

namespace charcoal::imagediff {

// A grey picture in [0, 1], rows top-down.
struct ToneImage {
    uint32_t width = 0, height = 0;
    std::vector<float> values;
};

// What the scene's G-buffer says of each pixel.
struct DrawingTruth {
    uint32_t width = 0, height = 0;
    Mask covered;                 // a surface is there
    Mask edges;                   // on a geometric edge (geometricEdges)
    Mask ground, subject;         // covered pixels of the ground (floor, wall...) and of the subject
    std::vector<float> luminance; // the scene's own brightness (the beauty's luminance), for the lights
};

// The geometric edges of a G-buffer: both pixels either side of a break between horizontal or vertical
// neighbours, where the coverage crosses one half, the object ID differs, the view depth steps by more
// than 5 % or the normals turn by more than 40 degrees. `normals` xyz per pixel (3 floats), `depth` 0 where
// there is none, `ids` empty when the scene has none.
Mask geometricEdges(uint32_t width, uint32_t height, const std::vector<float>& normals,
                    const std::vector<float>& coverage, const std::vector<float>& depth,
                    const std::vector<float>& ids);

struct DrawingMetrics {
    // The share of geometric-edge pixels the picture draws an edge at: its tone's gradient, smoothed by a
    // Gaussian of 2 px, at least 0.1 per 1080-line pixel... within 2 px of the edge.
    double edgeRecall = 0;
    // The mean smoothed gradient on the edges over the mean in the interior (covered pixels 8 px or more
    // from any edge): how much the edges stand out from the rest.
    double edgeContrast = 0;
    // The mean ink (1 - tone) over the ground's pixels over the subject's; 0 when there is no ground.
    double groundToSubjectInk = 0;
    // The structure tensor's coherence ((l1 - l2) / (l1 + l2))^2, gradients (Scharr's) at 1 px and integrated over a
    // Gaussian of 6 px, averaged with the tensor's energy as weight over the mid-tone pixels (tone smoothed
    // by 8 px within [0.25, 0.75]) away from the edges: ~0 for isotropic grain, 1 for parallel strokes.
    double midToneCoherence = 0;
    // The mean tone of the darkest 5 % of the subject's pixels, smoothed by 2 px (a hatched dark is its
    // hatching's mean, not its darkest stroke).
    double darkest5 = 0;
    // Of the subject's pixels in the brightest 5 % of the scene's luminance, the share the picture leaves
    // as paper (tone >= 0.9).
    double brightestAsPaper = 0;
};

DrawingMetrics drawingMetrics(const ToneImage& tone, const DrawingTruth& truth);

// A Gaussian blur of `sigma` pixels (separable, clamped at the borders); sigma <= 0 copies.
std::vector<float> gaussianBlur(const std::vector<float>& values, uint32_t width, uint32_t height,
                                float sigma);

} // namespace charcoal::imagediff
