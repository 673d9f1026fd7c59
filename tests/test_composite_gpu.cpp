// The compositor's GPU step under the validation layers: an EXR G-buffer draws exactly what the same G-buffer
// handed to the renderer from memory draws.
#include "offline/exr/charcoal_profile.h"
#include "offline/frames/compositor.h"

#include "cli_runner.h"
#include "exr_test_files.h"
#include "gpu_test.h"
#include "offline/io/png.h"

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
            frames::DecodedFrame decoded = frames::decodeFrame(sceneFile(type), settings);
            frames::FrameRenderer renderer(device(), format);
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
    frames::DecodedFrame decoded = frames::decodeFrame(dir / "b.exr", settings);
    frames::FrameRenderer renderer(device(), settings.format);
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

} // namespace
} // namespace charcoal::testing
