// Where the grain is anchored when an EXR has no UV (offline/exr/surface_position.h): a position pass is
// taken as it is; depth with the file's camera matrices becomes the world positions it was rendered from;
// depth alone, view-space positions through an assumed lens.
#include "offline/exr/gbuffer_from_exr.h"
#include "offline/exr/surface_position.h"

#include "cli_runner.h"
#include "exr_test_files.h"

#include <ImathMatrix.h>
#include <ImfStandardAttributes.h>
#include <gtest/gtest.h>

#include <cmath>

namespace charcoal::testing {
namespace {

exr::DecodedExr decode(const std::filesystem::path& path) {
    io::ExrFile file(path, 1);
    return exr::decodeGBuffer(file, exr::mapChannels(file, {}), {});
}

std::vector<TestChannel> withoutUv() {
    return {normalChannel("N.X", 0), normalChannel("N.Y", 1), normalChannel("N.Z", 2), coverageChannel("A"),
            beautyChannel("R", 0),   beautyChannel("G", 1),   beautyChannel("B", 2)};
}

// A pinhole camera at (0.3, -0.2, 5) looking down -z (OpenEXR camera space: +z forward), and its NDC.
struct TestCamera {
    Imath::M44f worldToCamera, worldToNdc;
    TestCamera() {
        Imath::M44f cameraToWorld;
        cameraToWorld.setTranslation(Imath::V3f(0.3f, -0.2f, 5.0f));
        cameraToWorld = Imath::M44f().setScale(Imath::V3f(1, 1, -1)) * cameraToWorld; // +z forward = world -z
        worldToCamera = cameraToWorld.inverse();
        // NDC x = 0.5 + 1.2 x / z, y = 0.5 - 1.6 y / z (square pixels at 64x48): camera to NDC, row vectors.
        Imath::M44f cameraToNdc(1.2f, 0, 0, 0, 0, -1.6f, 0, 0, 0.5f, 0.5f, 0, 1, 0, 0, 1, 0);
        worldToNdc = worldToCamera * cameraToNdc;
    }
    // The world point on the ray of pixel (x, y) at camera depth z.
    Imath::V3f pointAt(int x, int y, float z) const {
        const float sx = (float(x) + 0.5f) / kExrWidth, sy = (float(y) + 0.5f) / kExrHeight;
        Imath::V3f camera((sx - 0.5f) * z / 1.2f, (0.5f - sy) * z / 1.6f, z), world;
        worldToCamera.inverse().multVecMatrix(camera, world);
        return world;
    }
};

class SurfacePosition : public ::testing::Test {
protected:
    TempDir dir;
};

TEST_F(SurfacePosition, APositionPassIsTakenAsItIs) {
    std::vector<TestChannel> channels = withoutUv();
    const char* xyz[] = {"P.X", "P.Y", "P.Z"};
    for (int c = 0; c < 3; ++c)
        channels.push_back(
            {xyz[c], Imf::FLOAT, [c](const ScenePixel& p) { return p.uv[c % 2] * 3.0f + float(c); }});
    writeTestExr(dir / "p.exr", {{"", channels}});
    exr::DecodedExr decoded = decode(dir / "p.exr");
    EXPECT_EQ(decoded.anchor, exr::AnchorSource::Position);
    ASSERT_EQ(decoded.gbuffer.position.size(), size_t(kExrWidth) * kExrHeight * 4);
    const size_t centre = size_t(24) * kExrWidth + 40;
    ScenePixel pixel = scenePixel(40, 24);
    ASSERT_GT(pixel.coverage, 0);
    for (int c = 0; c < 3; ++c)
        EXPECT_FLOAT_EQ(decoded.gbuffer.position[centre * 4 + size_t(c)], pixel.uv[c % 2] * 3.0f + float(c));
}

TEST_F(SurfacePosition, DepthWithTheCameraMatricesGivesTheWorldPoints) {
    const TestCamera camera;
    std::vector<TestChannel> channels = withoutUv();
    channels.push_back({"Z", Imf::FLOAT, [](const ScenePixel& p) {
                            return p.coverage > 0 ? 2.0f + p.uv[0] : std::numeric_limits<float>::infinity();
                        }});
    TestPart part{"", channels};
    part.attributes = [&camera](Imf::Header& h) {
        Imf::addWorldToCamera(h, camera.worldToCamera);
        Imf::addWorldToNDC(h, camera.worldToNdc);
    };
    writeTestExr(dir / "z.exr", {part});
    exr::DecodedExr decoded = decode(dir / "z.exr");
    EXPECT_EQ(decoded.anchor, exr::AnchorSource::DepthAndCamera);
    for (auto [x, y] : {std::pair{40, 24}, std::pair{30, 20}, std::pair{36, 30}}) {
        ScenePixel pixel = scenePixel(x, y);
        ASSERT_GT(pixel.coverage, 0) << x << "," << y;
        const Imath::V3f want = camera.pointAt(x, y, 2.0f + pixel.uv[0]);
        const float* got = &decoded.gbuffer.position[(size_t(y) * kExrWidth + size_t(x)) * 4];
        EXPECT_NEAR(got[0], want.x, 1e-4f);
        EXPECT_NEAR(got[1], want.y, 1e-4f);
        EXPECT_NEAR(got[2], want.z, 1e-4f);
    }
}

TEST_F(SurfacePosition, DepthAloneIsSeenThroughTheAssumedLens) {
    std::vector<TestChannel> channels = withoutUv();
    channels.push_back({"Z", Imf::FLOAT, [](const ScenePixel& p) {
                            return p.coverage > 0 ? 4.0f : std::numeric_limits<float>::infinity();
                        }});
    writeTestExr(dir / "fov.exr", {{"", channels}});
    exr::DecodedExr decoded = decode(dir / "fov.exr");
    EXPECT_EQ(decoded.anchor, exr::AnchorSource::DepthAndFov);
    // At depth 4, the view's half-width is 4 tan(fov / 2): pixel centres spread evenly across it.
    const float halfWidth = 4.0f * std::tan(exr::kBlenderDefaultFovDegrees * 3.14159265f / 360.0f);
    const int x = 40, y = 24;
    const float* got = &decoded.gbuffer.position[(size_t(y) * kExrWidth + x) * 4];
    EXPECT_NEAR(got[0], ((x + 0.5f) / kExrWidth * 2.0f - 1.0f) * halfWidth, 1e-4f);
    EXPECT_NEAR(got[1], (1.0f - (y + 0.5f) / kExrHeight * 2.0f) * halfWidth * kExrHeight / kExrWidth, 1e-4f);
    EXPECT_FLOAT_EQ(got[2], -4.0f);
}

// Blender's Auto sensor fit: the lens's field of view spans the larger side, so a portrait frame's lens
// is the same lens turned, its height as wide as a landscape frame's width. Points at one depth then have
// the same spread on the larger side whichever way the frame is turned.
TEST_F(SurfacePosition, TheAssumedLensSpansThePortraitFramesHeight) {
    const int w = 30, h = 60;
    const std::vector<float> depth(size_t(w) * h, 2.0f);
    const std::vector<float> portrait = exr::positionsFromDepth(depth, w, h, {}, 90.0f);
    const std::vector<float> landscape = exr::positionsFromDepth(depth, h, w, {}, 90.0f);
    auto at = [](const std::vector<float>& p, int width, int x, int y) {
        return &p[(size_t(y) * width + x) * 4];
    };
    // tan 45 = 1: at depth 2 the larger side spans -2..2 at its edges.
    EXPECT_NEAR(at(portrait, w, 0, 0)[1], (1.0f - 1.0f / h) * 2.0f, 1e-5f) << "the top row, down the height";
    EXPECT_NEAR(at(portrait, w, 0, 0)[0], -(1.0f - 1.0f / w) * 2.0f * float(w) / h, 1e-5f) << "across";
    EXPECT_NEAR(at(landscape, h, 0, 0)[0], -(1.0f - 1.0f / h) * 2.0f, 1e-5f) << "the left column, across";
    EXPECT_NEAR(at(landscape, h, 0, 0)[1], (1.0f - 1.0f / w) * 2.0f * float(w) / h, 1e-5f) << "down";
}

TEST_F(SurfacePosition, NoUvPositionOrDepthNamesAllThree) {
    writeTestExr(dir / "none.exr", {{"", withoutUv()}});
    io::ExrFile file(dir / "none.exr", 1);
    try {
        exr::decodeGBuffer(file, exr::mapChannels(file, {}), {});
        ADD_FAILURE() << "decoded without any anchor for the grain";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("missing uv (uv.U/V, or a position in P.X/Y/Z, or depth in Z)"),
                  std::string::npos)
            << e.what();
    }
}

} // namespace
} // namespace charcoal::testing
