#include "offline/imagediff/grain_metrics.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

namespace charcoal::imagediff {
namespace {

using Complex = std::complex<double>;

// In-place radix-2 FFT of a power-of-two length.
void fft(std::vector<Complex>& a) {
    const size_t n = a.size();
    for (size_t i = 1, j = 0; i < n; ++i) {
        size_t bit = n >> 1;
        for (; j & bit; bit >>= 1)
            j ^= bit;
        j ^= bit;
        if (i < j) std::swap(a[i], a[j]);
    }
    for (size_t length = 2; length <= n; length <<= 1) {
        const double angle = -2 * std::numbers::pi / double(length);
        const Complex step(std::cos(angle), std::sin(angle));
        for (size_t start = 0; start < n; start += length) {
            Complex w(1);
            for (size_t k = 0; k < length / 2; ++k, w *= step) {
                Complex even = a[start + k], odd = a[start + k + length / 2] * w;
                a[start + k] = even + odd;
                a[start + k + length / 2] = even - odd;
            }
        }
    }
}

bool selected(const Mask& mask, uint32_t width, int x, int y) {
    return mask[size_t(y) * width + size_t(x)] != 0;
}

// The largest power-of-two square of selected pixels centred on the mask's centroid.
bool centralSquare(const Mask& mask, uint32_t width, uint32_t height, uint32_t maxSide, int& x0, int& y0,
                   uint32_t& side) {
    double sx = 0, sy = 0, count = 0;
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x)
            if (mask[size_t(y) * width + x]) sx += x, sy += y, ++count;
    if (count == 0) return false;
    const int cx = int(sx / count), cy = int(sy / count);
    for (side = maxSide; side >= 16; side /= 2) {
        x0 = cx - int(side / 2), y0 = cy - int(side / 2);
        if (x0 < 0 || y0 < 0 || x0 + int(side) > int(width) || y0 + int(side) > int(height)) continue;
        bool all = true;
        for (uint32_t y = 0; y < side && all; ++y)
            for (uint32_t x = 0; x < side && all; ++x)
                all = selected(mask, width, x0 + int(x), y0 + int(y));
        if (all) return true;
    }
    return false;
}

} // namespace

Mask erode(const Mask& mask, uint32_t width, uint32_t height, int radius) {
    Mask out(mask.size(), 0);
    for (int y = radius; y + radius < int(height); ++y)
        for (int x = radius; x + radius < int(width); ++x) {
            bool all = true;
            for (int dy = -radius; dy <= radius && all; ++dy)
                for (int dx = -radius; dx <= radius && all; ++dx)
                    all = selected(mask, width, x + dx, y + dy);
            out[size_t(y) * width + size_t(x)] = all ? 1 : 0;
        }
    return out;
}

double changedFraction(const GrayImage& a, const GrayImage& b, const Mask& mask, int threshold) {
    size_t selectedCount = 0, changed = 0;
    for (size_t i = 0; i < mask.size(); ++i) {
        if (!mask[i]) continue;
        ++selectedCount;
        changed += std::abs(int(a.values[i]) - int(b.values[i])) > threshold;
    }
    return selectedCount ? double(changed) / double(selectedCount) : 0.0;
}

double grainWavelength(const GrayImage& image, const Mask& mask, uint32_t maxSide) {
    int x0 = 0, y0 = 0;
    uint32_t n = 0;
    if (!centralSquare(mask, image.width, image.height, maxSide, x0, y0, n)) return 0;
    auto at = [&](int x, int y) {
        x = std::clamp(x, 0, int(image.width) - 1), y = std::clamp(y, 0, int(image.height) - 1);
        return double(image.values[size_t(y) * image.width + size_t(x)]) / 255.0;
    };
    // High-pass: each pixel minus the 9x9 mean around it (the shading's slow gradient goes, the grain stays);
    // a Hann window keeps the square's edges from adding frequencies of their own.
    std::vector<Complex> field(size_t(n) * n);
    for (uint32_t y = 0; y < n; ++y)
        for (uint32_t x = 0; x < n; ++x) {
            double mean = 0;
            for (int dy = -4; dy <= 4; ++dy)
                for (int dx = -4; dx <= 4; ++dx)
                    mean += at(x0 + int(x) + dx, y0 + int(y) + dy);
            const double window =
                std::sin(std::numbers::pi * (x + 0.5) / n) * std::sin(std::numbers::pi * (y + 0.5) / n);
            field[size_t(y) * n + x] = (at(x0 + int(x), y0 + int(y)) - mean / 81.0) * window * window;
        }
    std::vector<Complex> line(n);
    for (uint32_t y = 0; y < n; ++y) { // rows, then columns
        std::copy_n(field.begin() + ptrdiff_t(y) * n, n, line.begin());
        fft(line);
        std::copy_n(line.begin(), n, field.begin() + ptrdiff_t(y) * n);
    }
    for (uint32_t x = 0; x < n; ++x) {
        for (uint32_t y = 0; y < n; ++y)
            line[y] = field[size_t(y) * n + x];
        fft(line);
        for (uint32_t y = 0; y < n; ++y)
            field[size_t(y) * n + x] = line[y];
    }
    double weighted = 0, total = 0;
    for (uint32_t v = 0; v < n; ++v)
        for (uint32_t u = 0; u < n; ++u) {
            if (u == 0 && v == 0) continue;
            const double fu = double(u <= n / 2 ? int(u) : int(u) - int(n)) / n;
            const double fv = double(v <= n / 2 ? int(v) : int(v) - int(n)) / n;
            const double power = std::norm(field[size_t(v) * n + u]);
            weighted += power * std::hypot(fu, fv);
            total += power;
        }
    return weighted > 0 ? total / weighted : 0; // 1 / centroid frequency (cycles per pixel)
}

double meanLocalStdDev(const GrayImage& image, const Mask& mask) {
    double total = 0;
    size_t count = 0;
    for (int y = 0; y < int(image.height); ++y)
        for (int x = 0; x < int(image.width); ++x) {
            if (!selected(mask, image.width, x, y)) continue;
            double sum = 0, sum2 = 0;
            int n = 0;
            for (int dy = -2; dy <= 2; ++dy)
                for (int dx = -2; dx <= 2; ++dx) {
                    const int sx = x + dx, sy = y + dy;
                    if (sx < 0 || sy < 0 || sx >= int(image.width) || sy >= int(image.height)) continue;
                    const double v = image.values[size_t(sy) * image.width + size_t(sx)] / 255.0;
                    sum += v, sum2 += v * v, ++n;
                }
            const double mean = sum / n;
            total += std::sqrt(std::max(0.0, sum2 / n - mean * mean));
            ++count;
        }
    return count ? total / double(count) : 0.0;
}

} // namespace charcoal::imagediff
