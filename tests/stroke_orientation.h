// The direction the marks of a picture run in, by their structure tensor (test_drawing_lines_and_marks.cpp):
// Scharr gradients integrated over a Gaussian of 3 px, their orientations averaged in the doubled angle
// weighted by their anisotropy l1 - l2. The gradients run across the strokes, so the strokes run a quarter
// turn from them.
#pragma once

#include "drawing_scene.h"
#include "offline/imagediff/drawing_metrics.h"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

namespace charcoal::testing {

struct StrokeOrientation {
    double degrees = 0;   // counter-clockwise from +x with y up, as Params::strokeAngle is; -90 to 90
    double coherence = 0; // the anisotropy's share of the tensor's energy: 0 isotropic, 1 parallel strokes
};

// Over the `w` x `h` rectangle at (x0, y0) of a kSide x kSide picture (its gradients read from the whole
// picture, so the rectangle may reach its edges).
inline StrokeOrientation strokeOrientation(const render::RenderedImage& picture, uint32_t x0, uint32_t y0,
                                           uint32_t w, uint32_t h) {
    std::vector<float> v(size_t(kSide) * kSide), gxx(v.size()), gxy(v.size()), gyy(v.size());
    for (uint32_t y = 0; y < kSide; ++y)
        for (uint32_t x = 0; x < kSide; ++x)
            v[size_t(y) * kSide + x] = float(grey(picture, x, y));
    for (uint32_t y = 1; y + 1 < kSide; ++y)
        for (uint32_t x = 1; x + 1 < kSide; ++x) {
            // Scharr's kernel, whose gradients keep their angle off the diagonals (central differences pull a
            // stroke at 30 degrees some 10 degrees towards 45).
            const size_t i = size_t(y) * kSide + x;
            auto at = [&](int dx, int dy) { return v[size_t(int(i) + dy * int(kSide) + dx)]; };
            const float gx = 3.0f * (at(1, -1) - at(-1, -1)) + 10.0f * (at(1, 0) - at(-1, 0)) +
                             3.0f * (at(1, 1) - at(-1, 1));
            const float gy = 3.0f * (at(-1, 1) - at(-1, -1)) + 10.0f * (at(0, 1) - at(0, -1)) +
                             3.0f * (at(1, 1) - at(1, -1));
            gxx[i] = gx * gx, gxy[i] = gx * gy, gyy[i] = gy * gy;
        }
    gxx = imagediff::gaussianBlur(gxx, kSide, kSide, 3.0f);
    gxy = imagediff::gaussianBlur(gxy, kSide, kSide, 3.0f);
    gyy = imagediff::gaussianBlur(gyy, kSide, kSide, 3.0f);
    double c2 = 0, s2 = 0, anisotropy = 0, energy = 0;
    for (uint32_t y = y0; y < y0 + h; ++y)
        for (uint32_t x = x0; x < x0 + w; ++x) {
            const size_t i = size_t(y) * kSide + x;
            const double d = double(gxx[i]) - gyy[i], o = 2.0 * double(gxy[i]), t = double(gxx[i]) + gyy[i];
            const double spread = std::sqrt(d * d + o * o);
            if (spread <= 0) continue;
            c2 += d, s2 += o; // spread * (cos 2 theta, sin 2 theta)
            anisotropy += spread, energy += t;
        }
    StrokeOrientation o;
    o.coherence = energy > 0 ? anisotropy / energy : 0.0;
    const double gradient = 0.5 * std::atan2(s2, c2); // image y down
    o.degrees = -(gradient + std::numbers::pi / 2) * 180.0 / std::numbers::pi;
    while (o.degrees > 90)
        o.degrees -= 180;
    while (o.degrees < -90)
        o.degrees += 180;
    return o;
}

} // namespace charcoal::testing
