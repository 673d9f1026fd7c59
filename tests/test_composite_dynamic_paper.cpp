// Dynamic paper in EXR sequences (`charcoal composite --dynamic-paper`, exr/paper_motion.h): each frame's page
// follows the anchor's place on the picture, from the file's worldToNDC; files without the camera, and
// anchors behind it, are refused by name before anything is written.
#include "offline/exr/charcoal_profile.h"
#include "offline/exr/paper_motion.h"
#include "offline/frames/compositor.h"

#include "byte_difference.h"
#include "cli_runner.h"
#include "exr_test_files.h"
#include "gpu_test.h"
#include "offline/io/png.h"
#include "offline/raster/camera.h"
#include "offline/render/offline_renderer.h"

#include <ImfStandardAttributes.h>
#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace charcoal::testing {
namespace {

constexpr uint32_t kWidth = 96, kHeight = 64;

// The camera of `charcoal gbuffer`, looking at `centre` from the front: moving the centre pans it.
raster::Camera panCamera(float x) {
    raster::CameraSettings settings;
    settings.yawDegrees = 0;
    settings.pitchDegrees = 0;
    settings.distance = 4;
    return raster::frameCamera(glm::vec3(x, 0, 0), 1.0f, settings, float(kWidth) / float(kHeight));
}

// Where the camera puts a world point on the picture, in pixels from its centre: glm's projection, not
// the EXR matrix the code under test reads.
glm::vec2 fromCentre(const raster::Camera& camera, glm::vec3 p) {
    const glm::vec4 clip = camera.projection * camera.view * glm::vec4(p, 1.0f);
    return {clip.x / clip.w * 0.5f * float(kWidth), clip.y / clip.w * 0.5f * float(kHeight)};
}

// The page's motion through the file's own camera, the page's up the default +Y.
PaperMotion motionOf(const io::ExrFile& file, Vec3 anchor) {
    return exr::paperMotionFromCamera(file, exr::headerCamera(file, 0), exr::PaperFollowSettings{anchor});
}

void writeFrame(const std::filesystem::path& path, const raster::Camera& camera) {
    exr::writeGBufferExr(path, emptyGBuffer(kWidth, kHeight), camera, Vec3{0, 0, 1}, {});
}

// Mean and largest absolute difference of the grey channel between a's pixel (x, y) and b's (x + dx, y),
// over the columns both have.
struct Difference {
    double mean = 0;
    int largest = 0;
};
Difference shiftedDifference(const io::ImageRgba8& a, const io::ImageRgba8& b, int dx) {
    Difference d;
    long count = 0;
    for (uint32_t y = 0; y < a.height; ++y)
        for (int x = std::max(0, -dx); x < int(a.width) - std::max(0, dx); ++x) {
            const int diff = std::abs(int(a.pixels[(size_t(y) * a.width + size_t(x)) * 4]) -
                                      int(b.pixels[(size_t(y) * b.width + size_t(x + dx)) * 4]));
            d.mean += diff;
            d.largest = std::max(d.largest, diff);
            ++count;
        }
    d.mean /= double(count);
    return d;
}

// `charcoal composite` on a grey page in deep relief, so the page's texture shows in 8 bits (white paper
// clips its ridges), under the validation layers.
CliResult compositeOnGreyPaper(const std::string& input, const std::filesystem::path& output,
                               const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"composite",
                                     input,
                                     "-o",
                                     output.string(),
                                     "--validate",
                                     "-q",
                                     "--paper-relief",
                                     "4",
                                     "--paper-emboss",
                                     "1",
                                     "--paper-color",
                                     "0.6,0.6,0.6"};
    args.insert(args.end(), extra.begin(), extra.end());
    return runCli(args);
}

TEST(DynamicPaperMotion, IsWhereTheAnchorLandsAndHowLargeItIsShown) {
    TempDir dir;
    const raster::Camera camera = panCamera(0.37f);
    writeFrame(dir / "f.exr", camera);
    io::ExrFile file(dir / "f.exr", 1);
    for (glm::vec3 anchor : {glm::vec3(0), glm::vec3(0.2f, -0.3f, 0.5f), glm::vec3(-1, 1, -2)}) {
        const PaperMotion motion = motionOf(file, Vec3{anchor.x, anchor.y, anchor.z});
        const glm::vec2 expected = fromCentre(camera, anchor);
        EXPECT_NEAR(motion.offset.x, expected.x, 1e-3);
        EXPECT_NEAR(motion.offset.y, expected.y, 1e-3);
        EXPECT_EQ(motion.roll, 0.0f);
        // The zoom: pixels per world unit across the view at the anchor, per pixel of image height, here
        // measured by projecting a small step of the anchor across the view.
        const glm::vec3 across = glm::vec3(glm::inverse(camera.view) * glm::vec4(1e-3f, 0, 0, 0));
        const float perUnit = glm::length(fromCentre(camera, anchor + across) - expected) / 1e-3f;
        EXPECT_NEAR(motion.zoom, perUnit / float(kHeight), 0.02 * perUnit / float(kHeight));
    }
    // The camera looks at its centre: that point is the middle of the picture, so its page does not slide.
    const PaperMotion middle = motionOf(file, Vec3{0.37f, 0, 0});
    EXPECT_NEAR(middle.offset.x, 0.0f, 1e-3);
    EXPECT_NEAR(middle.offset.y, 0.0f, 1e-3);
    // Twice as far along the view, half as large.
    const PaperMotion far = motionOf(file, Vec3{0.37f, 0, -4});
    EXPECT_NEAR(far.zoom, middle.zoom / 2, 1e-3 * middle.zoom);
}

TEST(DynamicPaperMotion, RefusesAnchorsBehindTheCameraAndFilesWithoutOne) {
    TempDir dir;
    writeFrame(dir / "f.exr", panCamera(0));
    io::ExrFile file(dir / "f.exr", 1);
    try {
        motionOf(file, Vec3{0, 0, 10}); // the camera is at z = 4, looking at -z
        FAIL() << "an anchor behind the camera was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("behind the camera"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("f.exr"), std::string::npos) << e.what();
    }
    writeTestExr(dir / "blender.exr", {blenderPart({"ViewLayer"}, true)});
    io::ExrFile blender(dir / "blender.exr", 1);
    try {
        motionOf(blender, Vec3{0, 0, 0});
        FAIL() << "a file without worldToNDC was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("worldToNDC"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("blender.exr"), std::string::npos) << e.what();
    }
}

// The viewer's one reading of a frame (frames::decodeViewedFrame) gives what the three separate readings
// did: checkInput's description, decodeFrame's pixels, framePaperMotion's page; and a file whose camera
// the page cannot follow is drawn with the reason kept, not refused.
TEST(DynamicPaperMotion, OneReadingOfAFrameGivesWhatTheViewerReadThreeTimesFor) {
    TempDir dir;
    writeFrame(dir / "f.exr", panCamera(0.25f));
    frames::CompositeSettings settings;
    const exr::PaperFollowSettings follow{Vec3{0.1f, 0.2f, -0.5f}};
    const int frame = exr::CameraTrack::kSingleFileFrame;
    const frames::ViewedFrame viewed = frames::decodeViewedFrame(dir / "f.exr", frame, settings, follow);
    EXPECT_EQ(viewed.description, frames::checkInput(dir / "f.exr", frame, settings));
    const frames::DecodedFrame decoded = frames::decodeFrame(dir / "f.exr", frame, settings);
    EXPECT_EQ(viewed.decoded.gbuffer.gbuffer.normalCoverage, decoded.gbuffer.gbuffer.normalCoverage);
    EXPECT_EQ(viewed.decoded.gbuffer.gbuffer.intensityUv, decoded.gbuffer.gbuffer.intensityUv);
    ASSERT_TRUE(viewed.followed.has_value()) << viewed.cannotFollow;
    const PaperMotion motion = frames::framePaperMotion(dir / "f.exr", frame, settings, follow);
    EXPECT_TRUE(*viewed.followed == motion);
    EXPECT_NE(motion.offset.x, 0.0f) << "the anchor is off the camera's centre: the page slides";

    const frames::ViewedFrame behind =
        frames::decodeViewedFrame(dir / "f.exr", frame, settings, exr::PaperFollowSettings{Vec3{0, 0, 10}});
    EXPECT_FALSE(behind.followed.has_value());
    EXPECT_NE(behind.cannotFollow.find("behind the camera"), std::string::npos) << behind.cannotFollow;
    EXPECT_EQ(behind.decoded.gbuffer.gbuffer.width, kWidth);
}

// A camera that pans by 6 pixels' worth at the anchor's depth: with --dynamic-paper the second frame's
// page is the first one's 6 pixels over; without it the page holds still on the screen.
TEST(DynamicPaperCli, APanCarriesThePageAlong) {
    TempDir dir;
    const float perUnit = fromCentre(panCamera(0), glm::vec3(1, 0, 0)).x; // pixels per world unit of pan
    constexpr int kShift = 6;
    writeFrame(dir / "pan.0001.exr", panCamera(0));
    writeFrame(dir / "pan.0002.exr", panCamera(-float(kShift) / perUnit)); // the origin moves 6 px right
    const std::string input = (dir / "pan.####.exr").string();
    auto composite = [&](const std::string& output, const std::vector<std::string>& extra) {
        return compositeOnGreyPaper(input, dir / output, extra);
    };
    CliResult fixed = composite("fixed.####.png", {});
    ASSERT_EQ(fixed.exitCode, 0) << fixed.err;
    CliResult moving = composite("moving.####.png", {"--dynamic-paper"});
    ASSERT_EQ(moving.exitCode, 0) << moving.err;
    ASSERT_EQ(moving.err, "");

    const io::ImageRgba8 fixed1 = io::readPng(dir / "fixed.0001.png"),
                         fixed2 = io::readPng(dir / "fixed.0002.png");
    const io::ImageRgba8 moving1 = io::readPng(dir / "moving.0001.png"),
                         moving2 = io::readPng(dir / "moving.0002.png");
    EXPECT_EQ(fixed1.pixels, fixed2.pixels); // the page is fixed to the screen
    // Frame 2's page is frame 1's slid 6 px right (within a code of rounding: the offset is 6 up to float
    // precision); the pan keeps the anchor's depth, so its zoom.
    const Difference along = shiftedDifference(moving1, moving2, kShift);
    std::printf("page slid 6 px: mean %.3f, largest %d codes from frame 1 slid; %.3f unslid\n", along.mean,
                along.largest, shiftedDifference(moving1, moving2, 0).mean);
    EXPECT_LE(along.largest, 1);
    EXPECT_LT(along.mean, 0.05);
    // ... and not where it was: the test sees a page that did not move.
    const Difference still = shiftedDifference(moving1, moving2, 0);
    EXPECT_GT(still.mean, 20 * along.mean + 2.0) << "the page did not slide";

    // A chunk of the shot draws its frames as the whole shot does: no history from earlier frames.
    CliResult chunk = composite("chunk.####.png", {"--frames", "2", "--dynamic-paper"});
    ASSERT_EQ(chunk.exitCode, 0) << chunk.err;
    EXPECT_EQ(io::readPng(dir / "chunk.0002.png").pixels, moving2.pixels);
}

TEST(DynamicPaperCli, AnAnchorOffTheMiddleSlidesThePage) {
    TempDir dir;
    writeFrame(dir / "still.exr", panCamera(0));
    const std::string input = (dir / "still.exr").string();
    CliResult centred = compositeOnGreyPaper(input, dir / "centred.png", {"--dynamic-paper"});
    ASSERT_EQ(centred.exitCode, 0) << centred.err;
    // An anchor 5 pixels right of the middle, at the same depth: its page is the centred anchor's slid
    // 5 px right.
    const float x = 5.0f / fromCentre(panCamera(0), glm::vec3(1, 0, 0)).x;
    CliResult off = compositeOnGreyPaper(input, dir / "off.png",
                                         {"--dynamic-paper", "--paper-anchor", std::to_string(x) + ",0,0"});
    ASSERT_EQ(off.exitCode, 0) << off.err;
    const io::ImageRgba8 page = io::readPng(dir / "centred.png"), slid = io::readPng(dir / "off.png");
    EXPECT_LE(shiftedDifference(page, slid, 5).largest, 1);
    EXPECT_GT(shiftedDifference(page, slid, 0).mean, 2.0) << "the page did not slide";
}

// A dolly towards the anchor: the zoom grows as the scene does, and each frame's page is the page the
// library draws for that frame's motion (computed here from glm's projection, not from the file): the
// command line hands the frame's own zoom to the pass. PaperZoomAndRoll (tests/test_dynamic_paper.cpp)
// checks that a zoom magnifies the page.
class DynamicPaperDolly : public GpuTest {};

TEST_F(DynamicPaperDolly, EachFrameIsDrawnWithItsOwnZoom) {
    TempDir dir;
    auto dolly = [](float distance) {
        raster::CameraSettings settings;
        settings.yawDegrees = 0;
        settings.pitchDegrees = 0;
        settings.distance = distance;
        return raster::frameCamera(glm::vec3(0), 1.0f, settings, float(kWidth) / float(kHeight));
    };
    const raster::Camera cameras[] = {dolly(4), dolly(3.2f)}; // 1.25 times nearer
    writeFrame(dir / "d.0001.exr", cameras[0]);
    writeFrame(dir / "d.0002.exr", cameras[1]);
    CliResult run =
        compositeOnGreyPaper((dir / "d.####.exr").string(), dir / "d.####.png", {"--dynamic-paper"});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    Params params; // as compositeOnGreyPaper's flags set them
    params.paperRelief = 4;
    params.paperEmboss = 1;
    params.paperColor = {0.6f, 0.6f, 0.6f};
    render::OfflineRenderer renderer(device(), {kWidth, kHeight}, render::OutputEncoding::Srgb8);
    float zooms[2];
    for (int i = 0; i < 2; ++i) {
        // Image heights per world unit at the anchor: |P[1][1]| / 2 over its depth (docs/integration.md).
        const glm::vec4 clip = cameras[i].projection * cameras[i].view * glm::vec4(0, 0, 0, 1);
        zooms[i] = std::abs(cameras[i].projection[1][1]) * 0.5f / clip.w;
        const render::RenderedImage expected =
            renderer.renderGBuffer(emptyGBuffer(kWidth, kHeight), params, PaperMotion{{0, 0}, zooms[i], 0});
        const char* name = i == 0 ? "d.0001.png" : "d.0002.png";
        // The command's zoom comes from the file's float matrices, this one from glm's: they may be an ulp
        // apart, which moves a few pixels by a code or two where the filter rounds the other way.
        const ByteDifference d = byteDifference(io::readPng(dir / name).pixels, expected.rgba8);
        EXPECT_LE(d.largest, 2) << name;
        EXPECT_LT(d.differing, expected.rgba8.size() / 200) << name;
    }
    EXPECT_NEAR(zooms[1] / zooms[0], 1.25f, 1e-4f);
    EXPECT_NE(io::readPng(dir / "d.0001.png").pixels, io::readPng(dir / "d.0002.png").pixels);
}

// A sequence whose later frame the page cannot follow (no worldToNDC) fails before any frame is written.
TEST(DynamicPaperCli, ASequenceIsCheckedWholeBeforeAnythingIsWritten) {
    TempDir dir;
    writeFrame(dir / "s.0001.exr", panCamera(0));
    writeTestExr(dir / "s.0002.exr", {blenderPart({"ViewLayer"}, true)});
    CliResult run = runCli({"composite", (dir / "s.####.exr").string(), "-o", (dir / "out.####.png").string(),
                            "--dynamic-paper", "-q"});
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_NE(run.err.find("s.0002.exr"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("worldToNDC"), std::string::npos) << run.err;
    EXPECT_EQ(dir.files().size(), 2u) << "no frame written";
}

// `charcoal render --dynamic-paper` anchors the page on the orbit's centre: the quad's is the world origin,
// so the G-buffer of the same view composited with --dynamic-paper (anchor 0,0,0) draws the same bytes.
TEST(DynamicPaperCli, RenderFollowsTheOrbitsCentreAsCompositeDoes) {
    TempDir dir;
    const std::string quad = std::string(CHARCOAL_TEST_DATA_DIR) + "/meshes/quad.obj";
    const std::vector<std::string> view = {"--size", "96x64", "--distance", "3", "--validate", "-q"};
    auto run = [&](std::vector<std::string> args) {
        args.insert(args.end(), view.begin(), view.end());
        return runCli(args);
    };
    ASSERT_EQ(run({"render", quad, "-o", (dir / "render.png").string(), "--dynamic-paper"}).exitCode, 0);
    ASSERT_EQ(run({"render", quad, "-o", (dir / "fixed.png").string()}).exitCode, 0);
    ASSERT_EQ(run({"gbuffer", quad, "-o", (dir / "quad.exr").string()}).exitCode, 0);
    CliResult composite = runCli({"composite", (dir / "quad.exr").string(), "-o",
                                  (dir / "composite.png").string(), "--dynamic-paper", "--validate", "-q"});
    ASSERT_EQ(composite.exitCode, 0) << composite.err;
    const io::ImageRgba8 rendered = io::readPng(dir / "render.png");
    EXPECT_EQ(rendered.pixels, io::readPng(dir / "composite.png").pixels);
    EXPECT_NE(rendered.pixels, io::readPng(dir / "fixed.png").pixels) << "the page did not move";

    // A rolled camera (--roll): render turns the page as composite does from the file's worldToCamera.
    const std::vector<std::string> roll = {"--roll", "20"};
    auto rolled = [&](std::vector<std::string> args) {
        args.insert(args.end(), roll.begin(), roll.end());
        return run(args);
    };
    ASSERT_EQ(rolled({"render", quad, "-o", (dir / "render_roll.png").string(), "--dynamic-paper"}).exitCode,
              0);
    ASSERT_EQ(rolled({"gbuffer", quad, "-o", (dir / "quad_roll.exr").string()}).exitCode, 0);
    composite = runCli({"composite", (dir / "quad_roll.exr").string(), "-o",
                        (dir / "composite_roll.png").string(), "--dynamic-paper", "--validate", "-q"});
    ASSERT_EQ(composite.exitCode, 0) << composite.err;
    EXPECT_EQ(io::readPng(dir / "render_roll.png").pixels, io::readPng(dir / "composite_roll.png").pixels);
    composite = runCli({"composite", (dir / "quad_roll.exr").string(), "-o", (dir / "unturned.png").string(),
                        "--dynamic-paper", "--paper-up", "none", "--validate", "-q"});
    ASSERT_EQ(composite.exitCode, 0) << composite.err;
    EXPECT_NE(io::readPng(dir / "render_roll.png").pixels, io::readPng(dir / "unturned.png").pixels)
        << "the page did not turn with the roll";
}

TEST(DynamicPaperCli, RefusesWhatItCannotFollowAndWritesNothing) {
    TempDir dir;
    writeFrame(dir / "f.exr", panCamera(0));
    writeTestExr(dir / "blender.exr", {blenderPart({"ViewLayer"}, true)});
    writeFile(dir / "kept.png", "an earlier output");

    CliResult noCamera = runCli({"composite", (dir / "blender.exr").string(), "-o",
                                 (dir / "kept.png").string(), "--dynamic-paper", "-q"});
    EXPECT_EQ(noCamera.exitCode, 1);
    EXPECT_NE(noCamera.err.find("blender.exr"), std::string::npos) << noCamera.err;
    EXPECT_NE(noCamera.err.find("worldToNDC"), std::string::npos) << noCamera.err;

    CliResult behind = runCli({"composite", (dir / "f.exr").string(), "-o", (dir / "kept.png").string(),
                               "--dynamic-paper", "--paper-anchor", "0,0,9", "-q"});
    EXPECT_EQ(behind.exitCode, 1);
    EXPECT_NE(behind.err.find("behind the camera"), std::string::npos) << behind.err;

    CliResult badAnchor = runCli({"composite", (dir / "f.exr").string(), "-o", (dir / "kept.png").string(),
                                  "--dynamic-paper", "--paper-anchor", "0,nan,0", "-q"});
    EXPECT_EQ(badAnchor.exitCode, 64);
    EXPECT_NE(badAnchor.err.find("--paper-anchor"), std::string::npos) << badAnchor.err;

    EXPECT_EQ(readFile(dir / "kept.png"), "an earlier output");
    EXPECT_EQ(dir.files().size(), 3u); // f.exr, blender.exr, kept.png: no temporary left behind

    CliResult unused = runCli({"composite", (dir / "f.exr").string(), "-o", (dir / "out.png").string(),
                               "--paper-anchor", "0,0,0", "--validate", "-q"});
    EXPECT_EQ(unused.exitCode, 0) << unused.err;
    EXPECT_NE(unused.err.find("--paper-anchor is used only with --dynamic-paper"), std::string::npos)
        << unused.err;
}

// A NaN in the header's camera is refused as the file's: it once surfaced far from it, as "the paper's
// anchor 0,0,0 is behind the camera" (--dynamic-paper) or "gbuffer.worldToView[0] is nan" (camera-space
// normals), neither naming the file.
TEST(DynamicPaperCli, ANanCameraIsRefusedNamingTheFileAndTheAttribute) {
    TempDir dir;
    TestPart part{"",
                  {normalChannel("N.X", 0), normalChannel("N.Y", 1), normalChannel("N.Z", 2),
                   uvChannel("uv.U", 0), uvChannel("uv.V", 1), coverageChannel("A")}};
    Imath::M44f nan;
    nan[2][1] = std::numeric_limits<float>::quiet_NaN();
    part.attributes = [nan](Imf::Header& header) {
        Imf::addWorldToCamera(header, nan);
        Imf::addWorldToNDC(header, nan);
    };
    writeTestExr(dir / "nan.exr", {part});
    writeFile(dir / "kept.png", "an earlier output");
    for (const std::vector<std::string>& flags : {std::vector<std::string>{"--dynamic-paper"},
                                                  std::vector<std::string>{"--normal-space", "camera"}}) {
        std::vector<std::string> args = {"composite", (dir / "nan.exr").string(), "-o",
                                         (dir / "kept.png").string(), "-q"};
        args.insert(args.end(), flags.begin(), flags.end());
        CliResult r = runCli(args);
        EXPECT_EQ(r.exitCode, 1) << flags[0] << ": " << r.err;
        EXPECT_NE(r.err.find("'" + (dir / "nan.exr").string() + "'"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("worldTo"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("row 2, column 1"), std::string::npos) << r.err;
        EXPECT_EQ(r.err.find("behind the camera"), std::string::npos) << r.err;
    }
    EXPECT_EQ(readFile(dir / "kept.png"), "an earlier output");
    EXPECT_EQ(dir.files().size(), 2u);
}

} // namespace
} // namespace charcoal::testing
