// `charcoal composite` on a real Blender 3.4 Cycles multilayer EXR (tests/data/blender): detected with no
// flags, its view layer's passes mapped, the same drawing under every way of asking for it, and drawn
// without its UV pass too.
#include "composite_cli_fixture.h"

#include "offline/exr/channel_profiles.h"
#include "offline/exr/gbuffer_from_exr.h"
#include "offline/io/png.h"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include <glm/glm.hpp>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>

namespace charcoal::testing {
namespace {

// A copy of the fixture without the channels whose names contain `drop`.
void writeWithout(const std::filesystem::path& from, const std::filesystem::path& to,
                  const std::string& drop) {
    rewriteExr(from, to, [&](const std::string& channel) { return channel.find(drop) == std::string::npos; },
               {});
}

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

    // The default ink is black and the paper cream, so every pixel is the paper's colour at some shade (its
    // red, green and blue in the paper's proportions, within a byte's rounding); the background is the bare
    // paper (light, its relief only) but for the shadow set on it beneath the object
    // (Params::groundShadow), the covered region charcoal. Tones are read relative to the paper's red.
    const Vec3 paperColour = Params{}.paperColor;
    const size_t width = image.width, middleRow = middleCoveredRow(alpha, width);
    double paper = 0, covered = 0;
    size_t paperCount = 0, coveredCount = 0;
    for (size_t p = 0; p < alpha.size(); ++p) {
        const uint8_t* rgba = &image.pixels[p * 4];
        ASSERT_EQ(rgba[3], 255) << "pixel " << p;
        ASSERT_NEAR(rgba[1], rgba[0] * paperColour.y / paperColour.x, 1.0) << "pixel " << p;
        ASSERT_NEAR(rgba[2], rgba[0] * paperColour.z / paperColour.x, 1.0) << "pixel " << p;
        const double gray = rgba[0] / 255.0 / paperColour.x;
        if (alpha[p] == 0) {
            if (p / width < middleRow) EXPECT_GT(gray, 0.8) << "background pixel " << p << " is not paper";
            paper += gray, ++paperCount;
        } else if (alpha[p] == 1) {
            covered += gray, ++coveredCount;
        }
    }
    ASSERT_GT(paperCount, alpha.size() / 2);
    ASSERT_GT(coveredCount, alpha.size() / 10);
    EXPECT_GT(paper / double(paperCount), 0.8);
    EXPECT_LT(covered / double(coveredCount), paper / double(paperCount) - 0.15);

    // On a flat page, with no shadow set on it, every background pixel is exactly the lit paper tone (as
    // in Look.BackgroundIsTheBarePaper).
    r = composite(
        {input.string(), "-o", (dir / "flat.png").string(), "--paper-relief", "0", "--ground-shadow", "0"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    io::ImageRgba8 flat = io::readPng(dir / "flat.png");
    const int expected = int(std::lround(255.0f * paperColour.x)); // bare flat paper is the paper colour
    size_t wrong = 0;
    for (size_t p = 0; p < alpha.size(); ++p)
        if (alpha[p] == 0 && std::abs(int(flat.pixels[p * 4]) - expected) > 1) ++wrong;
    EXPECT_EQ(wrong, 0u) << "background pixels that are not the paper tone " << expected;
}

// Issue 9: Blender's UV pass is off by default (and EEVEE writes none). Without it the grain is anchored on
// positions reconstructed from the depth pass through Blender's default lens, with one warning that says so,
// and the file composites with no flags, drawing grain on the same surfaces.
TEST_F(CompositeCli, RealBlenderFileWithoutItsUvPassCompositesWithNoFlags) {
    writeWithout(blenderFixture(), dir / "no_uv.exr", ".UV.");
    {
        io::ExrFile file(dir / "no_uv.exr", 1);
        for (const io::ExrChannel& channel : file.channels())
            ASSERT_EQ(channel.name.find(".UV."), std::string::npos) << channel.name;
    }
    CliResult r =
        runCli({"composite", (dir / "no_uv.exr").string(), "-o", (dir / "no_uv.png").string(), "--validate"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "grain on depth+fov")) << r.out;
    size_t warnings = 0;
    for (size_t at = r.err.find("warning:"); at != std::string::npos; at = r.err.find("warning:", at + 1))
        ++warnings;
    EXPECT_EQ(warnings, 1u) << r.err;
    EXPECT_TRUE(contains(r.err, "no UV or position pass and no camera matrices")) << r.err;
    EXPECT_TRUE(contains(r.err, "--fov")) << r.err;

    // The same surfaces drawn, with grain: the covered pixels are dark and vary as much as the UV drawing's.
    CliResult withUv = runCli({"composite", blenderFixture().string(), "-o", (dir / "uv.png").string()});
    ASSERT_EQ(withUv.exitCode, 0) << withUv.err;
    io::ExrFile file(blenderFixture(), 1);
    const std::vector<float> alpha = sourceAlpha(file);
    io::ImageRgba8 a = io::readPng(dir / "no_uv.png"), b = io::readPng(dir / "uv.png");
    double meanA = 0, meanB = 0, varA = 0, varB = 0;
    size_t n = 0;
    for (size_t p = 0; p < alpha.size(); ++p)
        if (alpha[p] == 1) meanA += a.pixels[p * 4], meanB += b.pixels[p * 4], ++n;
    ASSERT_GT(n, alpha.size() / 10);
    meanA /= double(n), meanB /= double(n);
    for (size_t p = 0; p < alpha.size(); ++p)
        if (alpha[p] == 1)
            varA += std::pow(a.pixels[p * 4] - meanA, 2), varB += std::pow(b.pixels[p * 4] - meanB, 2);
    EXPECT_NEAR(meanA, meanB, 8.0) << "the same tones";
    EXPECT_GT(varA, 0.5 * varB) << "grain as strong as on the UV";
    EXPECT_NE(a.pixels, b.pixels) << "another anchor, other grains";

    // With the camera from a track (as the add-on writes it) the positions come from that camera: no
    // approximation, no warning. A pinhole at the origin looking along +z, 1.39 focal lengths per image
    // width (Blender's 50 mm on 36 mm), as OpenEXR's row-vector matrices.
    std::ofstream(dir / "track.json") << R"({"charcoal_camera_track": 1, "frames": [{"frame": 1,
              "worldToCamera": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1],
              "worldToNDC": [1.3889,0,0,0, 0,-1.8519,0,0, 0.5,0.5,0,1, 0,0,1,0]}]})";
    CliResult tracked =
        runCli({"composite", (dir / "no_uv.exr").string(), "-o", (dir / "tracked.png").string(),
                "--camera-track", (dir / "track.json").string(), "--validate"});
    ASSERT_EQ(tracked.exitCode, 0) << tracked.err;
    EXPECT_TRUE(contains(tracked.out, "grain on depth+camera")) << tracked.out;
    EXPECT_TRUE(contains(tracked.out, "camera from the track")) << tracked.out;
    EXPECT_EQ(tracked.err, "");
}

// Issue 13: a Blender render lacking a pass is refused with where Blender enables it, not only the names.
// Without UV and Z nothing anchors the grain.
TEST_F(CompositeCli, RealBlenderFileWithoutUvAndDepthSaysWhereBlenderEnablesThem) {
    writeWithout(blenderFixture(), dir / "no_uv.exr", ".UV.");
    writeWithout(dir / "no_uv.exr", dir / "no_uv_z.exr", ".Depth.");
    CliResult r = runCli({"composite", (dir / "no_uv_z.exr").string(), "-o", (dir / "x.png").string()});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_TRUE(contains(r.err, "missing uv")) << r.err;
    EXPECT_TRUE(contains(r.err, "in Blender: View Layer Properties > Passes > Data > Normal")) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
}

// The fixture's camera (tests/data/blender/make_fixture.py: at (0.4, -5.6, 2.4), looking at (0, 0, 0.85)
// with Blender's up, Z; a 35 mm lens on the 36 mm sensor fitted across the 160x120 picture), in OpenEXR's
// conventions, as the add-on's camera track gives it.
exr::CameraMatrices fixtureCamera() {
    const glm::dvec3 eye(0.4, -5.6, 2.4), target(0.0, 0.0, 0.85);
    const glm::dvec3 forward = glm::normalize(target - eye);
    const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(0, 0, 1)));
    const glm::dvec3 up = glm::cross(right, forward);
    // Camera space +x right, +y up, +z forward; NDC x = 0.5 + f X / Z, y = 0.5 - f a Y / Z with f the focal
    // length over the sensor width and a the picture's aspect.
    const double f = 35.0 / 36.0, a = 160.0 / 120.0;
    exr::Matrix44 worldToCamera{}, worldToNdc{};
    const glm::dvec3 axes[3] = {right, up, forward};
    for (int c = 0; c < 3; ++c) { // row-vector matrices: column c holds camera axis c
        for (int r = 0; r < 3; ++r)
            worldToCamera[size_t(r * 4 + c)] = float(axes[c][r]);
        worldToCamera[size_t(12 + c)] = float(-glm::dot(axes[c], eye));
    }
    worldToCamera[15] = 1;
    // NDC columns from camera coordinates (X, Y, Z, 1): x' = f X + 0.5 Z, y' = -f a Y + 0.5 Z, z' = 1, w' = Z.
    const double toNdc[4][4] = {{f, 0, 0, 0}, {0, -f * a, 0, 0}, {0.5, 0.5, 0, 1}, {0, 0, 1, 0}};
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) {
            double v = 0;
            for (int k = 0; k < 4; ++k)
                v += double(worldToCamera[size_t(r * 4 + k)]) * toNdc[k][c];
            worldToNdc[size_t(r * 4 + c)] = float(v);
        }
    return {worldToCamera, worldToNdc};
}

// Blender's Depth pass is the camera-space z, not the distance along the ray, in Cycles and in EEVEE: with
// the true camera, the positions reconstructed from it for the fixture's sphere (radius 1 about
// (-1.25, 0.3, 1)) lie on the sphere. So a Blender file without UV (EEVEE writes none), given its camera by
// a track, has its grain on the real surfaces.
class BlenderDepth : public ::testing::TestWithParam<const char*> {};

TEST_P(BlenderDepth, PositionsFromItAndTheCameraLieOnTheSurfaces) {
    io::ExrFile file(std::filesystem::path(CHARCOAL_TEST_DATA_DIR) / "blender" / GetParam(), 1);
    exr::ChannelMapping mapping = exr::mapChannels(file, {});
    mapping.roles[size_t(exr::Role::Uv)].clear(); // as if the UV pass were off
    exr::Interpretation how;
    how.camera = fixtureCamera();
    const exr::DecodedExr decoded = exr::decodeGBuffer(file, mapping, how);
    ASSERT_EQ(decoded.anchor, exr::AnchorSource::DepthAndCamera);
    const glm::dvec3 centre(-1.25, 0.3, 1.0);
    const std::vector<float>& position = decoded.gbuffer.position;
    double largest = 0, sum = 0;
    size_t count = 0;
    for (size_t p = 0; p < position.size() / 4; ++p) {
        if (decoded.gbuffer.normalCoverage[p * 4 + 3] < 1) continue; // whole pixels only: no silhouette blend
        const glm::dvec3 at(position[p * 4], position[p * 4 + 1], position[p * 4 + 2]);
        const double off = std::abs(glm::length(at - centre) - 1.0);
        if (glm::length(at - centre) > 1.3) continue; // Suzanne and the cube
        largest = std::max(largest, off), sum += off, ++count;
    }
    std::printf("%s: %zu sphere pixels, their positions %.5f from the sphere on average, %.5f at most\n",
                GetParam(), count, sum / double(count), largest);
    ASSERT_GT(count, 500u);
    EXPECT_LT(largest, 0.01);
}

// The fixture's camera as a one-frame camera track (docs/composite.md, "Camera tracks").
void writeFixtureTrack(const std::filesystem::path& path) {
    const exr::CameraMatrices camera = fixtureCamera();
    auto list = [](const exr::Matrix44& m) {
        std::string out;
        for (float v : m)
            out += (out.empty() ? "" : ", ") + std::to_string(v);
        return "[" + out + "]";
    };
    std::ofstream(path) << "{\"charcoal_camera_track\": 1, \"frames\": [{\"frame\": 1, \"worldToCamera\": "
                        << list(*camera.worldToCamera) << ", \"worldToNDC\": " << list(*camera.worldToNdc)
                        << "}]}";
}

// EEVEE writes no UV pass: with the scene's camera from a track its grain goes on the positions, no
// approximation and no warning; without one, on the --fov approximation, said once.
TEST_F(CompositeCli, RealEeveeFileWithItsCameraTrackAnchorsOnPositions) {
    const std::filesystem::path eevee =
        std::filesystem::path(CHARCOAL_TEST_DATA_DIR) / "blender" / "eevee_multilayer.exr";
    writeFixtureTrack(dir / "track.json");
    CliResult tracked = runCli({"composite", eevee.string(), "-o", (dir / "tracked.png").string(),
                                "--camera-track", (dir / "track.json").string(), "--validate"});
    ASSERT_EQ(tracked.exitCode, 0) << tracked.err;
    EXPECT_TRUE(contains(tracked.out, "grain on depth+camera")) << tracked.out;
    EXPECT_EQ(tracked.err, "");
    CliResult approximated =
        runCli({"composite", eevee.string(), "-o", (dir / "fov.png").string(), "--validate"});
    ASSERT_EQ(approximated.exitCode, 0) << approximated.err;
    EXPECT_TRUE(contains(approximated.out, "grain on depth+fov")) << approximated.out;
    EXPECT_TRUE(contains(approximated.err, "--camera-track gives the real camera")) << approximated.err;
}

// The same scene from Cycles and from EEVEE (tests/data/blender) draws alike wherever the two renderers'
// passes agree: the drawings differ where their inputs do (EEVEE's beauty, its soft shadows and
// reflections, and its antialiased normals and coverage at the silhouettes), and where the grain's anchor
// does (Cycles' UV pass, which EEVEE lacks: here both anchor on the positions from the depth and the
// camera, as an EEVEE file and a Cycles one without its UV pass do). docs/blender.md, "Cycles and EEVEE".
TEST_F(CompositeCli, CyclesAndEeveeDrawAlikeWhereTheirPassesAgree) {
    const std::filesystem::path data = std::filesystem::path(CHARCOAL_TEST_DATA_DIR) / "blender";
    writeWithout(data / "cycles_multilayer.exr", dir / "cycles.exr", ".UV.");
    writeFixtureTrack(dir / "track.json");
    struct Render {
        std::vector<std::vector<float>> passes; // luminance's R, G, B, then A, then the normal's X, Y, Z
        io::ImageRgba8 drawing;
    };
    auto render = [&](const std::filesystem::path& input, const std::string& name) {
        CliResult r = composite({input.string(), "-o", (dir / (name + ".png")).string(), "--camera-track",
                                 (dir / "track.json").string()});
        EXPECT_EQ(r.exitCode, 0) << r.err;
        Render out;
        io::ExrFile file(input, 1);
        for (const char* pass :
             {"Combined.R", "Combined.G", "Combined.B", "Combined.A", "Normal.X", "Normal.Y", "Normal.Z"})
            out.passes.push_back(sourceChannel(file, std::string("ViewLayer.") + pass));
        out.drawing = io::readPng(dir / (name + ".png"));
        return out;
    };
    const Render cycles = render(dir / "cycles.exr", "cycles"),
                 eevee = render(data / "eevee_multilayer.exr", "eevee");
    const int width = int(cycles.drawing.width), height = int(cycles.drawing.height);
    ASSERT_EQ(eevee.drawing.width, cycles.drawing.width);
    ASSERT_EQ(eevee.drawing.height, cycles.drawing.height);
    const size_t pixels = size_t(width) * size_t(height);
    // Where the passes differ by more than 0.01 (the beauty's Rec. 709 luminance, the coverage, a normal's
    // component), and everything within 2 pixels of it: the lines, the abstraction and the marks read
    // their neighbours.
    std::vector<bool> differs(pixels, false);
    for (size_t p = 0; p < pixels; ++p) {
        auto luminance = [&](const Render& r) {
            return 0.2126f * r.passes[0][p] + 0.7152f * r.passes[1][p] + 0.0722f * r.passes[2][p];
        };
        bool d = std::abs(luminance(cycles) - luminance(eevee)) > 0.01f;
        for (size_t c = 3; c < 7; ++c)
            d = d || std::abs(cycles.passes[c][p] - eevee.passes[c][p]) > 0.01f;
        differs[p] = d;
    }
    double agreeing = 0, elsewhere = 0;
    size_t agreeingCount = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            bool near = false;
            for (int dy = -2; dy <= 2 && !near; ++dy)
                for (int dx = -2; dx <= 2 && !near; ++dx) {
                    const int u = std::clamp(x + dx, 0, width - 1), v = std::clamp(y + dy, 0, height - 1);
                    near = differs[size_t(v) * size_t(width) + size_t(u)];
                }
            const size_t p = size_t(y) * size_t(width) + size_t(x);
            const double d =
                std::abs(int(cycles.drawing.pixels[p * 4]) - int(eevee.drawing.pixels[p * 4])) / 255.0;
            if (near) {
                elsewhere += d;
            } else {
                agreeing += d, ++agreeingCount;
            }
        }
    const double agreeingMean = agreeing / double(agreeingCount);
    const double elsewhereMean = elsewhere / double(pixels - agreeingCount);
    std::printf(
        "%zu of %zu pixels over 2 px from any difference of the passes: the drawings differ there by %.5f "
        "on average, elsewhere by %.5f\n",
        agreeingCount, pixels, agreeingMean, elsewhereMean);
    ASSERT_GT(agreeingCount, pixels * 6 / 10);
    EXPECT_LT(agreeingMean, 0.002);
    EXPECT_GT(elsewhereMean, 0.02) << "the renderers' passes differ, and so must the drawings there";
}

// --channel uv=none reads the file as if it had no UV pass: the same drawing as the file without one.
TEST_F(CompositeCli, AUvPassLeftUnreadDrawsWhatAFileWithoutOneDraws) {
    writeWithout(blenderFixture(), dir / "no_uv.exr", ".UV.");
    writeFixtureTrack(dir / "track.json");
    const std::string track = (dir / "track.json").string();
    CliResult unread = composite({blenderFixture().string(), "-o", (dir / "unread.png").string(), "--channel",
                                  "uv=none", "--camera-track", track});
    ASSERT_EQ(unread.exitCode, 0) << unread.err;
    EXPECT_TRUE(contains(unread.out, "grain on depth+camera")) << unread.out;
    CliResult without = composite(
        {(dir / "no_uv.exr").string(), "-o", (dir / "without.png").string(), "--camera-track", track});
    ASSERT_EQ(without.exitCode, 0) << without.err;
    CliResult read =
        composite({blenderFixture().string(), "-o", (dir / "read.png").string(), "--camera-track", track});
    ASSERT_EQ(read.exitCode, 0) << read.err;
    EXPECT_EQ(readFile(dir / "unread.png"), readFile(dir / "without.png"));
    EXPECT_NE(readFile(dir / "unread.png"), readFile(dir / "read.png"))
        << "the UV pass was read all the same";
}

INSTANTIATE_TEST_SUITE_P(CyclesAndEevee, BlenderDepth,
                         ::testing::Values("cycles_multilayer.exr", "eevee_multilayer.exr"));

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
