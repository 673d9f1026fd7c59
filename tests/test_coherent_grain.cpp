// The coherent grain's own promises (docs/grain.md), each a property of rendered images that the classic
// grain, where it applies, is shown to break: it holds still under sub-pixel camera motion and under small
// tone changes, keeps its size on screen with distance, only adds ink as the tone darkens, and draws the
// same grain anchored on a position as on the UV.
#include "drawing_params.h"
#include "gpu_test.h"
#include "offline/imagediff/grain_metrics.h"
#include "offline/render/figure_views.h"
#include "offline/render/offline_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace charcoal::testing {
namespace {

constexpr uint32_t kSide = 128;

using render::figureMask;
using render::grayOf;

// A flat, fully covered surface facing +z at one intensity, its UV (and, optionally, its position) a
// uniform stretch of the pixel grid: `texelsPerPixel` units of UV per 100 pixels.
render::HostGBuffer flatSurface(float intensity, bool withPosition, float unitsPerPixel = 0.004f) {
    render::HostGBuffer g;
    g.width = g.height = kSide;
    const size_t n = size_t(kSide) * kSide;
    g.normalCoverage.resize(n * 4);
    g.intensityUv.resize(n * 4);
    if (withPosition) g.position.resize(n * 4);
    for (uint32_t y = 0; y < kSide; ++y)
        for (uint32_t x = 0; x < kSide; ++x) {
            const size_t i = (size_t(y) * kSide + x) * 4;
            const float u = 0.37f + float(x) * unitsPerPixel, v = 0.61f + float(y) * unitsPerPixel;
            float* nc = &g.normalCoverage[i];
            nc[0] = 0, nc[1] = 0, nc[2] = 1, nc[3] = 1;
            float* iuv = &g.intensityUv[i];
            iuv[0] = intensity, iuv[1] = u, iuv[2] = v, iuv[3] = 0;
            if (withPosition)
                g.position[i] = u, g.position[i + 1] = v, g.position[i + 2] = 0, g.position[i + 3] = 0;
        }
    return g;
}

// The intensity whose enhanced tone is `tone` under the default Params (E = ((ambient + I) o)^alpha).
float intensityForTone(float tone) {
    const Params p;
    return std::pow(tone, 1.0f / p.alpha) / p.oversaturation - p.ambient;
}

class CoherentGrain : public GpuTest {
protected:
    render::RenderedImage draw(const render::HostGBuffer& g, Params params = grainAlone()) {
        render::OfflineRenderer renderer(device(), {g.width, g.height}, render::OutputEncoding::Srgb8);
        params.paperRelief = 0; // the grain alone
        return renderer.renderGBuffer(g, params);
    }

    // The scene's frames at two camera settings: the figure's changed fraction (eroded 3 px).
    double changedUnderYaw(const raster::Mesh& mesh, raster::CameraSettings camera, GrainModel model,
                           Vec3 light) {
        Params params = grainAlone();
        params.grain = model;
        params.light = light;
        return changedUnderYaw(mesh, camera, params);
    }
    double changedUnderYaw(const raster::Mesh& mesh, raster::CameraSettings camera, const Params& params) {
        render::OfflineRenderer renderer(device(), {256, 256}, render::OutputEncoding::Srgb8);
        renderer.setMesh(mesh);
        render::RenderedImage a = renderer.renderMesh({256, 256}, camera, params);
        imagediff::Mask mask = figureMask(renderer.readGBuffer());
        camera.yawDegrees += 0.05f;
        render::RenderedImage b = renderer.renderMesh({256, 256}, camera, params);
        return imagediff::changedFraction(grayOf(a), grayOf(b), mask, 32);
    }

    double wavelengthAt(const raster::Mesh& mesh, float distance, GrainModel model) {
        render::OfflineRenderer renderer(device(), {768, 768}, render::OutputEncoding::Srgb8);
        renderer.setMesh(mesh);
        Params params = grainAlone();
        params.grain = model;
        params.paperRelief = 0;
        params.light = {0.956f, 0, 0.294f}; // a mid tone on the quad facing +z
        render::RenderedImage image = renderer.renderMesh({768, 768}, {0, 0, distance, 30}, params);
        return imagediff::grainWavelength(grayOf(image), figureMask(renderer.readGBuffer()), 128);
    }
};

TEST_F(CoherentGrain, APositionAnchorDrawsTheUvAnchorsGrainOnAFlatSurface) {
    // Position (u, v, 0) with its geometric normal along z: the triplanar weights select the xy plane alone,
    // so the grain is the UV's, texel for texel, away from the image's border.
    render::RenderedImage byUv = draw(flatSurface(intensityForTone(0.35f), false));
    render::RenderedImage byPosition = draw(flatSurface(intensityForTone(0.35f), true));
    size_t differing = 0, inked = 0;
    for (uint32_t y = 2; y + 2 < kSide; ++y)
        for (uint32_t x = 2; x + 2 < kSide; ++x) {
            const size_t i = (size_t(y) * kSide + x) * 4;
            differing += std::abs(int(byUv.rgba8[i]) - int(byPosition.rgba8[i])) > 1;
            inked += byPosition.rgba8[i] < 128;
        }
    EXPECT_EQ(differing, 0u);
    EXPECT_GT(inked, size_t(kSide) * kSide / 20) << "a mid tone should show grain";
}

TEST_F(CoherentGrain, ADarkerToneOnlyAddsAndDeepensInk) {
    render::RenderedImage light = draw(flatSurface(intensityForTone(0.45f), false));
    render::RenderedImage dark = draw(flatSurface(intensityForTone(0.30f), false));
    size_t lighter = 0, darker = 0;
    for (size_t i = 0; i < light.rgba8.size(); i += 4) {
        lighter += dark.rgba8[i] > light.rgba8[i] + 1;
        darker += dark.rgba8[i] + 1 < light.rgba8[i];
    }
    EXPECT_EQ(lighter, 0u) << "a pixel got lighter when the tone darkened";
    EXPECT_GT(darker, light.rgba8.size() / 4 / 4) << "the darker tone should add ink";
}

TEST_F(CoherentGrain, AToneChangeOf1Of255ChangesAlmostNoPixel) {
    const Params p;
    const float tone = 0.35f;
    const float dToneDIntensity = p.alpha * p.oversaturation * std::pow(tone, (p.alpha - 1.0f) / p.alpha);
    const imagediff::Mask all(size_t(kSide) * kSide, 1);
    for (GrainModel model : {GrainModel::Coherent, GrainModel::Classic}) {
        Params params = grainAlone();
        params.grain = model;
        render::RenderedImage a = draw(flatSurface(intensityForTone(tone), false), params);
        render::RenderedImage b =
            draw(flatSurface(intensityForTone(tone) + (1.0f / 255.0f) / dToneDIntensity, false), params);
        const double changed = imagediff::changedFraction(grayOf(a), grayOf(b), all, 32);
        std::printf("%s: %.2f %% of pixels change by more than 32/255\n",
                    model == GrainModel::Classic ? "classic" : "coherent", 100 * changed);
        if (model == GrainModel::Coherent)
            EXPECT_LE(changed, 0.02);
        else
            EXPECT_GT(changed, 0.10) << "the classic grain re-rolls on a tone change: the test must see it";
    }
}

TEST_F(CoherentGrain, HoldsStillUnderSubPixelCameraMotionOnAFloor) {
    // Issue 9's floor: the UV-mapped quad seen at pitch 75, its grain moving by ~0.15 px.
    raster::Mesh quad =
        raster::loadMesh(std::filesystem::path(CHARCOAL_TEST_DATA_DIR) / "meshes" / "quad.obj");
    const Vec3 light{0.956f, 0, 0.294f};
    double coherent = changedUnderYaw(quad, {0, 75, 0, 30}, GrainModel::Coherent, light);
    double classic = changedUnderYaw(quad, {0, 75, 0, 30}, GrainModel::Classic, light);
    std::printf(
        "0.05 degree yaw: coherent %.2f %%, classic %.2f %% of the floor changes by more than 32/255\n",
        100 * coherent, 100 * classic);
    EXPECT_LE(coherent, 0.03);
    EXPECT_GT(classic, 0.05) << "the classic grain shimmers here: the test must see it";
}

// The drawing itself (the default Params: marks and lines over the coherent grain's tone) on the same
// floor. Our raster G-buffer stores the UV in half floats, whose steps the marks once followed: read as
// stored, the drawing changed on 0.57 % of the floor under this yaw; 0.11 % now (smooth_uv.glsl).
TEST_F(CoherentGrain, TheDrawingHoldsStillUnderSubPixelCameraMotionOnAFloor) {
    raster::Mesh quad =
        raster::loadMesh(std::filesystem::path(CHARCOAL_TEST_DATA_DIR) / "meshes" / "quad.obj");
    Params params = asLit(); // the light sets the tone: a mid-tone, laid in marks
    const float lambert = std::pow(0.5f, 1.0f / params.alpha) / params.oversaturation - params.ambient;
    params.light = {std::sqrt(1.0f - lambert * lambert), 0, lambert}; // the quad faces +z
    const double drawing = changedUnderYaw(quad, {0, 75, 0, 30}, params);
    std::printf("0.05 degree yaw: the drawing changes on %.2f %% of the floor by more than 32/255\n",
                100 * drawing);
    EXPECT_LE(drawing, 0.003);
}

TEST_F(CoherentGrain, KeepsItsSizeOnScreenAtFiveTimesTheDistance) {
    raster::Mesh quad =
        raster::loadMesh(std::filesystem::path(CHARCOAL_TEST_DATA_DIR) / "meshes" / "quad.obj");
    for (GrainModel model : {GrainModel::Coherent, GrainModel::Classic}) {
        const double near = wavelengthAt(quad, 1.6f, model), far = wavelengthAt(quad, 8.0f, model);
        std::printf("%s: wavelength %.2f px near, %.2f px far\n",
                    model == GrainModel::Classic ? "classic" : "coherent", near, far);
        ASSERT_GT(near, 0);
        ASSERT_GT(far, 0);
        if (model == GrainModel::Coherent) {
            EXPECT_GE(near / far, 0.8);
            EXPECT_LE(near / far, 1.25);
        } else {
            EXPECT_GT(near / far, 1.25) << "the classic grain magnifies close up: the test must see it";
        }
    }
}

} // namespace
} // namespace charcoal::testing
