#include "reference_charcoal.h"

#include "textures/random.h"

#include <algorithm>
#include <cmath>

namespace charcoal::testing {

namespace {

struct Vec4 {
    float x, y, z, w;
};

float saturate(float v) {
    return std::clamp(v, 0.0f, 1.0f);
}
float mix(float a, float b, float t) {
    return a + (b - a) * t;
}

Vec4 texel(const textures::MipLevel& level, int x, int y) {
    const uint8_t* p = &level.rgba[(size_t(y) * level.width + size_t(x)) * 4];
    return {p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f, p[3] / 255.0f};
}

int wrap(int i, int n) {
    return ((i % n) + n) % n;
}

// Bilinear filtering of level 0 as the Vulkan spec defines it: texel centres at half-integers. With
// whiteBorderV, rows outside the texture read opaque white (CLAMP_TO_BORDER in v), else v repeats.
Vec4 bilinear(const textures::TextureImage& image, float u, float v, bool whiteBorderV) {
    const textures::MipLevel& level = image.levels[0];
    const int w = int(level.width), h = int(level.height);
    float x = u * w - 0.5f, y = v * h - 0.5f;
    float fx = std::floor(x), fy = std::floor(y);
    float ax = x - fx, ay = y - fy;
    auto at = [&](int i, int j) {
        if (whiteBorderV && (j < 0 || j >= h)) return Vec4{1.0f, 1.0f, 1.0f, 1.0f};
        return texel(level, wrap(i, w), wrap(j, h));
    };
    int i = int(fx), j = int(fy);
    Vec4 a = at(i, j), b = at(i + 1, j), c = at(i, j + 1), d = at(i + 1, j + 1);
    auto lerp2 = [&](float pa, float pb, float pc, float pd) {
        return mix(mix(pa, pb, ax), mix(pc, pd, ax), ay);
    };
    return {lerp2(a.x, b.x, c.x, d.x), lerp2(a.y, b.y, c.y, d.y), lerp2(a.z, b.z, c.z, d.z),
            lerp2(a.w, b.w, c.w, d.w)};
}

void normalize3(float& x, float& y, float& z) {
    float length = std::sqrt(x * x + y * y + z * z);
    x /= length, y /= length, z /= length;
}

} // namespace

ReferenceTextures makeReferenceTextures(const Params& params) {
    return {textures::makeRandomNoise(params.seed),
            textures::makeContrastEnhancedNoise(params.seed, params.alpha),
            textures::makePaperNormalMap(params.seed, textures::kPaperSize, params.paperPattern)};
}

std::array<float, 3> referencePixel(const render::HostGBuffer& g, const Params& p, const ReferenceTextures& t,
                                    uint32_t x, uint32_t y) {
    const size_t i = (size_t(y) * g.width + x) * 4;
    const float* n = &g.normalCoverage[i];
    const float* s = &g.intensityUv[i];
    float coverage = saturate(n[3]);

    float lambert;
    if (g.hasIntensity) {
        lambert = saturate(s[0]);
    } else {
        float nx = n[0], ny = n[1], nz = n[2];
        float lx = p.light.x, ly = p.light.y, lz = p.light.z;
        normalize3(nx, ny, nz);
        normalize3(lx, ly, lz);
        lambert = saturate(nx * lx + ny * ly + nz * lz);
    }
    // A light medium sees the shadow's depth as its light (shaders/gbuffer_decode.glsl).
    const float light = p.ambient + lambert;
    float intensity = saturate((p.medium == Medium::Light ? 1.0f - light : light) * p.oversaturation);
    float enhanced = std::pow(intensity, p.alpha);
    Vec4 rnd = bilinear(t.randomNoise, s[1] * p.grainScale, s[2] * p.grainScale, false);
    float grain = bilinear(t.contrastNoise, rnd.x * p.uScale, enhanced + rnd.y * p.vScale, true).x;
    float smudged = mix(enhanced, grain, p.ratio);

    float height = float(g.height);
    float su = (float(x) + 0.5f) / float(g.width), sv = (float(y) + 0.5f) / height;
    Vec4 paperTexel =
        bilinear(t.paperNormals, su * float(g.width) / height * p.paperScale, sv * p.paperScale, false);
    float px = (paperTexel.x * 2 - 1) * p.paperRelief, py = (paperTexel.y * 2 - 1) * p.paperRelief;
    float pz = std::max(paperTexel.z * 2 - 1, 1e-3f);
    normalize3(px, py, pz);
    float lx = p.paperLight.x, ly = p.paperLight.y, lz = p.paperLight.z;
    normalize3(lx, ly, lz);
    float paper = saturate(lx * px + ly * py + lz * pz);

    // The relief shades the paper, not the medium laid over it.
    float tone = mix(1.0f, smudged, coverage);
    return {mix(p.inkColor.x, p.paperColor.x * paper, tone), mix(p.inkColor.y, p.paperColor.y * paper, tone),
            mix(p.inkColor.z, p.paperColor.z * paper, tone)};
}

render::HostGBuffer syntheticGBuffer(uint32_t size, const Params& params, bool hasIntensity, uint32_t seed) {
    render::HostGBuffer g;
    g.width = g.height = size;
    g.hasIntensity = hasIntensity;
    g.normalCoverage.resize(size * size * 4);
    g.intensityUv.resize(size * size * 4);
    textures::Pcg32 rng(seed, 99);
    const float coverages[] = {1.0f, 1.0f, 1.0f, 0.5f, 0.0f};
    for (uint32_t by = 0; by < size; by += 2) {
        for (uint32_t bx = 0; bx < size; bx += 2) {
            float nx = rng.nextFloat() * 2 - 1, ny = rng.nextFloat() * 2 - 1, nz = rng.nextFloat() * 2 - 1;
            float length = std::sqrt(nx * nx + ny * ny + nz * nz) + 1e-3f;
            float coverage = coverages[rng.nextBelow(5)];
            float intensity = rng.nextFloat();
            // Texel centres of the 256x256 random-noise texture, before the pass multiplies by grainScale.
            float u = (float(rng.nextBelow(256)) + 0.5f) / 256.0f / params.grainScale;
            float v = (float(rng.nextBelow(256)) + 0.5f) / 256.0f / params.grainScale;
            for (uint32_t y = by; y < by + 2; ++y) {
                for (uint32_t x = bx; x < bx + 2; ++x) {
                    size_t i = (size_t(y) * size + x) * 4;
                    float* n = &g.normalCoverage[i];
                    n[0] = nx / length, n[1] = ny / length, n[2] = nz / length, n[3] = coverage;
                    float* s = &g.intensityUv[i];
                    s[0] = intensity, s[1] = u, s[2] = v, s[3] = 0.0f;
                }
            }
        }
    }
    return g;
}

} // namespace charcoal::testing
