// Clean silhouettes (issue 10): the built-in raster G-buffer multisampled and resolved to fractional
// coverage. Each promise is checked at 4 samples and shown not to hold at 1, so the tests can fail.
#include "gpu_test.h"
#include "offline/render/offline_renderer.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace charcoal::testing {
namespace {

constexpr VkExtent2D kExtent{256, 256};

raster::Mesh bunny() {
    return raster::loadMesh("/usr/share/glmark2/models/bunny.obj", raster::UpAxis::Y);
}

// A unit square facing +Z, turned about Z by `degrees`: seen head-on, its edges are straight lines at that
// angle to the pixel grid.
raster::Mesh turnedSquare(float degrees) {
    const float a = glm::radians(degrees), c = std::cos(a), s = std::sin(a);
    raster::Mesh mesh;
    for (glm::vec2 corner : {glm::vec2{-1, -1}, glm::vec2{1, -1}, glm::vec2{1, 1}, glm::vec2{-1, 1}})
        mesh.vertices.push_back({{c * corner.x - s * corner.y, s * corner.x + c * corner.y, 0},
                                 {0, 0, 1},
                                 {corner.x * 0.5f + 0.5f, corner.y * 0.5f + 0.5f}});
    mesh.indices = {0, 1, 2, 0, 2, 3};
    const raster::BoundingSphere bounds = raster::boundingSphere(mesh.vertices);
    mesh.boundsCenter = bounds.center, mesh.boundsRadius = bounds.radius;
    return mesh;
}

// The G-buffer's coverage, row-major.
std::vector<float> coverageOf(const render::HostGBuffer& g) {
    std::vector<float> coverage(size_t(g.width) * g.height);
    for (size_t p = 0; p < coverage.size(); ++p)
        coverage[p] = g.normalCoverage[p * 4 + 3];
    return coverage;
}

struct SilhouetteCount {
    size_t pixels = 0;     // covered pixels with an uncovered 4-neighbour, or partly covered ones
    size_t fractional = 0; // of those, coverage strictly between 0 and 1
};

SilhouetteCount silhouette(const std::vector<float>& coverage, uint32_t width, uint32_t height) {
    SilhouetteCount count;
    for (uint32_t y = 1; y + 1 < height; ++y)
        for (uint32_t x = 1; x + 1 < width; ++x) {
            const float c = coverage[size_t(y) * width + x];
            if (c <= 0) continue;
            const bool edge = c < 1 || coverage[size_t(y) * width + x - 1] <= 0 ||
                              coverage[size_t(y) * width + x + 1] <= 0 ||
                              coverage[size_t(y - 1) * width + x] <= 0 ||
                              coverage[size_t(y + 1) * width + x] <= 0;
            if (!edge) continue;
            ++count.pixels;
            if (c < 1) ++count.fractional;
        }
    return count;
}

class Silhouettes : public GpuTest {
protected:
    render::HostGBuffer rasterize(const raster::Mesh& mesh, uint32_t samples,
                                  const raster::CameraSettings& camera) {
        render::OfflineRenderer renderer(device(), kExtent, render::OutputEncoding::Srgb8, samples);
        renderer.setMesh(mesh);
        renderer.renderMesh(kExtent, camera, Params{});
        return renderer.readGBuffer();
    }
};

TEST_F(Silhouettes, AtFourSamplesMostOfTheBunnysSilhouetteIsFractionallyCovered) {
    for (uint32_t samples : {1u, 4u}) {
        render::HostGBuffer g = rasterize(bunny(), samples, raster::CameraSettings{});
        SilhouetteCount count = silhouette(coverageOf(g), g.width, g.height);
        ASSERT_GT(count.pixels, 200u) << "the bunny should have a silhouette at 256x256";
        const double share = double(count.fractional) / double(count.pixels);
        std::printf("%u sample(s): %zu of %zu silhouette pixels fractional (%.1f%%)\n", samples,
                    count.fractional, count.pixels, 100 * share);
        if (samples == 1)
            EXPECT_EQ(count.fractional, 0u) << "one sample can only cover or not";
        else
            EXPECT_GE(share, 0.5);
    }
}

// The image of a straight edge at 9.5 degrees to the rows (a pixel's rise every 6 columns): drawn through the
// coverage debug view, the edge's height in each column is the column's summed coverage. One sample per
// pixel steps it a whole pixel every 6 columns; 4 samples must move it at least every 2.
TEST_F(Silhouettes, ATurnedSquaresEdgeHasNoStairStepLongerThanTwoPixels) {
    raster::CameraSettings headOn;
    headOn.yawDegrees = 0, headOn.pitchDegrees = 0;
    Params coverageView;
    coverageView.debugView = DebugView::Coverage;
    for (uint32_t samples : {1u, 4u}) {
        render::OfflineRenderer renderer(device(), kExtent, render::OutputEncoding::Srgb8, samples);
        renderer.setMesh(turnedSquare(9.5f));
        render::RenderedImage image = renderer.renderMesh(kExtent, headOn, coverageView);
        // The top edge runs across the middle half of the frame; each column's coverage summed over the upper
        // half (the edge and the square's inside below it down to the middle row).
        const uint32_t x0 = kExtent.width * 3 / 8, x1 = kExtent.width * 5 / 8;
        std::vector<double> height;
        for (uint32_t x = x0; x < x1; ++x) {
            double sum = 0;
            for (uint32_t y = 0; y < kExtent.height / 2; ++y)
                sum += image.rgba8[(size_t(y) * kExtent.width + x) * 4] / 255.0;
            height.push_back(sum);
        }
        size_t longest = 1, run = 1;
        for (size_t i = 1; i < height.size(); ++i) {
            run = std::abs(height[i] - height[i - 1]) < 0.02 ? run + 1 : 1;
            longest = std::max(longest, run);
        }
        std::printf("%u sample(s): the edge's longest flat run is %zu columns\n", samples, longest);
        ASSERT_GT(height.back() - height.front(), 8.0) << "the edge should rise across the measured columns";
        if (samples == 1)
            EXPECT_GE(longest, 5u) << "one sample should show the stair steps this test exists to catch";
        else
            EXPECT_LE(longest, 2u);
    }
}

// Edge pixels blend the surface's own shading with the paper by their coverage: the resolve averages only
// the covered samples, so no background normal or intensity leaks in (no dark or light halo).
TEST_F(Silhouettes, PartlyCoveredPixelsCarryTheSurfacesOwnValues) {
    render::HostGBuffer g = rasterize(turnedSquare(9.5f), 4, raster::CameraSettings{0, 0});
    size_t partial = 0;
    for (size_t p = 0; p < size_t(g.width) * g.height; ++p) {
        const float c = g.normalCoverage[p * 4 + 3];
        if (c <= 0 || c >= 1) continue;
        ++partial;
        const glm::vec3 n{g.normalCoverage[p * 4], g.normalCoverage[p * 4 + 1], g.normalCoverage[p * 4 + 2]};
        ASSERT_NEAR(glm::length(n), 1.0f, 1e-3f) << "pixel " << p;
        ASSERT_NEAR(n.z, 1.0f, 1e-3f) << "pixel " << p << ": the square faces +Z";
        const float u = g.intensityUv[p * 4 + 1], v = g.intensityUv[p * 4 + 2];
        ASSERT_TRUE(u > -0.01f && u < 1.01f && v > -0.01f && v < 1.01f)
            << "pixel " << p << ": UV " << u << "," << v << " is not on the square";
    }
    EXPECT_GT(partial, 400u);
}

} // namespace
} // namespace charcoal::testing
