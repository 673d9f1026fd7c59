// What the drawing tests share (test_drawing_lines_and_marks.cpp, test_drawing_tone.cpp):
// G-buffers built here pixel by pixel, and the offline renderer that draws them.
#pragma once

#include "drawing_params.h"
#include "gpu_test.h"
#include "offline/render/offline_renderer.h"

#include <cmath>
#include <cstdint>
#include <functional>

namespace charcoal::testing {

inline constexpr uint32_t kSide = 192;

// What the G-buffer holds at a pixel.
struct Surface {
    bool covered = true;
    float intensity = 0.5f;
    float depth = 10.0f;
    float id = 1.0f;
    float ground = 0.0f;
    float nx = 0.0f, ny = 0.0f, nz = 1.0f;
};

// A kSide x kSide G-buffer from `at(x, y)`, its UV a uniform stretch of the pixel grid (the marks' anchor),
// its view depth and object IDs always there.
inline render::HostGBuffer scene(const std::function<Surface(uint32_t, uint32_t)>& at) {
    render::HostGBuffer g;
    g.width = g.height = kSide;
    const size_t n = size_t(kSide) * kSide;
    g.normalCoverage.resize(n * 4);
    g.intensityUv.resize(n * 4);
    g.objects.resize(n * 4);
    g.hasViewDepth = true;
    for (uint32_t y = 0; y < kSide; ++y)
        for (uint32_t x = 0; x < kSide; ++x) {
            const Surface s = at(x, y);
            const size_t i = (size_t(y) * kSide + x) * 4;
            float* nc = &g.normalCoverage[i];
            float* iuv = &g.intensityUv[i];
            float* o = &g.objects[i];
            nc[0] = s.covered ? s.nx : 0, nc[1] = s.covered ? s.ny : 0, nc[2] = s.covered ? s.nz : 0;
            nc[3] = s.covered ? 1.0f : 0.0f;
            iuv[0] = s.intensity, iuv[1] = 0.3f + float(x) * 0.004f, iuv[2] = 0.7f + float(y) * 0.004f;
            iuv[3] = s.covered ? s.depth : 0.0f;
            o[0] = s.covered ? s.id : 0.0f, o[1] = s.covered ? s.ground : 0.0f, o[2] = o[3] = 0.0f;
        }
    return g;
}

// A ball `radius` pixels across its half, centred at (cx, cy), on bare paper: its normals a sphere's (y up);
// `shade` sets each of its pixels' intensity from them (and may note the pixel).
inline render::HostGBuffer ballOnPaper(float cx, float cy, float radius,
                                       const std::function<void(Surface&, uint32_t, uint32_t)>& shade) {
    return scene([&](uint32_t x, uint32_t y) {
        Surface s;
        const float u = (float(x) + 0.5f - cx) / radius, v = (cy - float(y) - 0.5f) / radius;
        if (u * u + v * v >= 1.0f) {
            s.covered = false;
            return s;
        }
        s.nx = u, s.ny = v, s.nz = std::sqrt(1.0f - u * u - v * v);
        shade(s, x, y);
        return s;
    });
}

inline double grey(const render::RenderedImage& image, uint32_t x, uint32_t y) {
    return image.rgba8[(size_t(y) * image.width + x) * 4] / 255.0;
}

// The mean grey of the `w` x `h` rectangle at (x0, y0).
inline double meanGrey(const render::RenderedImage& image, uint32_t x0, uint32_t y0, uint32_t w, uint32_t h) {
    double sum = 0;
    for (uint32_t y = y0; y < y0 + h; ++y)
        for (uint32_t x = x0; x < x0 + w; ++x)
            sum += grey(image, x, y);
    return sum / (double(w) * h);
}

class Drawing : public GpuTest {
protected:
    Drawing() : renderer(device(), {kSide, kSide}, render::OutputEncoding::Srgb8) {}
    // A test's own colours are drawn as given; Params{}' are drawn on the white page (onWhitePage), so that
    // grey() reads the tone.
    render::RenderedImage draw(const render::HostGBuffer& g, const Params& params) {
        const bool ownColours =
            params.inkColor != Params{}.inkColor || params.paperColor != Params{}.paperColor;
        return renderer.renderGBuffer(g, ownColours ? params : onWhitePage(params));
    }
    render::OfflineRenderer renderer;
};

// A subject, a square in the middle (ID 2, nearer), on a ground (ID 1, the ground mask set), both at the
// intensity `intensityOfRow` gives each row.
inline render::HostGBuffer squareOnGround(const std::function<float(uint32_t)>& intensityOfRow) {
    return scene([&](uint32_t x, uint32_t y) {
        Surface s;
        const bool subject = x >= 48 && x < 144 && y >= 48 && y < 144;
        s.id = subject ? 2.0f : 1.0f;
        s.depth = subject ? 5.0f : 10.0f;
        s.ground = subject ? 0.0f : 1.0f;
        s.intensity = intensityOfRow(y);
        return s;
    });
}

} // namespace charcoal::testing
