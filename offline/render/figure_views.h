// offline/render/figure_views.h — a rendered frame and its G-buffer as the grain metrics
// (offline/imagediff/grain_metrics.h) take them: the drawing's grey, and the figure's pixels away from the
// silhouette. Shared by the coherence benchmark and the grain tests, so both measure the same pixels.
#pragma once

#include "offline/imagediff/grain_metrics.h"
#include "offline/render/offline_renderer.h"

namespace charcoal::render {

// The drawing's grey: the red channel of the 8-bit frame (the drawings measured are grey).
inline imagediff::GrayImage grayOf(const RenderedImage& image) {
    imagediff::GrayImage gray{image.width, image.height,
                              std::vector<uint8_t>(size_t(image.width) * image.height)};
    for (size_t i = 0; i < gray.values.size(); ++i)
        gray.values[i] = image.rgba8[i * 4];
    return gray;
}

// The covered pixels (coverage > 0.5) eroded by `erodeRadius` pixels, so that a moving silhouette, which is
// geometry and not grain, stays out of a coherence figure.
inline imagediff::Mask figureMask(const HostGBuffer& g, int erodeRadius = 3) {
    imagediff::Mask mask(size_t(g.width) * g.height);
    for (size_t i = 0; i < mask.size(); ++i)
        mask[i] = g.normalCoverage[i * 4 + 3] > 0.5f;
    return imagediff::erode(mask, g.width, g.height, erodeRadius);
}

} // namespace charcoal::render
