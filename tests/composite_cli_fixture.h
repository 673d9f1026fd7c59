// What the `charcoal composite` CLI tests share (test_composite_cli.cpp, test_composite_blender.cpp): the
// fixture that runs the built executable under --validate, and the files it composites.
#pragma once

#include "cli_runner.h"
#include "exr_test_files.h"
#include "offline/io/exr_channels.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace charcoal::testing {

inline constexpr const char* kBunny = "/usr/share/glmark2/models/bunny.obj";

// A real Cycles render (Blender 3.4.1, tests/data/blender/README.md): layer ViewLayer, passes Combined
// (half), Depth, Normal, UV (float), transparent film, 160x120, ZIP.
inline std::filesystem::path blenderFixture() {
    return std::filesystem::path(CHARCOAL_TEST_DATA_DIR) / "blender" / "cycles_multilayer.exr";
}

// The file's channel `name` over the display window, one float per pixel; empty when it has none.
inline std::vector<float> sourceChannel(const io::ExrFile& file, const std::string& name) {
    auto it = std::find_if(file.channels().begin(), file.channels().end(),
                           [&](const io::ExrChannel& c) { return c.name == name; });
    if (it == file.channels().end()) return {};
    std::vector<float> alpha(size_t(file.width()) * size_t(file.height()));
    io::ChannelTarget target{&*it,
                             io::SampleType::Float,
                             reinterpret_cast<char*>(alpha.data()),
                             sizeof(float),
                             sizeof(float) * size_t(file.width()),
                             0};
    file.read({&target, 1});
    return alpha;
}

// The file's Combined.A.
inline std::vector<float> sourceAlpha(const io::ExrFile& file) {
    return sourceChannel(file, "ViewLayer.Combined.A");
}

// The row halfway between the first and the last that `alpha` (width samples a row) covers at all: above
// it the paper is bare, below it the page may take the shadow set under an object standing on nothing
// (Params::groundShadow).
inline size_t middleCoveredRow(const std::vector<float>& alpha, size_t width) {
    size_t top = alpha.size(), bottom = 0;
    for (size_t p = 0; p < alpha.size(); ++p)
        if (alpha[p] > 0.0f) top = std::min(top, p / width), bottom = std::max(bottom, p / width);
    return (top + bottom) / 2;
}

inline bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

// A Nuke-named file of the scene whose beauty dims with the frame, so frames differ.
inline void writeNukeFrame(const std::filesystem::path& path, int frame) {
    std::vector<TestChannel> channels = {normalChannel("N.X", 0), normalChannel("N.Y", 1),
                                         normalChannel("N.Z", 2), uvChannel("uv.U", 0),
                                         uvChannel("uv.V", 1),    coverageChannel("A")};
    const char* rgb[] = {"R", "G", "B"};
    for (int c = 0; c < 3; ++c)
        channels.push_back({rgb[c], Imf::HALF, [c, frame](const ScenePixel& p) {
                                return p.beauty[c] * (1.0f - 0.05f * float(frame % 10));
                            }});
    writeTestExr(path, {{"", channels}});
}

class CompositeCli : public ::testing::Test {
protected:
    TempDir dir;

    CliResult composite(std::vector<std::string> args) {
        args.insert(args.begin(), "composite");
        args.push_back("--validate");
        return runCli(args);
    }
    void writeFrames(const std::string& pattern, std::vector<int> frames) {
        for (int f : frames) {
            char name[256];
            std::snprintf(name, sizeof name, pattern.c_str(), f);
            writeNukeFrame(dir / name, f);
        }
    }
    // The outcome of a refused input: the message, exit code 1, and the output untouched.
    void expectRefused(const std::string& input, const std::string& message) {
        writeFile(dir / "out.png", "sentinel");
        CliResult r = composite({(dir / input).string(), "-o", (dir / "out.png").string()});
        EXPECT_EQ(r.exitCode, 1) << r.err;
        EXPECT_TRUE(contains(r.err, message)) << "stderr lacks \"" << message << "\": " << r.err;
        EXPECT_EQ(readFile(dir / "out.png"), "sentinel");
        for (const std::string& name : dir.files())
            EXPECT_FALSE(contains(name, ".tmp-")) << name;
    }
};

} // namespace charcoal::testing
