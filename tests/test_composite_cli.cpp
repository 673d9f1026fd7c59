// `charcoal composite` and `charcoal gbuffer` as users and farms run them: the built executable, under
// --validate, asserting exit codes, messages and the files that do (and do not) appear.
#include "charcoal/params.h"
#include "composite_cli_fixture.h"
#include "exr_test_files.h"
#include "offline/exr/channel_profiles.h"
#include "offline/exr/gbuffer_from_exr.h"
#include "offline/io/exr_channels.h"
#include "offline/io/png.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStandardAttributes.h>
#include <ImfStringAttribute.h>
#include <gtest/gtest.h>
#include <half.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <future>
#include <limits>
#include <string>
#include <vector>

namespace charcoal::testing {
namespace {

TEST_F(CompositeCli, RoundTripOfOurGBufferIsTheRenderBitForBit) {
    // A three-frame turntable: frame 2 is yaw 30 + 360 / 3.
    CliResult g =
        runCli({"gbuffer", kBunny, "--frames", "1-3", "--turntable", "--size", "64x48", "-o",
                (dir / "gb.####.exr").string(), "--validate", "--seed", "7", "--light", "1,0.5,0.3"});
    ASSERT_EQ(g.exitCode, 0) << g.err;
    CliResult c =
        composite({(dir / "gb.####.exr").string(), "-o", (dir / "c.####.png").string(), "--seed", "7"});
    ASSERT_EQ(c.exitCode, 0) << c.err;
    EXPECT_TRUE(contains(c.out, "charcoal profile, intensity from channel")) << c.out;
    CliResult r = runCli({"render", kBunny, "--size", "64x48", "--yaw", "150", "-o", (dir / "r.png").string(),
                          "--validate", "--seed", "7", "--light", "1,0.5,0.3"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(readFile(dir / "c.0002.png"), readFile(dir / "r.png"));
    // The light of the G-buffer is recorded in the file and used again by default.
    io::ExrFile file(dir / "gb.0002.exr", 1);
    EXPECT_TRUE(Imf::hasWorldToCamera(file.header(0)));
    EXPECT_TRUE(Imf::hasWorldToNDC(file.header(0)));
    EXPECT_NE(file.header(0).find("charcoal.light"), file.header(0).end());
}

// The built-in G-buffer's silhouettes are multisampled (--samples, default 4): the coverage in A is
// fractional along them, and only 0 or 1 with one sample.
TEST_F(CompositeCli, GBufferWritesFractionalCoverageAtSilhouettes) {
    for (const char* samples : {"1", "4"}) {
        const std::filesystem::path out = dir / (std::string("gb") + samples + ".exr");
        CliResult g = runCli({"gbuffer", kBunny, "--size", "96x72", "--samples", samples, "-o", out.string(),
                              "--validate", "-q"});
        ASSERT_EQ(g.exitCode, 0) << g.err;
        Imf::InputFile file(out.c_str());
        const Imath::Box2i window = file.header().dataWindow();
        const int width = window.max.x - window.min.x + 1, height = window.max.y - window.min.y + 1;
        std::vector<float> a(size_t(width) * height);
        Imf::FrameBuffer frameBuffer;
        frameBuffer.insert("A", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(a.data()), sizeof(float),
                                           sizeof(float) * size_t(width)));
        file.setFrameBuffer(frameBuffer);
        file.readPixels(window.min.y, window.max.y);
        const auto fractional = std::count_if(a.begin(), a.end(), [](float c) { return c > 0 && c < 1; });
        const auto covered = std::count_if(a.begin(), a.end(), [](float c) { return c >= 1; });
        ASSERT_GT(covered, 500) << samples << " sample(s): the bunny should cover the frame's middle";
        if (std::string(samples) == "1")
            EXPECT_EQ(fractional, 0) << "one sample per pixel covers or not";
        else
            EXPECT_GT(fractional, 100) << "a 96x72 bunny's silhouette is some 250 pixels long";
    }
}

// Issue #27: `--frames 1-999999` over a directory without one of them took 53 s and 359 MB to say so (a stat
// and a message line a frame). One listing, the first ten named: 1.3 s here.
TEST_F(CompositeCli, AMillionMissingFramesAreRefusedAtOnce) {
    const auto start = std::chrono::steady_clock::now();
    CliResult r = runCli({"composite", (dir / "in.####.exr").string(), "--frames", "1-999999", "-o",
                          (dir / "out.####.png").string()});
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find("frame 10 ('" + (dir / "in.0010.exr").string() + "') and 999989 more are missing"),
              std::string::npos)
        << r.err;
    std::printf("refused in %.2f s, peak RSS %ld MiB\n", seconds, r.peakRssKb / 1024);
    // The issue's bounds: 10 s and 1 GB (the plan of a million frames and their paths is most of the 360 MiB).
    EXPECT_LT(seconds, 10.0);
    EXPECT_LT(r.peakRssKb, 1L << 20);
    EXPECT_TRUE(dir.files().empty());
}

TEST_F(CompositeCli, RangeWithStepWritesOnlyThoseFrames) {
    writeFrames("shot.%04d.exr", {1, 2, 3, 4, 5, 6, 7, 8, 9});
    CliResult r = composite(
        {(dir / "shot.####.exr").string(), "--frames", "1-9x2", "-o", (dir / "o.%04d.png").string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (int f = 1; f <= 9; ++f)
        EXPECT_EQ(std::filesystem::exists(dir / ("o.000" + std::to_string(f) + ".png")), f % 2 == 1) << f;
    EXPECT_TRUE(contains(r.out, "progress: 20% (1/5) frame ")) << r.out;
    EXPECT_TRUE(contains(r.out, "progress: 100% (5/5) frame ")) << r.out;
    EXPECT_TRUE(contains(r.out, "5 frames: 5 done, 0 skipped, 0 failed")) << r.out;
    // Without --frames, the frames on disk.
    r = composite(
        {(dir / "shot.@@@@.exr").string(), "-o", (dir / "all.####.png").string(), "--progress", "none"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(std::filesystem::exists(dir / "all.0008.png"));
}

TEST_F(CompositeCli, SkipExistingResumesAPartialRun) {
    writeFrames("s.%04d.exr", {1, 2, 3});
    ASSERT_EQ(composite({(dir / "s.####.exr").string(), "-o", (dir / "o.####.png").string()}).exitCode, 0);
    std::string first = readFile(dir / "o.0001.png");
    writeFile(dir / "o.0002.png", "finished by an earlier run");
    std::filesystem::remove(dir / "o.0003.png");
    CliResult r =
        composite({(dir / "s.####.exr").string(), "-o", (dir / "o.####.png").string(), "--skip-existing"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(readFile(dir / "o.0002.png"), "finished by an earlier run");
    EXPECT_EQ(readFile(dir / "o.0001.png"), first);
    EXPECT_TRUE(std::filesystem::exists(dir / "o.0003.png"));
    EXPECT_TRUE(contains(r.out, "frame 2 skipped")) << r.out;
    EXPECT_TRUE(contains(r.out, "3 frames: 1 done, 2 skipped, 0 failed")) << r.out;
}

TEST_F(CompositeCli, ChunksInTwoProcessesEqualOneRun) {
    writeFrames("s.%04d.exr", {1, 2, 3, 4, 5, 6});
    std::filesystem::create_directories(dir / "one");
    std::filesystem::create_directories(dir / "two");
    for (const char* ext : {"png", "exr"}) {
        std::string in = (dir / "s.####.exr").string();
        ASSERT_EQ(composite({in, "-o", (dir / "one" / ("o.####." + std::string(ext))).string()}).exitCode, 0);
        auto chunk = [&](const char* frames) {
            return composite(
                {in, "--frames", frames, "-o", (dir / "two" / ("o.####." + std::string(ext))).string()});
        };
        std::future<CliResult> a = std::async(std::launch::async, chunk, "1-3");
        std::future<CliResult> b = std::async(std::launch::async, chunk, "4-6");
        ASSERT_EQ(a.get().exitCode, 0);
        ASSERT_EQ(b.get().exitCode, 0);
        for (int f = 1; f <= 6; ++f) {
            std::string name = "o.000" + std::to_string(f) + "." + ext;
            EXPECT_EQ(readFile(dir / "one" / name), readFile(dir / "two" / name)) << name;
        }
    }
    EXPECT_NE(readFile(dir / "one" / "o.0001.png"), readFile(dir / "one" / "o.0002.png"));
}

TEST_F(CompositeCli, MissingFrameFailsUpFrontOrWithKeepGoing) {
    writeFrames("s.%04d.exr", {1, 3});
    std::string in = (dir / "s.####.exr").string(), out = (dir / "o.####.png").string();
    CliResult r = composite({in, "--frames", "1-3", "-o", out});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "input frame 2 ('" + (dir / "s.0002.exr").string() +
                                    "') is missing; on disk: 2 frames, 1 to 3"))
        << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "o.0001.png"));
    // With the wrong padding the message names the pattern that matches the files.
    r = composite({(dir / "s.###.exr").string(), "--frames", "1-3", "-o", out});
    EXPECT_TRUE(contains(r.err, (dir / "s.####.exr").string() + "' matches 2 files, frames 1 to 3")) << r.err;
    r = composite({in, "--frames", "1-3", "-o", out, "--keep-going"});
    EXPECT_EQ(r.exitCode, 1) << "a failed frame must still fail the run";
    EXPECT_TRUE(
        contains(r.err, "error: frame 2: input '" + (dir / "s.0002.exr").string() + "' does not exist"))
        << r.err;
    EXPECT_TRUE(std::filesystem::exists(dir / "o.0001.png"));
    EXPECT_TRUE(std::filesystem::exists(dir / "o.0003.png"));
    EXPECT_FALSE(std::filesystem::exists(dir / "o.0002.png"));
    EXPECT_TRUE(contains(r.out, "frame 2 failed")) << r.out;
    EXPECT_TRUE(contains(r.out, "3 frames: 2 done, 0 skipped, 1 failed")) << r.out;
}

// The audit's repro: a frame on disk but broken (truncated) in the middle of a sequence. Without
// --keep-going the run stops there: the frames before it are written, none after it (an existing output of a
// later frame stays as it was), whatever order the pipeline's stages finished them in.
TEST_F(CompositeCli, WithoutKeepGoingABrokenFrameStopsTheRunWithOnlyTheFramesBeforeIt) {
    writeFrames("s.%04d.exr", {1, 2, 3, 4, 5});
    std::filesystem::resize_file(dir / "s.0003.exr", std::filesystem::file_size(dir / "s.0003.exr") / 2);
    writeFile(dir / "o.0005.png", "sentinel");
    const std::string in = (dir / "s.####.exr").string(), out = (dir / "o.####.png").string();
    CliResult r = composite({in, "-o", out, "--threads", "2"});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_TRUE(contains(r.err, "error: frame 3: ")) << r.err;
    EXPECT_TRUE(std::filesystem::exists(dir / "o.0001.png"));
    EXPECT_TRUE(std::filesystem::exists(dir / "o.0002.png"));
    EXPECT_FALSE(std::filesystem::exists(dir / "o.0003.png"));
    EXPECT_FALSE(std::filesystem::exists(dir / "o.0004.png")) << "a frame after the failure was written";
    EXPECT_EQ(readFile(dir / "o.0005.png"), "sentinel") << "a failed run replaced a later frame's output";
    EXPECT_TRUE(contains(r.out, "5 frames: 2 done, 0 skipped, 1 failed, 2 not started")) << r.out;
    for (const std::string& name : dir.files())
        EXPECT_FALSE(contains(name, ".tmp-")) << name;
    // --keep-going is what continues past it.
    r = composite({in, "-o", out, "--threads", "2", "--keep-going"});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_TRUE(contains(r.out, "5 frames: 4 done, 0 skipped, 1 failed")) << r.out;
    EXPECT_TRUE(std::filesystem::exists(dir / "o.0004.png"));
    EXPECT_NE(readFile(dir / "o.0005.png"), "sentinel");
}

// Values that are malformed are refused (64) whatever the output type and whether or not the flag applies;
// only a valid value that does not apply is a warning.
TEST_F(CompositeCli, MalformedValuesAreRefusedEvenWhereTheyWouldNotApply) {
    writeFrames("n.%04d.exr", {1});
    const std::string in = (dir / "n.0001.exr").string();
    const std::string singular = "0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0";
    const std::string repeatedRow = "1,0,0,0,1,0,0,0,0,0,1,0,0,0,0,1";
    struct Case {
        std::vector<std::string> flags;
        const char* message;
    } cases[] = {
        {{"-o", (dir / "q.exr").string(), "--bit-depth", "12"}, "--bit-depth 12: expected 8 or 16"},
        {{"-o", (dir / "q.png").string(), "--paper-anchor", "1,2"}, "--paper-anchor '1,2': expected 3"},
        {{"-o", (dir / "q.png").string(), "--fov", "nan"}, "--fov nan: not a finite number"},
        {{"-o", (dir / "q.png").string(), "--fov", "inf"}, "--fov inf: not a finite number"},
        {{"-o", (dir / "q.png").string(), "--normal-space", "camera", "--camera", singular}, "is singular"},
        {{"-o", (dir / "q.png").string(), "--normal-space", "camera", "--camera", repeatedRow},
         "is singular"},
    };
    for (const Case& c : cases) {
        std::vector<std::string> args = {"composite", in};
        args.insert(args.end(), c.flags.begin(), c.flags.end());
        CliResult r = runCli(args);
        EXPECT_EQ(r.exitCode, 64) << c.flags[2] << " " << c.flags[3] << ": " << r.err;
        EXPECT_TRUE(contains(r.err, c.message)) << "stderr lacks \"" << c.message << "\": " << r.err;
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "q.exr"));
    EXPECT_FALSE(std::filesystem::exists(dir / "q.png"));
}

// A file without a beauty, our own G-buffer: --colorspace without any config is still an error (exit 1,
// nothing written), and --normal-space contradicting the file's charcoal.normalSpace is said once.
TEST_F(CompositeCli, ColorspaceWithoutAConfigAndAContradictedNormalSpaceAreSaid) {
    const std::string gb = (dir / "gb.exr").string();
    CliResult g = runCli({"gbuffer", kBunny, "--size", "48x32", "-o", gb, "-q"});
    ASSERT_EQ(g.exitCode, 0) << g.err;
    const char* ocio = std::getenv("OCIO");
    const std::string saved = ocio ? ocio : "";
    unsetenv("OCIO");
    CliResult r = composite({gb, "-o", (dir / "keep.png").string(), "--colorspace", "ACEScg"});
    if (ocio) setenv("OCIO", saved.c_str(), 1);
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_TRUE(contains(r.err, "--colorspace ACEScg needs an OpenColorIO config")) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "keep.png"));

    r = composite({gb, "-o", (dir / "camera.png").string(), "--normal-space", "camera"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    const std::string warning = "--normal-space camera contradicts '" + gb +
                                "', whose charcoal.normalSpace attribute says its normals are in world space";
    EXPECT_TRUE(contains(r.err, warning)) << r.err;
    EXPECT_EQ(r.err.find(warning), r.err.rfind(warning)) << "said once: " << r.err;
    r = composite({gb, "-o", (dir / "world.png").string(), "--normal-space", "world"});
    EXPECT_FALSE(contains(r.err, "contradicts")) << r.err;
}

// --turntable-period 0 is refused like -4 (not taken as the default), and the turntable flags without
// --turntable are said to do nothing.
TEST_F(CompositeCli, GBufferTurntableFlagsAreCheckedAndWarnedAbout) {
    const std::string out = (dir / "t.####.exr").string();
    CliResult r = runCli({"gbuffer", kBunny, "--size", "16x16", "--frames", "1-2", "--turntable",
                          "--turntable-period", "0", "-o", out});
    EXPECT_EQ(r.exitCode, 64) << r.err;
    EXPECT_TRUE(contains(r.err, "--turntable-period 0: expected at least 1 frame per turn")) << r.err;
    EXPECT_TRUE(dir.files().empty());
    r = runCli({"gbuffer", kBunny, "--size", "16x16", "--frames", "1-2", "--turntable-origin", "5",
                "--turntable-period", "8", "-o", out, "-q"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "warning: --turntable-period is used only with --turntable")) << r.err;
    EXPECT_TRUE(contains(r.err, "warning: --turntable-origin is used only with --turntable")) << r.err;
}

TEST_F(CompositeCli, BadInputsAreRefusedWithoutTouchingTheOutput) {
    writeFile(dir / "notexr.exr", "GIF89a, not an EXR");
    expectRefused("notexr.exr", "is not an OpenEXR file");
    TestPart plain{"",
                   {normalChannel("N.X", 0), normalChannel("N.Y", 1), normalChannel("N.Z", 2),
                    uvChannel("uv.U", 0), uvChannel("uv.V", 1), coverageChannel("A")}};
    plain.compression = Imf::NO_COMPRESSION;
    writeTestExr(dir / "cut.exr", {plain});
    std::string bytes = readFile(dir / "cut.exr");
    writeFile(dir / "cut.exr", bytes.substr(0, bytes.size() / 2));
    expectRefused("cut.exr", "truncated");
    writeTestExr(dir / "roles.exr",
                 {{"", {normalChannel("N.X", 0), normalChannel("N.Y", 1), normalChannel("N.Z", 2)}}});
    expectRefused("roles.exr", "missing uv (uv.U/V, or a position in P.X/Y/Z, or depth in Z), coverage (A, "
                               "or finite depth in Z); found normal (N.X, N.Y, N.Z)");
    writeTestExr(dir / "empty.exr", {plain});
    makeDataWindowEmpty(dir / "empty.exr");
    expectRefused("empty.exr", "the data window must hold at least one pixel");
    // A display window past the limit costs nothing to write when the data window is one pixel.
    Imath::Box2i display(Imath::V2i(0, 0), Imath::V2i(20000, kExrHeight - 1));
    {
        Imf::Header header(display, Imath::Box2i(Imath::V2i(0, 0), Imath::V2i(0, 0)));
        header.channels().insert("N.X", Imf::Channel(Imf::HALF));
        half sample(0.5f);
        Imf::FrameBuffer frameBuffer;
        frameBuffer.insert("N.X", Imf::Slice(Imf::HALF, reinterpret_cast<char*>(&sample), 2, 2));
        Imf::OutputFile file((dir / "wide.exr").c_str(), header);
        file.setFrameBuffer(frameBuffer);
        file.writePixels(1);
    }
    expectRefused("wide.exr", "display window 20001x48 exceeds the limit of 16384 pixels per side");
}

TEST_F(CompositeCli, NanNormalsBecomePaperWithOneWarning) {
    TestPart part{"",
                  {normalChannel("N.X", 0), normalChannel("N.Y", 1), normalChannel("N.Z", 2),
                   uvChannel("uv.U", 0), uvChannel("uv.V", 1), coverageChannel("A")}};
    part.channels[0].value = [](const ScenePixel& p) {
        return p.coverage > 0 ? std::numeric_limits<float>::quiet_NaN() : 0.0f;
    };
    writeTestExr(dir / "nan.exr", {part});
    CliResult r = composite({(dir / "nan.exr").string(), "-o", (dir / "nan.png").string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "charcoal composite: warning: '" + (dir / "nan.exr").string() + "': "))
        << r.err;
    EXPECT_TRUE(contains(r.err, "NaN or infinite values in the channels used were made background")) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
    // The whole sphere was NaN: the drawing is bare paper, the same as a file with nothing covered.
    for (TestChannel& channel : part.channels)
        channel.value = [](const ScenePixel&) { return 0.0f; };
    writeTestExr(dir / "bare.exr", {part});
    ASSERT_EQ(composite({(dir / "bare.exr").string(), "-o", (dir / "bare.png").string()}).exitCode, 0);
    EXPECT_EQ(readFile(dir / "nan.png"), readFile(dir / "bare.png"));
}

TEST_F(CompositeCli, UnwritableOutputFailsBeforeAnyWork) {
    writeFrames("s.%04d.exr", {1});
    writeFile(dir / "file", "x");
    CliResult r;
    r = composite({(dir / "s.0001.exr").string(), "-o", (dir / "file" / "o.png").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "is not a directory")) << r.err;
    EXPECT_FALSE(contains(r.out, "compositing")) << "the device was opened before the output was checked";
}

TEST_F(CompositeCli, ExrOutputKeepsAttributesAndPassesChannelsThrough) {
    writeTestExr(dir / "b.exr", {blenderPart({"ViewLayer"}, true)});
    CliResult r = composite({(dir / "b.exr").string(), "-o", (dir / "d.exr").string(), "--passthrough",
                             "--exr-type", "float", "--compression", "piz"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    io::ExrFile out(dir / "d.exr", 1);
    EXPECT_EQ(out.header(0).compression(), Imf::PIZ_COMPRESSION);
    auto* camera = out.header(0).findTypedAttribute<Imf::StringAttribute>("Camera");
    ASSERT_TRUE(camera);
    EXPECT_EQ(camera->value(), "Camera");
    std::vector<std::string> names;
    for (const io::ExrChannel& c : out.channels())
        names.push_back(c.name + ":" + io::sampleTypeName(c.type));
    for (const char* want : {"R:float", "A:float", "ViewLayer.Normal.X:float", "ViewLayer.Combined.R:half",
                             "Composite.Combined.A:half"})
        EXPECT_NE(std::find(names.begin(), names.end(), want), names.end()) << want;
    // A Nuke file's own R G B A make way for the drawing's.
    writeFrames("n.%04d.exr", {1});
    ASSERT_EQ(
        composite({(dir / "n.0001.exr").string(), "-o", (dir / "n.exr").string(), "--passthrough"}).exitCode,
        0);
    io::ExrFile nuke(dir / "n.exr", 1);
    names.clear();
    for (const io::ExrChannel& c : nuke.channels())
        names.push_back(c.name);
    for (const char* want : {"R", "source.R", "source.A", "N.X", "uv.V"})
        EXPECT_NE(std::find(names.begin(), names.end(), want), names.end()) << want;
    r = composite({(dir / "b.exr").string(), "-o", (dir / "x.png").string(), "--passthrough"});
    EXPECT_EQ(r.exitCode, 64);
    EXPECT_TRUE(contains(r.err, "--passthrough copies channels into an EXR output")) << r.err;
}

// gbuffer calls the EXR sample type --pixel-type (OpenEXR's name) and composite --exr-type: each takes
// the other's name too, so a pipeline's scripts need not remember which is which.
TEST_F(CompositeCli, EitherCommandTakesEitherNameOfTheSampleType) {
    auto types = [](const std::filesystem::path& file) {
        std::vector<std::string> found;
        const io::ExrFile exr(file, 1); // named: channels() refers into it
        for (const io::ExrChannel& c : exr.channels())
            found.push_back(io::sampleTypeName(c.type));
        std::sort(found.begin(), found.end());
        found.erase(std::unique(found.begin(), found.end()), found.end());
        return found;
    };
    const std::vector<std::string> floats{"float"};
    CliResult r = runCli(
        {"gbuffer", kBunny, "--size", "16x16", "-o", (dir / "g.exr").string(), "--exr-type", "float", "-q"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(types(dir / "g.exr"), floats);
    r = composite({(dir / "g.exr").string(), "-o", (dir / "c.exr").string(), "--pixel-type", "float"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(types(dir / "c.exr"), floats);
    r = runCli({"gbuffer", kBunny, "-o", (dir / "h.exr").string(), "--exr-type", "double"});
    EXPECT_EQ(r.exitCode, 64);
    EXPECT_TRUE(contains(r.err, "--pixel-type/--exr-type 'double': expected half or float")) << r.err;
}

TEST_F(CompositeCli, ExrOutputDropsTheInputsColourEncoding) {
    // The drawing is linear Rec. 709 whatever the input's primaries: an ACEScg label would mislabel it.
    TestPart part{"",
                  {normalChannel("N.X", 0), normalChannel("N.Y", 1), normalChannel("N.Z", 2),
                   uvChannel("uv.U", 0), uvChannel("uv.V", 1), beautyChannel("R", 0), beautyChannel("G", 1),
                   beautyChannel("B", 2), beautyChannel("A", 3)}};
    part.attributes = [](Imf::Header& header) {
        Imf::addChromaticities(header, Imf::Chromaticities({0.713f, 0.293f}, {0.165f, 0.830f},
                                                           {0.128f, 0.044f}, {0.32168f, 0.33767f}));
        Imf::addOwner(header, "lighting");
    };
    writeTestExr(dir / "acescg.exr", {part});
    CliResult r = composite({(dir / "acescg.exr").string(), "-o", (dir / "d.exr").string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    io::ExrFile out(dir / "d.exr", 1);
    EXPECT_FALSE(Imf::hasChromaticities(out.header(0)));
    ASSERT_TRUE(Imf::hasOwner(out.header(0))) << "the other attributes are kept";
    EXPECT_EQ(Imf::owner(out.header(0)), "lighting");
}

TEST_F(CompositeCli, AnOutputThatIsTheInputUnderAnotherNameIsRefused) {
    writeFrames("same.%04d.exr", {1});
    const std::filesystem::path input = dir / "same.0001.exr";
    const std::string before = readFile(input);
    std::filesystem::create_directory_symlink(dir.path(), dir / "link");
    const std::filesystem::path relative = std::filesystem::relative(input);
    for (const std::filesystem::path& output :
         {std::filesystem::absolute(input), dir / "link" / "same.0001.exr", dir / "." / "same.0001.exr"}) {
        CliResult r = runCli({"composite", relative.string(), "-o", output.string()});
        EXPECT_EQ(r.exitCode, 1) << output << ": " << r.err;
        EXPECT_TRUE(contains(r.err, "would overwrite its own input")) << r.err;
        EXPECT_EQ(readFile(input), before) << output;
    }
}

TEST_F(CompositeCli, MalformedSequenceAndMeaningFlagsAreRefused) {
    writeFrames("s.%04d.exr", {1, 2, 3});
    const std::string in = (dir / "s.####.exr").string(), out = (dir / "o.####.png").string();
    struct Case {
        std::vector<std::string> flags;
        int exitCode;
        const char* message;
    } cases[] = {
        // An unset farm variable must not mean "every frame on disk".
        {{"--frames", ""}, 64, "an empty frame list"},
        {{"--frames", "1-3x"}, 64, "ends in 'x' without a step"},
        {{"--threads", "0"}, 64, "--threads"},
        {{"--exposure", "nan"}, 64, "--exposure 'nan': 'nan' is not a number"},
        {{"--exposure", "1e30"}, 64, "--exposure = 1e+30 is out of range [-16, 16]"},
    };
    for (const Case& c : cases) {
        std::vector<std::string> args = {"composite", in, "-o", out};
        args.insert(args.end(), c.flags.begin(), c.flags.end());
        CliResult r = runCli(args);
        EXPECT_EQ(r.exitCode, c.exitCode) << c.flags[0] << " " << c.flags[1] << ": " << r.err;
        EXPECT_TRUE(contains(r.err, c.message)) << "stderr lacks \"" << c.message << "\": " << r.err;
    }
    for (const std::string& name : dir.files())
        EXPECT_FALSE(contains(name, "o.")) << "no output may appear: " << name;
}

TEST_F(CompositeCli, FlagsThatDoNothingForThisOutputAreSaidToBeIgnored) {
    writeFrames("n.%04d.exr", {1});
    CliResult r = composite({(dir / "n.0001.exr").string(), "-o", (dir / "d.png").string(), "--compression",
                             "piz", "--exr-type", "float"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "--compression applies to EXR outputs")) << r.err;
    EXPECT_TRUE(contains(r.err, "--exr-type applies to EXR outputs")) << r.err;
    r = composite({(dir / "n.0001.exr").string(), "-o", (dir / "d.exr").string(), "--bit-depth", "16"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "--bit-depth applies to PNG outputs")) << r.err;
    r = composite({(dir / "n.0001.exr").string(), "-o", (dir / "e.png").string()});
    EXPECT_TRUE(r.err.empty()) << "no warning without such flags: " << r.err;
}

TEST_F(CompositeCli, HolesInTheFramesFoundOnDiskAreWarnedAbout) {
    writeFrames("s.%04d.exr", {1, 2, 4, 7});
    CliResult r = composite({(dir / "s.####.exr").string(), "-o", (dir / "o.####.png").string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "has frames 1-7 on disk but not 3, 5, 6; compositing the 4 found")) << r.err;
    EXPECT_TRUE(std::filesystem::exists(dir / "o.0007.png"));
}

TEST_F(CompositeCli, SkipExistingRedoesAnEmptyPlaceholder) {
    writeFrames("s.%04d.exr", {1, 2});
    writeFile(dir / "o.0002.png", "");
    CliResult r = composite({(dir / "s.####.exr").string(), "-o", (dir / "o.####.png").string(),
                             "--skip-existing", "--progress", "lines"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "frame 2 done")) << r.out;
    EXPECT_GT(std::filesystem::file_size(dir / "o.0002.png"), 0u);
}

TEST_F(CompositeCli, DocumentedCommandsWork) {
    // Blender's multilayer file with no flags; a Nuke file with camera-space normals; 16-bit PNG.
    writeTestExr(dir / "blender.exr", {blenderPart({"ViewLayer"}, true, "Diffuse Color")});
    CliResult r = composite({(dir / "blender.exr").string(), "-o", (dir / "drawing.png").string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "blender profile, view layer 'ViewLayer', intensity from beauty")) << r.out;
    TestPart aovs{"",
                  {normalChannel("N.X", 0), normalChannel("N.Y", 1), normalChannel("N.Z", 2),
                   uvChannel("uv.U", 0), uvChannel("uv.V", 1), beautyChannel("R", 0), beautyChannel("G", 1),
                   beautyChannel("B", 2), beautyChannel("A", 3)}};
    aovs.attributes = [](Imf::Header& header) { Imf::addWorldToCamera(header, Imath::M44f()); };
    writeTestExr(dir / "beauty_and_aovs.exr", {aovs});
    r = composite({(dir / "beauty_and_aovs.exr").string(), "-o", (dir / "drawing.exr").string(), "--profile",
                   "nuke", "--normal-space", "camera"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    r = composite({(dir / "blender.exr").string(), "-o", (dir / "deep.png").string(), "--bit-depth", "16"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::filesystem::create_directories(dir / "gb");
    r = runCli({"gbuffer", kBunny, "--frames", "1-2", "--turntable", "--size", "64x48", "-o",
                (dir / "gb" / "bunny.####.exr").string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(std::filesystem::exists(dir / "gb" / "bunny.0002.exr"));
}

TEST_F(CompositeCli, HelpDocumentsEveryFlagAndProfile) {
    CliResult r = runCli({"composite", "--help"});
    ASSERT_EQ(r.exitCode, 0);
    for (const char* flag : {"--frames",
                             "--profile",
                             "--layer",
                             "--part",
                             "--channel",
                             "--normal-space",
                             "--camera",
                             "--intensity",
                             "--exposure",
                             "--bit-depth",
                             "--exr-type",
                             "--compression",
                             "--passthrough",
                             "--skip-existing",
                             "--keep-going",
                             "--progress",
                             "--threads",
                             "--light",
                             "--seed",
                             "--device",
                             "--validate",
                             "--ocio-config",
                             "--colorspace",
                             "--output-colorspace",
                             "--display",
                             "--view",
                             "--paper",
                             "blender",
                             "nuke",
                             "charcoal",
                             "<ViewLayer>.Normal.X",
                             "Diffuse Color",
                             "progress: 37%"})
        EXPECT_TRUE(contains(r.out, flag)) << flag;
    r = runCli({"gbuffer", "--help"});
    ASSERT_EQ(r.exitCode, 0);
    for (const char* flag :
         {"--turntable", "--frames", "--pixel-type", "--size", "--yaw", "--light", "--seed"})
        EXPECT_TRUE(contains(r.out, flag)) << flag;
}

} // namespace
} // namespace charcoal::testing
