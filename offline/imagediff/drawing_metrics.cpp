#include "offline/imagediff/drawing_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>

namespace charcoal::imagediff {
namespace {

// The figures' sizes, in pixels of a 1080-line image.
constexpr float kEdgeSmoothing = 2.0f;    // the Gaussian the edges' gradient is taken after
constexpr float kEdgeGradient = 0.06f;    // tone per 1080-line pixel that makes a drawn edge
constexpr float kEdgeReach = 2.0f;        // how far from the geometric edge the drawn one may be
constexpr float kInteriorDistance = 8.0f; // the interior: this far from any edge
constexpr float kTensorSigma = 6.0f;      // the structure tensor's integration scale
constexpr float kMidToneSmoothing = 8.0f; // what decides that a pixel is in the mid-tones
constexpr float kDarkSmoothing = 2.0f;
constexpr float kPaperTone = 0.9f;

float scaleOf(uint32_t height) {
    return float(height) / 1080.0f;
}

// The mask grown by `radius` pixels (square neighbourhood), separably.
Mask dilate(const Mask& mask, uint32_t width, uint32_t height, int radius) {
    if (radius <= 0) return mask;
    Mask rows(mask.size(), 0), out(mask.size(), 0);
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            const int x0 = std::max(0, int(x) - radius), x1 = std::min(int(width) - 1, int(x) + radius);
            for (int i = x0; i <= x1; ++i)
                if (mask[size_t(y) * width + size_t(i)]) {
                    rows[size_t(y) * width + x] = 1;
                    break;
                }
        }
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            const int y0 = std::max(0, int(y) - radius), y1 = std::min(int(height) - 1, int(y) + radius);
            for (int j = y0; j <= y1; ++j)
                if (rows[size_t(j) * width + x]) {
                    out[size_t(y) * width + x] = 1;
                    break;
                }
        }
    return out;
}

// Scharr's 3x3 derivative (clamped at the borders): its gradients keep their angle off the axes and the
// diagonals, so a stroke at 30 degrees measures as coherent as one at 45 (central differences favour the
// diagonals).
void scharr(const std::vector<float>& v, uint32_t width, uint32_t height, std::vector<float>& gx,
            std::vector<float>& gy) {
    gx.assign(v.size(), 0.0f);
    gy.assign(v.size(), 0.0f);
    auto at = [&](int x, int y) {
        return v[size_t(std::clamp(y, 0, int(height) - 1)) * width +
                 size_t(std::clamp(x, 0, int(width) - 1))];
    };
    for (int y = 0; y < int(height); ++y)
        for (int x = 0; x < int(width); ++x) {
            const size_t i = size_t(y) * width + size_t(x);
            gx[i] = (3.0f * (at(x + 1, y - 1) - at(x - 1, y - 1)) + 10.0f * (at(x + 1, y) - at(x - 1, y)) +
                     3.0f * (at(x + 1, y + 1) - at(x - 1, y + 1))) /
                    32.0f;
            gy[i] = (3.0f * (at(x - 1, y + 1) - at(x - 1, y - 1)) + 10.0f * (at(x, y + 1) - at(x, y - 1)) +
                     3.0f * (at(x + 1, y + 1) - at(x + 1, y - 1))) /
                    32.0f;
        }
}

// Central differences (one-sided at the borders).
void gradient(const std::vector<float>& v, uint32_t width, uint32_t height, std::vector<float>& gx,
              std::vector<float>& gy) {
    gx.assign(v.size(), 0.0f);
    gy.assign(v.size(), 0.0f);
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            const size_t i = size_t(y) * width + x;
            const uint32_t xl = x > 0 ? x - 1 : x, xr = x + 1 < width ? x + 1 : x;
            const uint32_t yu = y > 0 ? y - 1 : y, yd = y + 1 < height ? y + 1 : y;
            gx[i] = (v[size_t(y) * width + xr] - v[size_t(y) * width + xl]) / float(std::max(1u, xr - xl));
            gy[i] = (v[size_t(yd) * width + x] - v[size_t(yu) * width + x]) / float(std::max(1u, yd - yu));
        }
}

double meanOver(const std::vector<float>& v, const Mask& mask) {
    double sum = 0;
    size_t n = 0;
    for (size_t i = 0; i < v.size(); ++i)
        if (mask[i]) sum += v[i], ++n;
    return n ? sum / double(n) : 0.0;
}

} // namespace

std::vector<float> gaussianBlur(const std::vector<float>& values, uint32_t width, uint32_t height,
                                float sigma) {
    if (sigma <= 0) return values;
    const int radius = std::max(1, int(std::ceil(3.0f * sigma)));
    std::vector<float> kernel(size_t(2 * radius + 1));
    for (int k = -radius; k <= radius; ++k)
        kernel[size_t(k + radius)] = std::exp(-0.5f * float(k * k) / (sigma * sigma));
    const float total = std::accumulate(kernel.begin(), kernel.end(), 0.0f);
    for (float& k : kernel)
        k /= total;
    std::vector<float> rows(values.size()), out(values.size());
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            float sum = 0;
            for (int k = -radius; k <= radius; ++k) {
                const int xi = std::clamp(int(x) + k, 0, int(width) - 1);
                sum += kernel[size_t(k + radius)] * values[size_t(y) * width + size_t(xi)];
            }
            rows[size_t(y) * width + x] = sum;
        }
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            float sum = 0;
            for (int k = -radius; k <= radius; ++k) {
                const int yi = std::clamp(int(y) + k, 0, int(height) - 1);
                sum += kernel[size_t(k + radius)] * rows[size_t(yi) * width + x];
            }
            out[size_t(y) * width + x] = sum;
        }
    return out;
}

Mask geometricEdges(uint32_t width, uint32_t height, const std::vector<float>& normals,
                    const std::vector<float>& coverage, const std::vector<float>& depth,
                    const std::vector<float>& ids) {
    const float crease = std::cos(40.0f * 3.14159265f / 180.0f);
    Mask edges(size_t(width) * height, 0);
    auto broken = [&](size_t a, size_t b) {
        const bool ca = coverage[a] >= 0.5f, cb = coverage[b] >= 0.5f;
        if (ca != cb) return true;
        if (!ca) return false;
        if (!ids.empty() && ids[a] != ids[b]) return true;
        if (!depth.empty() && depth[a] > 0 && depth[b] > 0 &&
            std::max(depth[a], depth[b]) > 1.05f * std::min(depth[a], depth[b]))
            return true;
        const float dot = normals[a * 3] * normals[b * 3] + normals[a * 3 + 1] * normals[b * 3 + 1] +
                          normals[a * 3 + 2] * normals[b * 3 + 2];
        return dot < crease;
    };
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            const size_t i = size_t(y) * width + x;
            if (x + 1 < width && broken(i, i + 1)) edges[i] = edges[i + 1] = 1;
            if (y + 1 < height && broken(i, i + width)) edges[i] = edges[i + width] = 1;
        }
    return edges;
}

DrawingMetrics drawingMetrics(const ToneImage& tone, const DrawingTruth& truth) {
    const uint32_t w = tone.width, h = tone.height;
    const float scale = scaleOf(h);
    const std::vector<float>& t = tone.values;
    DrawingMetrics m;

    // Edges: the smoothed tone's gradient, in tone per 1080-line pixel.
    std::vector<float> smooth = gaussianBlur(t, w, h, kEdgeSmoothing * scale), gx, gy;
    gradient(smooth, w, h, gx, gy);
    std::vector<float> magnitude(t.size());
    for (size_t i = 0; i < t.size(); ++i)
        magnitude[i] = std::sqrt(gx[i] * gx[i] + gy[i] * gy[i]) / scale;
    Mask drawn(t.size());
    for (size_t i = 0; i < t.size(); ++i)
        drawn[i] = magnitude[i] >= kEdgeGradient;
    const Mask drawnNear = dilate(drawn, w, h, int(std::round(kEdgeReach * scale)));
    size_t edgeCount = 0, recalled = 0;
    for (size_t i = 0; i < t.size(); ++i)
        if (truth.edges[i]) ++edgeCount, recalled += drawnNear[i] ? 1 : 0;
    m.edgeRecall = edgeCount ? double(recalled) / double(edgeCount) : 0.0;
    const Mask nearEdges = dilate(truth.edges, w, h, int(std::round(kInteriorDistance * scale)));
    Mask interior(t.size());
    for (size_t i = 0; i < t.size(); ++i)
        interior[i] = truth.covered[i] && !nearEdges[i];
    const double interiorGradient = meanOver(magnitude, interior);
    m.edgeContrast = interiorGradient > 0 ? meanOver(magnitude, truth.edges) / interiorGradient : 0.0;

    // Figure and ground.
    std::vector<float> ink(t.size());
    for (size_t i = 0; i < t.size(); ++i)
        ink[i] = 1.0f - t[i];
    const double subjectInk = meanOver(ink, truth.subject);
    m.groundToSubjectInk = subjectInk > 0 ? meanOver(ink, truth.ground) / subjectInk : 0.0;

    // The marks' direction: the structure tensor of the tone (gradients at 1 px).
    std::vector<float> fine = gaussianBlur(t, w, h, std::max(0.5f, scale));
    scharr(fine, w, h, gx, gy);
    std::vector<float> jxx(t.size()), jxy(t.size()), jyy(t.size());
    for (size_t i = 0; i < t.size(); ++i)
        jxx[i] = gx[i] * gx[i], jxy[i] = gx[i] * gy[i], jyy[i] = gy[i] * gy[i];
    jxx = gaussianBlur(jxx, w, h, kTensorSigma * scale);
    jxy = gaussianBlur(jxy, w, h, kTensorSigma * scale);
    jyy = gaussianBlur(jyy, w, h, kTensorSigma * scale);
    const std::vector<float> mids = gaussianBlur(t, w, h, kMidToneSmoothing * scale);
    const Mask awayFromEdges = dilate(truth.edges, w, h, int(std::round(4.0f * scale)));
    double weighted = 0, energySum = 0;
    for (size_t i = 0; i < t.size(); ++i) {
        if (!truth.covered[i] || awayFromEdges[i] || mids[i] < 0.25f || mids[i] > 0.75f) continue;
        const double trace = double(jxx[i]) + jyy[i];
        if (trace <= 1e-12) continue;
        const double diff = double(jxx[i]) - jyy[i];
        const double spread = std::sqrt(diff * diff + 4.0 * double(jxy[i]) * jxy[i]); // l1 - l2
        const double coherence = (spread / trace) * (spread / trace);
        weighted += coherence * trace;
        energySum += trace;
    }
    m.midToneCoherence = energySum > 0 ? weighted / energySum : 0.0;

    // The value structure: the subject's darkest 5 % and its brightest 5 % of the scene's light.
    const std::vector<float> dark = gaussianBlur(t, w, h, kDarkSmoothing * scale);
    std::vector<float> subjectTones, subjectLight;
    for (size_t i = 0; i < t.size(); ++i)
        if (truth.subject[i]) subjectTones.push_back(dark[i]), subjectLight.push_back(truth.luminance[i]);
    if (!subjectTones.empty()) {
        std::sort(subjectTones.begin(), subjectTones.end());
        const size_t n = std::max<size_t>(1, subjectTones.size() / 20);
        m.darkest5 =
            std::accumulate(subjectTones.begin(), subjectTones.begin() + std::ptrdiff_t(n), 0.0) / double(n);
        std::vector<float> sorted = subjectLight;
        std::sort(sorted.begin(), sorted.end());
        const float brightest = sorted[sorted.size() - std::max<size_t>(1, sorted.size() / 20)];
        size_t lights = 0, paper = 0;
        for (size_t i = 0; i < t.size(); ++i)
            if (truth.subject[i] && truth.luminance[i] >= brightest)
                ++lights, paper += t[i] >= kPaperTone ? 1 : 0;
        m.brightestAsPaper = lights ? double(paper) / double(lights) : 0.0;
    }
    return m;
}

} // namespace charcoal::imagediff
