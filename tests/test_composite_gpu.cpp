// The compositor's GPU step under the validation layers: an EXR G-buffer draws exactly what the same G-buffer
// handed to the renderer from memory draws.
#include "offline/exr/charcoal_profile.h"
#include "offline/frames/compositor.h"

#include "cli_runner.h"
#include "exr_test_files.h"
#include "gpu_test.h"
#include "offline/io/png.h"

#include <ImfStandardAttributes.h>

#include <algorithm>
#include <cstdlib>

namespace charcoal::testing {
namespace {

class CompositeGpu : public GpuTest {
protected:
    TempDir dir;

    // A charcoal-profile file of the synthetic scene, as `charcoal gbuffer` writes it.
    std::filesystem::path sceneFile(io::SampleType type) {
        raster::Camera camera{glm::mat4(1.0f), glm::mat4(1.0f), glm::vec3(0)};
        exr::GBufferExrOptions options;
        options.sampleType = type;
        std::filesystem::path path = dir / "scene.exr";
        exr::writeGBufferExr(path, sceneGBuffer(), camera, sceneLight(), options);
        return path;
    }
};

TEST_F(CompositeGpu, OwnProfileDrawsLikeTheHostGBuffer) {
    for (io::SampleType type : {io::SampleType::Half, io::SampleType::Float}) {
        for (frames::OutputFormat format : {frames::OutputFormat::Png8, frames::OutputFormat::ExrHalf}) {
            frames::CompositeSettings settings;
            settings.format = format;
            frames::DecodedFrame decoded =
                frames::decodeFrame(sceneFile(type), exr::CameraTrack::kSingleFileFrame, settings);
            frames::FrameRenderer renderer(device(), frames::drawingEncoding(settings));
            frames::RenderedFrame drawn = renderer.render(decoded, settings.params);

            render::OfflineRenderer reference(device(), {kExrWidth, kExrHeight},
                                              format == frames::OutputFormat::Png8
                                                  ? render::OutputEncoding::Srgb8
                                                  : render::OutputEncoding::LinearHalf);
            render::RenderedImage expected = reference.renderGBuffer(sceneGBuffer(), settings.params);
            EXPECT_EQ(drawn.image.rgba8, expected.rgba8);
            EXPECT_EQ(drawn.image.rgbaLinear, expected.rgbaLinear);
        }
    }
}

TEST_F(CompositeGpu, BlenderFileDrawsTheSphereOnPaper) {
    writeTestExr(dir / "b.exr", {blenderPart({"ViewLayer"}, true)});
    frames::CompositeSettings settings;
    frames::DecodedFrame decoded =
        frames::decodeFrame(dir / "b.exr", exr::CameraTrack::kSingleFileFrame, settings);
    frames::FrameRenderer renderer(device(), frames::drawingEncoding(settings));
    frames::RenderedFrame drawn = renderer.render(decoded, settings.params);
    ASSERT_EQ(drawn.image.width, uint32_t(kExrWidth));
    double sphere = 0, paper = 0;
    int sphereCount = 0, paperCount = 0;
    for (int y = 0; y < kExrHeight; ++y)
        for (int x = 0; x < kExrWidth; ++x) {
            double gray = drawn.image.rgba8[(size_t(y) * kExrWidth + size_t(x)) * 4] / 255.0;
            if (scenePixel(x, y).coverage > 0)
                sphere += gray, ++sphereCount;
            else
                paper += gray, ++paperCount;
        }
    // Charcoal on the sphere, bare paper around it: the zero normals of Blender's background were found.
    EXPECT_LT(sphere / sphereCount, paper / paperCount - 0.15);
    EXPECT_GT(paper / paperCount, 0.6);
}

// Camera-space normals with the file's worldToCamera, and Lambert from them: the pass turns the light into
// camera space instead of every normal into world space, and draws what the world-space file draws.
TEST_F(CompositeGpu, CameraSpaceNormalsDrawLikeWorldSpace) {
    Imath::M44f worldToCamera;
    worldToCamera.setEulerAngles(Imath::V3f(0.3f, 1.1f, -0.2f));
    auto file = [&](bool camera) {
        TestPart part;
        for (int c = 0; c < 3; ++c) {
            TestChannel channel = normalChannel(std::string("N.") + "XYZ"[c], c);
            if (camera)
                channel.value = [c, worldToCamera](const ScenePixel& p) {
                    Imath::V3f n(p.normal[0], p.normal[1], p.normal[2]), turned;
                    worldToCamera.multDirMatrix(n, turned);
                    return turned[c];
                };
            part.channels.push_back(channel);
        }
        part.channels.insert(part.channels.end(),
                             {uvChannel("uv.U", 0), uvChannel("uv.V", 1), coverageChannel("A")});
        part.attributes = [worldToCamera](Imf::Header& h) { Imf::addWorldToCamera(h, worldToCamera); };
        std::filesystem::path path = dir / (camera ? "camera.exr" : "world.exr");
        writeTestExr(path, {part});
        return path;
    };
    auto draw = [&](const std::filesystem::path& path, NormalSpace space) {
        frames::CompositeSettings settings;
        settings.interpretation.normalSpace = space;
        settings.interpretation.light = sceneLight();
        frames::DecodedFrame decoded =
            frames::decodeFrame(path, exr::CameraTrack::kSingleFileFrame, settings);
        EXPECT_FALSE(decoded.gbuffer.gbuffer.hasIntensity); // no intensity, no beauty: the pass's Lambert
        frames::FrameRenderer renderer(device(), frames::drawingEncoding(settings));
        return renderer.render(decoded, settings.params).image.rgba8;
    };
    std::vector<uint8_t> world = draw(file(false), NormalSpace::World);
    std::vector<uint8_t> camera = draw(file(true), NormalSpace::View);
    ASSERT_EQ(world.size(), camera.size());
    int worst = 0;
    size_t differing = 0;
    for (size_t i = 0; i < world.size(); ++i) {
        int d = std::abs(int(world[i]) - int(camera[i]));
        worst = std::max(worst, d);
        differing += d > 0;
    }
    // The same drawing up to the rounding of two different float paths to the same Lambert term.
    EXPECT_LE(worst, 2);
    EXPECT_LT(differing, world.size() / 50);
}

} // namespace
} // namespace charcoal::testing
