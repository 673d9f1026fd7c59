// Camera tracks (`charcoal composite --camera-track`, exr/camera_track.h): a shot's camera for files whose
// headers have none, read strictly; and the page turning with the camera's roll under --dynamic-paper.
#include "offline/exr/camera_track.h"
#include "offline/exr/charcoal_profile.h"

#include "byte_difference.h"
#include "charcoal/error.h"
#include "cli_runner.h"
#include "exr_test_files.h"
#include "offline/io/png.h"
#include "offline/raster/camera.h"
#include "offline/raster/paper_follow.h"

#include <gtest/gtest.h>

#include <ImfMatrixAttribute.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cstdio>
#include <fstream>

namespace charcoal::testing {
namespace {

constexpr uint32_t kSide = 64; // square, so a quarter turn maps the picture onto itself

std::string numbers(const Imath::M44f& m) {
    std::string out = "[";
    for (int i = 0; i < 16; ++i) {
        char text[32];
        std::snprintf(text, sizeof text, "%.9g", double(m[i / 4][i % 4]));
        out += (i ? ", " : "") + std::string(text);
    }
    return out + "]";
}

// One frame's entry, with the camera's matrices as `charcoal gbuffer` writes them into its headers.
std::string entry(int frame, const raster::Camera& camera) {
    return "{\"frame\": " + std::to_string(frame) +
           ", \"worldToCamera\": " + numbers(exr::exrWorldToCamera(camera)) +
           ", \"worldToNDC\": " + numbers(exr::exrWorldToNDC(camera)) + "}";
}

std::string track(const std::vector<std::string>& entries) {
    std::string list;
    for (const std::string& e : entries)
        list += (list.empty() ? "" : ", ") + e;
    return "{\"charcoal_camera_track\": 1, \"source\": \"a test\", \"frames\": [" + list + "]}";
}

void writeText(const std::filesystem::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

// Looking at the origin from +z, level, turned about the view axis by `rollDegrees` (the picture turns
// anticlockwise on the screen for a positive angle).
raster::Camera rolledCamera(float rollDegrees) {
    raster::CameraSettings settings;
    settings.yawDegrees = 0;
    settings.pitchDegrees = 0;
    settings.distance = 4;
    raster::Camera camera = raster::frameCamera(glm::vec3(0), 1.0f, settings, 1.0f);
    camera.view = glm::rotate(glm::mat4(1.0f), glm::radians(rollDegrees), glm::vec3(0, 0, 1)) * camera.view;
    return camera;
}

std::string errorOf(const std::string& json) {
    try {
        exr::CameraTrack::parse(json, "t.json");
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(CameraTrack, GivesEachFrameItsCamera) {
    const raster::Camera a = rolledCamera(0), b = rolledCamera(30);
    const exr::CameraTrack t = exr::CameraTrack::parse(track({entry(1, a), entry(2, b)}), "t.json");
    EXPECT_EQ(t.frameCount(), 2u);
    const Imath::M44f expected = exr::exrWorldToNDC(b);
    for (int i = 0; i < 16; ++i)
        EXPECT_FLOAT_EQ((*t.at(2).worldToNdc)[size_t(i)], expected[i / 4][i % 4]);
    try {
        t.at(3);
        FAIL() << "a frame the track does not have was given a camera";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("frame 3"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("t.json"), std::string::npos) << e.what();
    }
    // One file takes a track of one frame, whatever its number; a longer track is ambiguous for it.
    const exr::CameraTrack one = exr::CameraTrack::parse(track({entry(7, a)}), "one.json");
    EXPECT_TRUE(one.at(exr::CameraTrack::kSingleFileFrame).worldToCamera.has_value());
    EXPECT_THROW(t.at(exr::CameraTrack::kSingleFileFrame), Error);
}

TEST(CameraTrack, RefusesBadTracksNamingWhatIsWrong) {
    const std::string good = entry(1, rolledCamera(0));
    const std::string fifteen = "{\"frame\": 2, \"worldToCamera\": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0], "
                                "\"worldToNDC\": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}";
    const std::string text = "{\"frame\": 2, \"worldToCamera\": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,\"x\"], "
                             "\"worldToNDC\": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}";
    const std::string singular = "{\"frame\": 2, \"worldToCamera\": [1,0,0,0, 0,1,0,0, 0,0,0,0, 0,0,0,1], "
                                 "\"worldToNDC\": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}";
    const std::string huge = "{\"frame\": 2, \"worldToCamera\": [1e39,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1], "
                             "\"worldToNDC\": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}";
    const std::string noNdc = "{\"frame\": 2, \"worldToCamera\": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}";
    const struct {
        std::string json, expected;
    } cases[] = {
        {"{", "not JSON"},
        {"[]", "expected a JSON object"},
        {track({"{\"frame\": 1, \"worldToCamera\": [1e400]}"}), "not JSON: number overflow parsing '1e400'"},
        {"{\"charcoal_camera_track\": 2, \"frames\": []}", "\"charcoal_camera_track\": 1"},
        {"{\"charcoal_camera_track\": 1}", "\"frames\""},
        {"{\"charcoal_camera_track\": 1, \"frames\": []}", "\"frames\""},
        {"{\"charcoal_camera_track\": 1, \"frames\": [" + good + "], \"fps\": 24}", "unknown key \"fps\""},
        {"{\"charcoal_camera_track\": 1, \"source\": 3, \"frames\": [" + good + "]}", "\"source\""},
        {track({"{\"worldToCamera\": []}"}), "\"frame\""},
        {track({"{\"frame\": 1.5}"}), "\"frame\""},
        {track({"{\"frame\": 18446744073709551615}"}), "got 18446744073709551615"},
        {track({fifteen}), "frame 2) \"worldToCamera\": expected 16 numbers"},
        {track({text}), "\"worldToCamera\"[15] = \"x\": expected a finite number"},
        {track({huge}), "\"worldToCamera\"[0]"},
        {track({singular}), "\"worldToCamera\" has no inverse"},
        {track({noNdc}), "has no \"worldToNDC\""},
        {track({good, good}), "frame 1 is listed twice"},
        {track({good.substr(0, good.size() - 1) + ", \"lens\": 50}"}), "unknown key \"lens\""},
    };
    for (const auto& c : cases) {
        const std::string message = errorOf(c.json);
        EXPECT_NE(message.find(c.expected), std::string::npos) << c.json << "\n -> " << message;
        EXPECT_NE(message.find("t.json"), std::string::npos) << message;
    }
}

TEST(CameraTrack, RefusesFilesItCannotHaveRead) {
    TempDir dir;
    EXPECT_THROW(exr::CameraTrack::load(dir / "missing.json"), Error);
    EXPECT_THROW(exr::CameraTrack::load(dir.path()), Error); // a directory
    // Larger than any track: refused by its size, before a byte is read (a sparse file, no disk used).
    const std::filesystem::path big = dir / "big.json";
    writeText(big, "{");
    std::filesystem::resize_file(big, exr::kMaxCameraTrackBytes + 1);
    try {
        exr::CameraTrack::load(big);
        FAIL() << "an oversized track was read";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("big.json"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("MiB"), std::string::npos) << e.what();
    }
}

// The paper's height (rotation-invariant, unlike its shade under a light from one side) of the bare page,
// composited with --dynamic-paper.
CliResult composite(const std::filesystem::path& input, const std::filesystem::path& output,
                    std::vector<std::string> extra) {
    std::vector<std::string> args = {"composite",       input.string(), "-o",
                                     output.string(),   "--validate",   "-q",
                                     "--dynamic-paper", "--debug-view", "paper-height"};
    args.insert(args.end(), extra.begin(), extra.end());
    return runCli(args);
}

// Mean absolute difference between b and a turned a quarter anticlockwise on the screen (a's pixel (x, y)
// at b's (y, side - 1 - x)), or clockwise.
double quarterTurnDifference(const io::ImageRgba8& a, const io::ImageRgba8& b, bool anticlockwise) {
    double sum = 0;
    for (uint32_t y = 0; y < kSide; ++y)
        for (uint32_t x = 0; x < kSide; ++x) {
            const uint32_t bx = anticlockwise ? y : kSide - 1 - y, by = anticlockwise ? kSide - 1 - x : x;
            sum += std::abs(int(a.pixels[(size_t(y) * kSide + x) * 4]) -
                            int(b.pixels[(size_t(by) * kSide + bx) * 4]));
        }
    return sum / double(kSide * kSide);
}

// A camera rolled a quarter turn turns the picture a quarter turn anticlockwise: the page turns with it,
// read from each file's own worldToCamera, or from a track for files that have no camera.
TEST(DynamicPaperRoll, ThePageTurnsWithTheCamera) {
    TempDir dir;
    exr::writeGBufferExr(dir / "roll.0001.exr", emptyGBuffer(kSide, kSide), rolledCamera(0), Vec3{0, 0, 1},
                         {});
    exr::writeGBufferExr(dir / "roll.0002.exr", emptyGBuffer(kSide, kSide), rolledCamera(90), Vec3{0, 0, 1},
                         {});
    CliResult run = composite(dir / "roll.####.exr", dir / "roll.####.png", {});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const io::ImageRgba8 level = io::readPng(dir / "roll.0001.png"),
                         rolled = io::readPng(dir / "roll.0002.png");
    const double with = quarterTurnDifference(level, rolled, true),
                 against = quarterTurnDifference(level, rolled, false);
    std::printf("rolled a quarter turn: %.3f codes from the level page turned with the picture, %.3f turned "
                "against it\n",
                with, against);
    EXPECT_LT(with, 1.0);
    EXPECT_GT(against, 10 * with + 2.0) << "the page turned the wrong way, or not at all";

    // --paper-up none: the page slides and zooms but does not turn. The rolled camera's zoom, from its own
    // float matrix, is an ulp or so from the level one's: a few pixels where the filter rounds the other way.
    run = composite(dir / "roll.####.exr", dir / "still.####.png", {"--paper-up", "none"});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const ByteDifference unturned = byteDifference(io::readPng(dir / "still.0002.png").pixels, level.pixels);
    EXPECT_LE(unturned.largest, 2);
    EXPECT_LT(unturned.differing, level.pixels.size() / 200);

    // The same cameras from a track, over files written with another camera entirely: the track wins.
    raster::Camera other = rolledCamera(0);
    other.view = glm::translate(glm::mat4(1.0f), glm::vec3(0.3f, 0.1f, -2.0f)) * other.view;
    exr::writeGBufferExr(dir / "other.0001.exr", emptyGBuffer(kSide, kSide), other, Vec3{0, 0, 1}, {});
    exr::writeGBufferExr(dir / "other.0002.exr", emptyGBuffer(kSide, kSide), other, Vec3{0, 0, 1}, {});
    writeText(dir / "track.json", track({entry(1, rolledCamera(0)), entry(2, rolledCamera(90))}));
    run = composite(dir / "other.####.exr", dir / "tracked.####.png",
                    {"--camera-track", (dir / "track.json").string()});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_EQ(io::readPng(dir / "tracked.0001.png").pixels, level.pixels);
    EXPECT_EQ(io::readPng(dir / "tracked.0002.png").pixels, rolled.pixels);
}

// The roll comes from the projection alone: a file whose header has only worldToNDC turns its page as one
// with both matrices does, and neither a lens shifted off the centre nor pixels that are not square
// change the roll (raster::followRoll).
TEST(DynamicPaperRoll, ComesFromTheProjectionAlone) {
    TempDir dir;
    exr::writeGBufferExr(dir / "both.exr", emptyGBuffer(kSide, kSide), rolledCamera(90), Vec3{0, 0, 1}, {});
    rewriteExr(dir / "both.exr", dir / "ndc_only.exr", {},
               [](Imf::Header& header) { header.erase("worldToCamera"); });
    ASSERT_FALSE(io::ExrFile(dir / "ndc_only.exr", 1)
                     .header(0)
                     .findTypedAttribute<Imf::M44fAttribute>("worldToCamera"));
    for (const char* name : {"both", "ndc_only"})
        ASSERT_EQ(
            composite(dir / (std::string(name) + ".exr"), dir / (std::string(name) + ".png"), {}).exitCode,
            0);
    EXPECT_EQ(io::readPng(dir / "ndc_only.png").pixels, io::readPng(dir / "both.png").pixels);

    for (float degrees : {0.0f, 30.0f, -120.0f}) {
        raster::Camera camera = rolledCamera(-degrees); // rolledCamera turns the picture anticlockwise
        const std::optional<float> level =
            raster::followRoll(glm::dmat4(raster::worldToNdc(camera)), {0, 1, 0});
        camera.projection[2][0] += 0.3f; // the lens shifted sideways: the principal point off the centre
        camera.projection[1][1] *= 1.5f; // and stretched vertically
        const std::optional<float> shifted =
            raster::followRoll(glm::dmat4(raster::worldToNdc(camera)), {0, 1, 0});
        ASSERT_TRUE(level && shifted) << degrees;
        EXPECT_NEAR(*level, glm::radians(degrees), 1e-5) << degrees;
        EXPECT_NEAR(*shifted, *level, 1e-5) << degrees;
    }
}

// Blender 3.4's files have no camera: with the add-on's track they follow it; a frame the track lacks, or
// a camera looking along the page's up, fails the run by name before anything is written.
TEST(DynamicPaperRoll, TracksMakeCameralessFilesFollowAndAreCheckedFirst) {
    TempDir dir;
    writeTestExr(dir / "b.0001.exr", {blenderPart({"ViewLayer"}, true)});
    writeTestExr(dir / "b.0002.exr", {blenderPart({"ViewLayer"}, true)});
    writeText(dir / "short.json", track({entry(1, rolledCamera(0))}));
    const std::string input = (dir / "b.####.exr").string();
    CliResult run = runCli({"composite", input, "-o", (dir / "out.####.png").string(), "--dynamic-paper",
                            "-q", "--camera-track", (dir / "short.json").string()});
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_NE(run.err.find("no camera for frame 2"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("short.json"), std::string::npos) << run.err;

    // Looking straight down the default up (+Y): no roll to follow.
    raster::CameraSettings overhead;
    overhead.yawDegrees = 0;
    overhead.pitchDegrees = 90;
    overhead.distance = 4;
    const raster::Camera down = raster::frameCamera(glm::vec3(0), 1.0f, overhead, 1.0f);
    writeText(dir / "down.json", track({entry(1, down), entry(2, down)}));
    run = runCli({"composite", input, "-o", (dir / "out.####.png").string(), "--dynamic-paper", "-q",
                  "--camera-track", (dir / "down.json").string()});
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_NE(run.err.find("looks along the paper's up"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("b.0001.exr"), std::string::npos) << run.err;
    EXPECT_EQ(dir.files().size(), 4u) << "nothing written";
    // A zero up is no direction: a usage error.
    run = runCli({"composite", input, "-o", (dir / "out.####.png").string(), "--dynamic-paper", "-q",
                  "--camera-track", (dir / "down.json").string(), "--paper-up", "0,0,0"});
    EXPECT_EQ(run.exitCode, 64);
    EXPECT_NE(run.err.find("--paper-up 0,0,0"), std::string::npos) << run.err;
    // A horizontal up measures its roll instead.
    run = runCli({"composite", input, "-o", (dir / "out.####.png").string(), "--dynamic-paper", "-q",
                  "--camera-track", (dir / "down.json").string(), "--paper-up", "0,0,-1"});
    EXPECT_EQ(run.exitCode, 0) << run.err;
}

} // namespace
} // namespace charcoal::testing
