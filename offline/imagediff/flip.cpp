#include "offline/imagediff/flip.h"

#include "charcoal/error.h"

#include <algorithm>
#include <cmath>

namespace charcoal::imagediff {

namespace {

// Every constant below is the reference implementation's, in float, so results match it to rounding.
constexpr float kPi = 3.14159265358979f;
constexpr float kQc = 0.7f; // exponent on the colour difference
constexpr float kPc = 0.4f; // fraction of the largest difference that maps to kPt
constexpr float kPt = 0.95f;
constexpr float kW = 0.082f; // width of the feature detectors, degrees
constexpr float kQf = 0.5f;  // exponent on the feature difference

struct Color {
    float x, y, z;
};

// Contrast-sensitivity Gaussians a * sqrt(pi / b) * exp(-pi^2 x^2 / b) for Y, Cx, Cz; Cz is a sum of two.
constexpr Color kA1{1.0f, 1.0f, 34.1f};
constexpr Color kB1{0.0047f, 0.0053f, 0.04f};
constexpr Color kA2{0.0f, 0.0f, 13.5f};
constexpr Color kB2{1.0e-5f, 1.0e-5f, 0.025f};

constexpr Color kIlluminant{0.950428545f, 1.0f, 1.088900371f}; // D65
constexpr Color kInverseIlluminant{1.052156925f, 1.0f, 0.918357670f};

float srgbToLinear(float c) {
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

Color linearRgbToXyz(Color c) {
    return {(10135552.0f / 24577794.0f) * c.x + (8788810.0f / 24577794.0f) * c.y +
                (4435075.0f / 24577794.0f) * c.z,
            (2613072.0f / 12288897.0f) * c.x + (8788810.0f / 12288897.0f) * c.y +
                (887015.0f / 12288897.0f) * c.z,
            (1425312.0f / 73733382.0f) * c.x + (8788810.0f / 73733382.0f) * c.y +
                (70074185.0f / 73733382.0f) * c.z};
}

Color xyzToLinearRgb(Color c) {
    return {3.241003275f * c.x - 1.537398934f * c.y - 0.498615861f * c.z,
            -0.969224334f * c.x + 1.875930071f * c.y + 0.041554224f * c.z,
            0.055639423f * c.x - 0.204011202f * c.y + 1.057148933f * c.z};
}

Color xyzToYcxcz(Color c) {
    c = {c.x * kInverseIlluminant.x, c.y * kInverseIlluminant.y, c.z * kInverseIlluminant.z};
    return {116.0f * c.y - 16.0f, 500.0f * (c.x - c.y), 200.0f * (c.y - c.z)};
}

Color ycxczToXyz(Color c) {
    float y = (c.x + 16.0f) / 116.0f;
    float x = y + c.y / 500.0f;
    float z = y - c.z / 200.0f;
    return {x * kIlluminant.x, y * kIlluminant.y, z * kIlluminant.z};
}

Color xyzToLab(Color c) {
    const float delta = 6.0f / 29.0f;
    const float deltaCube = delta * delta * delta;
    const float factor = 1.0f / (3.0f * delta * delta);
    const float term = 4.0f / 29.0f;
    auto f = [&](float v) { return v > deltaCube ? std::pow(v, 1.0f / 3.0f) : factor * v + term; };
    float fx = f(c.x * kInverseIlluminant.x), fy = f(c.y * kInverseIlluminant.y),
          fz = f(c.z * kInverseIlluminant.z);
    return {116.0f * fy - 16.0f, 500.0f * (fx - fy), 200.0f * (fy - fz)};
}

// CIELab with the Hunt effect: chroma fades with lightness.
Color huntAdjusted(Color lab) {
    return {lab.x, 0.01f * lab.x * lab.y, 0.01f * lab.x * lab.z};
}

float hyab(Color a, Color b) {
    return std::fabs(a.x - b.x) + std::sqrt((a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
}

float clamp01(float v) {
    return std::min(std::max(v, 0.0f), 1.0f);
}

Color linearRgbToHuntLab(Color rgb) {
    rgb = {clamp01(rgb.x), clamp01(rgb.y), clamp01(rgb.z)};
    return huntAdjusted(xyzToLab(linearRgbToXyz(rgb)));
}

float gaussian(float x2, float a, float b) {
    return a * std::sqrt(kPi / b) * std::exp(-kPi * kPi * x2 / b);
}
// The square root of a Gaussian's weight, so a sum of two 2D Gaussians can be filtered separably.
float gaussianSqrt(float x2, float a, float b) {
    return std::sqrt(a * std::sqrt(kPi / b)) * std::exp(-kPi * kPi * x2 / b);
}

int spatialFilterRadius(float ppd) {
    float maxB = std::max({kB1.x, kB1.y, kB1.z, kB2.x, kB2.y, kB2.z});
    return int(std::ceil(3.0f * std::sqrt(maxB / (2.0f * kPi * kPi)) * ppd));
}

struct Planes {
    int width = 0, height = 0;
    std::vector<Color> values;
    Color& at(int x, int y) { return values[size_t(y) * size_t(width) + size_t(x)]; }
    const Color& at(int x, int y) const { return values[size_t(y) * size_t(width) + size_t(x)]; }
};

Planes toYcxcz(const Image& image) {
    int r = image.channelIndex("R"), g = image.channelIndex("G"), b = image.channelIndex("B");
    if (r < 0 || g < 0 || b < 0) r = g = b = image.channelIndex("Y");
    if (r < 0) throw Error("FLIP needs R, G, B or Y channels; the images have " + channelsText(image));
    Planes planes{int(image.width), int(image.height), {}};
    planes.values.resize(size_t(image.width) * image.height);
    size_t stride = image.channelCount();
    for (size_t i = 0; i < planes.values.size(); ++i) {
        const float* p = &image.pixels[i * stride];
        Color rgb{p[r], p[g], p[b]};
        if (image.encoding == Encoding::Srgb)
            rgb = {srgbToLinear(rgb.x), srgbToLinear(rgb.y), srgbToLinear(rgb.z)};
        else
            rgb = {clamp01(rgb.x), clamp01(rgb.y), clamp01(rgb.z)};
        planes.values[i] = xyzToYcxcz(linearRgbToXyz(rgb));
    }
    return planes;
}

// Horizontal pass of a separable filter with edge clamping: out(x, y) = sum_i tap(i, in(x + i, y)).
template <typename Tap> Planes filterRows(const Planes& in, int radius, Tap tap) {
    Planes out{in.width, in.height, std::vector<Color>(in.values.size())};
    for (int y = 0; y < in.height; ++y)
        for (int x = 0; x < in.width; ++x) {
            Color sum{0, 0, 0};
            for (int i = -radius; i <= radius; ++i) {
                Color t = tap(i + radius, in.at(std::min(std::max(0, x + i), in.width - 1), y));
                sum = {sum.x + t.x, sum.y + t.y, sum.z + t.z};
            }
            out.at(x, y) = sum;
        }
    return out;
}

// The colour pipeline: CSF-filtered, Hunt-adjusted HyAB distance remapped to [0, 1].
std::vector<float> colorDifference(const Planes& reference, const Planes& test, float ppd) {
    int radius = spatialFilterRadius(ppd);
    int width = 2 * radius + 1;
    std::vector<Color> ycx(static_cast<size_t>(width)), cz(static_cast<size_t>(width));
    Color sumYcx{0, 0, 0}, sumCz{0, 0, 0};
    for (int i = 0; i < width; ++i) {
        float d = float(i - radius) / ppd;
        float d2 = d * d;
        ycx[size_t(i)] = {gaussian(d2, kA1.x, kB1.x), gaussian(d2, kA1.y, kB1.y), 0.0f};
        cz[size_t(i)] = {gaussianSqrt(d2, kA1.z, kB1.z), gaussianSqrt(d2, kA2.z, kB2.z), 0.0f};
        sumYcx = {sumYcx.x + ycx[size_t(i)].x, sumYcx.y + ycx[size_t(i)].y, 0.0f};
        sumCz = {sumCz.x + cz[size_t(i)].x, sumCz.y + cz[size_t(i)].y, 0.0f};
    }
    float normCz = 1.0f / std::sqrt(sumCz.x * sumCz.x + sumCz.y * sumCz.y);
    for (int i = 0; i < width; ++i) {
        ycx[size_t(i)] = {ycx[size_t(i)].x / sumYcx.x, ycx[size_t(i)].y / sumYcx.y, 0.0f};
        cz[size_t(i)] = {cz[size_t(i)].x * normCz, cz[size_t(i)].y * normCz, 0.0f};
    }
    // Rows: (Y * gY, Cx * gCx) in one set of planes, (Cz * gCz1, Cz * gCz2) in another; the two Cz
    // terms are summed only after the columns, as the reference does.
    auto ycxTap = [&](int i, const Color& c) {
        return Color{ycx[size_t(i)].x * c.x, ycx[size_t(i)].y * c.y, 0.0f};
    };
    auto czTap = [&](int i, const Color& c) {
        return Color{cz[size_t(i)].x * c.z, cz[size_t(i)].y * c.z, 0.0f};
    };
    Planes refYcx = filterRows(reference, radius, ycxTap), refCz = filterRows(reference, radius, czTap);
    Planes testYcx = filterRows(test, radius, ycxTap), testCz = filterRows(test, radius, czTap);

    const float cmax = std::pow(hyab(linearRgbToHuntLab({0, 1, 0}), linearRgbToHuntLab({0, 0, 1})), kQc);
    const float pccmax = kPc * cmax;
    std::vector<float> result(reference.values.size());
    int w = reference.width, h = reference.height;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            Color refA{0, 0, 0}, refB{0, 0, 0}, testA{0, 0, 0}, testB{0, 0, 0};
            for (int i = -radius; i <= radius; ++i) {
                int yy = std::min(std::max(0, y + i), h - 1);
                const Color& wy = ycx[size_t(i + radius)];
                const Color& wz = cz[size_t(i + radius)];
                const Color &ra = refYcx.at(x, yy), &rb = refCz.at(x, yy);
                const Color &ta = testYcx.at(x, yy), &tb = testCz.at(x, yy);
                refA = {refA.x + wy.x * ra.x, refA.y + wy.y * ra.y, 0.0f};
                refB = {refB.x + wz.x * rb.x, refB.y + wz.y * rb.y, 0.0f};
                testA = {testA.x + wy.x * ta.x, testA.y + wy.y * ta.y, 0.0f};
                testB = {testB.x + wz.x * tb.x, testB.y + wz.y * tb.y, 0.0f};
            }
            Color ref{refA.x, refA.y, refB.x + refB.y}, tst{testA.x, testA.y, testB.x + testB.y};
            Color refLab = linearRgbToHuntLab(xyzToLinearRgb(ycxczToXyz(ref)));
            Color testLab = linearRgbToHuntLab(xyzToLinearRgb(ycxczToXyz(tst)));
            float difference = std::pow(hyab(refLab, testLab), kQc);
            difference = difference < pccmax ? difference * kPt / pccmax
                                             : kPt + ((difference - pccmax) / (cmax - pccmax)) * (1.0f - kPt);
            result[size_t(y) * size_t(w) + size_t(x)] = difference;
        }
    return result;
}

// The feature pipeline: difference of edge and point responses of the achromatic channel.
std::vector<float> featureDifference(const Planes& reference, const Planes& test, float ppd) {
    const float sigma = 0.5f * kW * ppd;
    const int radius = int(std::ceil(3.0f * sigma));
    const int width = 2 * radius + 1;
    std::vector<Color> taps(static_cast<size_t>(width)); // Gaussian, its 1st and its 2nd derivative
    float gSum = 0, dgPositive = 0, dgNegative = 0, ddgPositive = 0, ddgNegative = 0;
    for (int i = 0; i < width; ++i) {
        float x = float(i - radius);
        float g = std::exp(-(x * x) / (2.0f * sigma * sigma));
        float dg = -x * g;
        float ddg = (x * x / (sigma * sigma) - 1.0f) * g;
        gSum += g;
        (dg > 0.0f ? dgPositive : dgNegative) += dg > 0.0f ? dg : -dg;
        (ddg > 0.0f ? ddgPositive : ddgNegative) += ddg > 0.0f ? ddg : -ddg;
        taps[size_t(i)] = {g, dg, ddg};
    }
    // The Gaussian sums to 1; each derivative's positive and negative weights to +1 and -1.
    for (Color& t : taps)
        t = {t.x / gSum, t.y / (t.y > 0.0f ? dgPositive : dgNegative),
             t.z / (t.z > 0.0f ? ddgPositive : ddgNegative)};

    auto rowTap = [&](int i, const Color& c) {
        float y = c.x * (1.0f / 116.0f) + 16.0f / 116.0f; // achromatic channel in [0, 1]
        const Color& t = taps[size_t(i)];
        return Color{t.y * y, t.z * y, t.x * y};
    };
    Planes refRows = filterRows(reference, radius, rowTap);
    Planes testRows = filterRows(test, radius, rowTap);
    int w = reference.width, h = reference.height;
    std::vector<float> result(reference.values.size());
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float dxR = 0, ddxR = 0, dyR = 0, ddyR = 0, dxT = 0, ddxT = 0, dyT = 0, ddyT = 0;
            for (int i = -radius; i <= radius; ++i) {
                int yy = std::min(std::max(0, y + i), h - 1);
                const Color& t = taps[size_t(i + radius)];
                const Color& r = refRows.at(x, yy);
                const Color& s = testRows.at(x, yy);
                dxR += t.x * r.x, ddxR += t.x * r.y, dyR += t.y * r.z, ddyR += t.z * r.z;
                dxT += t.x * s.x, ddxT += t.x * s.y, dyT += t.y * s.z, ddyT += t.z * s.z;
            }
            float edge = std::fabs(std::sqrt(dxR * dxR + dyR * dyR) - std::sqrt(dxT * dxT + dyT * dyT));
            float point =
                std::fabs(std::sqrt(ddxR * ddxR + ddyR * ddyR) - std::sqrt(ddxT * ddxT + ddyT * ddyT));
            result[size_t(y) * size_t(w) + size_t(x)] =
                std::pow((1.0f / std::sqrt(2.0f)) * std::max(edge, point), kQf);
        }
    return result;
}

} // namespace

double defaultPixelsPerDegree() {
    return 0.7 * (3840.0 / 0.7) * (3.14159265358979 / 180.0);
}

FlipResult computeFlip(const Image& test, const Image& reference, double pixelsPerDegree) {
    if (!(pixelsPerDegree > 0) || !std::isfinite(pixelsPerDegree))
        throw Error("--ppd " + std::to_string(pixelsPerDegree) + ": pixels per degree must be > 0");
    if (test.width != reference.width || test.height != reference.height)
        throw Error("FLIP needs images of the same size");
    float ppd = float(pixelsPerDegree);
    Planes ref = toYcxcz(reference), tst = toYcxcz(test);
    std::vector<float> color = colorDifference(ref, tst, ppd);
    std::vector<float> feature = featureDifference(ref, tst, ppd);

    FlipResult result;
    result.errors.resize(color.size());
    double sum = 0;
    for (size_t i = 0; i < color.size(); ++i) {
        float e = std::pow(color[i], 1.0f - feature[i]);
        result.errors[i] = e;
        sum += e;
        if (e > result.max) {
            result.max = e;
            result.maxX = uint32_t(i % test.width);
            result.maxY = uint32_t(i / test.width);
        }
    }
    result.mean = sum / double(color.size());
    std::vector<float> sorted = result.errors;
    size_t rank = size_t(std::ceil(0.99 * double(sorted.size())));
    size_t index = rank == 0 ? 0 : rank - 1;
    std::nth_element(sorted.begin(), sorted.begin() + long(index), sorted.end());
    result.percentile99 = sorted[index];
    return result;
}

} // namespace charcoal::imagediff
