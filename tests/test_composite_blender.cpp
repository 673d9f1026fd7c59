// `charcoal composite` on a real Blender 3.4 Cycles multilayer EXR (tests/data/blender): detected with no
// flags, its view layer's passes mapped, the same drawing under every way of asking for it.
#include "composite_cli_fixture.h"
#include "offline/exr/channel_profiles.h"
#include "offline/exr/gbuffer_from_exr.h"
#include "offline/io/png.h"

namespace charcoal::testing {
namespace {

TEST_F(CompositeCli, RealBlenderCyclesFileCompositesWithNoFlags) {
    // Issue 3: a multilayer EXR written by Blender itself, not by our imitation of it, with no flags at all.
    const std::filesystem::path input = blenderFixture();
    ASSERT_TRUE(std::filesystem::exists(input)) << input;
    io::ExrFile file(input, 1);
    const std::vector<float> alpha = sourceAlpha(file);
    ASSERT_FALSE(alpha.empty()) << "the fixture has no ViewLayer.Combined.A";
    CliResult r = runCli({"composite", input.string(), "-o", (dir / "out.png").string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    EXPECT_TRUE(contains(r.out, "blender profile, view layer 'ViewLayer', intensity from beauty")) << r.out;
    ASSERT_TRUE(std::filesystem::exists(dir / "out.png"));
    io::ImageRgba8 image = io::readPng(dir / "out.png");
    ASSERT_EQ(image.width, uint32_t(file.width()));
    ASSERT_EQ(image.height, uint32_t(file.height()));

    // Default ink and paper are black and white, so every pixel is grey; the background is the bare paper
    // (light, its relief only), the covered region charcoal.
    double paper = 0, covered = 0;
    size_t paperCount = 0, coveredCount = 0;
    for (size_t p = 0; p < alpha.size(); ++p) {
        const uint8_t* rgba = &image.pixels[p * 4];
        ASSERT_TRUE(rgba[0] == rgba[1] && rgba[1] == rgba[2] && rgba[3] == 255) << "pixel " << p;
        const double gray = rgba[0] / 255.0;
        if (alpha[p] == 0) {
            EXPECT_GT(gray, 0.8) << "background pixel " << p << " is not paper";
            paper += gray, ++paperCount;
        } else if (alpha[p] == 1) {
            covered += gray, ++coveredCount;
        }
    }
    ASSERT_GT(paperCount, alpha.size() / 2);
    ASSERT_GT(coveredCount, alpha.size() / 10);
    EXPECT_GT(paper / double(paperCount), 0.8);
    EXPECT_LT(covered / double(coveredCount), paper / double(paperCount) - 0.15);

    // On a flat page every background pixel is exactly the lit paper tone (as in
    // Look.BackgroundIsTheBarePaper).
    r = composite({input.string(), "-o", (dir / "flat.png").string(), "--paper-relief", "0"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    io::ImageRgba8 flat = io::readPng(dir / "flat.png");
    const Vec3 l = Params{}.paperLight;
    const int expected = int(std::lround(l.z / std::sqrt(l.x * l.x + l.y * l.y + l.z * l.z) * 255.0f));
    size_t wrong = 0;
    for (size_t p = 0; p < alpha.size(); ++p)
        if (alpha[p] == 0 && std::abs(int(flat.pixels[p * 4]) - expected) > 1) ++wrong;
    EXPECT_EQ(wrong, 0u) << "background pixels that are not the paper tone " << expected;
}

TEST_F(CompositeCli, RealBlenderFileMapsItsViewLayerPasses) {
    const std::filesystem::path input = blenderFixture();
    ASSERT_TRUE(std::filesystem::exists(input)) << input;
    io::ExrFile file(input, 1);
    exr::ChannelMapping mapping = exr::mapChannels(file, {});
    EXPECT_EQ(mapping.profile->name, "blender");
    EXPECT_EQ(mapping.layer, "ViewLayer");
    auto names = [&](exr::Role role) {
        std::string out;
        for (const io::ExrChannel* c : mapping[role])
            out += (out.empty() ? "" : " ") + c->name;
        return out;
    };
    EXPECT_EQ(names(exr::Role::Normal), "ViewLayer.Normal.X ViewLayer.Normal.Y ViewLayer.Normal.Z");
    EXPECT_EQ(names(exr::Role::Uv), "ViewLayer.UV.U ViewLayer.UV.V"); // not the pass's third, UV.A
    EXPECT_EQ(names(exr::Role::Beauty), "ViewLayer.Combined.R ViewLayer.Combined.G ViewLayer.Combined.B");
    EXPECT_EQ(names(exr::Role::Coverage), "ViewLayer.Combined.A");
    EXPECT_EQ(names(exr::Role::Depth), "ViewLayer.Depth.Z");
    EXPECT_FALSE(mapping.has(exr::Role::Intensity));

    // Without alpha, coverage comes from depth: Cycles writes exactly 1e10 where no sample hit a surface.
    // Fully covered pixels are covered by depth too, background stays background (edge pixels may differ:
    // Cycles leaves 1e10 in some partly covered ones).
    const std::vector<float> alpha = sourceAlpha(file);
    exr::ChannelMapping depthOnly = mapping;
    depthOnly.roles[size_t(exr::Role::Coverage)].clear();
    exr::DecodedExr decoded = exr::decodeGBuffer(file, depthOnly, {});
    size_t covered = 0, wrong = 0;
    for (size_t p = 0; p < alpha.size(); ++p) {
        const float coverage = decoded.gbuffer.normalCoverage[p * 4 + 3];
        covered += coverage > 0;
        if ((alpha[p] == 1 && coverage != 1) || (alpha[p] == 0 && coverage != 0)) ++wrong;
    }
    EXPECT_EQ(wrong, 0u);
    EXPECT_GT(covered, alpha.size() / 10);

    // --profile blender finds the same layer and draws the same picture as detection.
    CliResult detected = composite({input.string(), "-o", (dir / "auto.png").string()});
    ASSERT_EQ(detected.exitCode, 0) << detected.err;
    CliResult r = composite({input.string(), "-o", (dir / "blender.png").string(), "--profile", "blender"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "blender profile, view layer 'ViewLayer'")) << r.out;
    EXPECT_EQ(readFile(dir / "blender.png"), readFile(dir / "auto.png"));
    r = composite({input.string(), "-o", (dir / "layer.png").string(), "--layer", "ViewLayer"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(readFile(dir / "layer.png"), readFile(dir / "auto.png"));

    // Blender's Normal pass is world space, the default: Lambert from the normals needs no flag, and camera
    // space cannot be assumed (Blender writes no worldToCamera).
    r = composite({input.string(), "-o", (dir / "lambert.png").string(), "--intensity", "lambert"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    r = composite({input.string(), "-o", (dir / "world.png").string(), "--intensity", "lambert",
                   "--normal-space", "world"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(readFile(dir / "world.png"), readFile(dir / "lambert.png"));
    r = composite({input.string(), "-o", (dir / "camera.png").string(), "--intensity", "lambert",
                   "--normal-space", "camera"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "no worldToCamera attribute")) << r.err;
}

} // namespace
} // namespace charcoal::testing
