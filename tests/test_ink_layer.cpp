// `charcoal composite --paper none`: the ink layer (charcoal::OutputLayer, shaders/ink_layer.glsl). The
// acceptance of issue 13: the ink layer laid over the bare paper reproduces the drawing within one 8-bit
// step, in the space each file type is blended in (EXR: linear values, premultiplied; PNG: sRGB-encoded
// values, straight alpha). All on the real Cycles render of tests/data/blender.
#include "composite_cli_fixture.h"
#include "offline/io/png.h"
#include "srgb_curve.h"

#include <algorithm>
#include <cmath>

namespace charcoal::testing {
namespace {

constexpr double kStep8 = 1.0 / 255.0;

class InkLayer : public CompositeCli {
protected:
    void SetUp() override {
        // The paper's shade s (the drawing where nothing is covered, before its colours): linear float,
        // so a shade above 1 is not clipped as a PNG would clip it.
        ASSERT_EQ(run({"--debug-view", "paper", "-o", (dir / "shade.exr").string(), "--exr-type", "float"}),
                  0);
        shade = readRgba(dir / "shade.exr");
        for (size_t i = 0; i < shade.size(); i += 4)
            maxShade = std::max(maxShade, srgbFromLinear(shade[i]));
    }
    int run(std::vector<std::string> args) {
        args.insert(args.begin(), blenderFixture().string());
        // The page embossed (its lit relief shown, not the default flat page): the layer must carry the
        // relief's shade, which a flat page would leave untested.
        args.insert(args.end(), {"--paper-emboss", "1"});
        CliResult r = composite(args);
        EXPECT_EQ(r.exitCode, 0) << r.err;
        return r.exitCode;
    }
    // The display-referred bare paper of channel c: paper * s, as the drawing shows it (the relief shades
    // the paper, not the ink: docs/drawing.md).
    double barePaper(size_t pixel, int c, const float* paper) const {
        double s = srgbFromLinear(shade[pixel * 4]);
        return paper[c] * s;
    }
    std::vector<float> shade;
    double maxShade = 0;
};

// EXR, black on white: premultiplied ink over the linear bare paper, blended on linear values as a
// compositor does, is the drawing.
TEST_F(InkLayer, ExrOverTheLinearPaperIsTheDrawing) {
    // On white paper (the default is cream): neutral ink and paper blend exactly on linear values.
    ASSERT_EQ(run({"-o", (dir / "drawing.exr").string(), "--exr-type", "float", "--paper-color", "1,1,1"}),
              0);
    ASSERT_EQ(run({"-o", (dir / "ink.exr").string(), "--exr-type", "float", "--paper", "none",
                   "--paper-color", "1,1,1"}),
              0);
    const std::vector<float> drawing = readRgba(dir / "drawing.exr"), ink = readRgba(dir / "ink.exr");
    ASSERT_EQ(drawing.size(), ink.size());
    ASSERT_EQ(drawing.size(), shade.size());
    io::ExrFile source(blenderFixture(), 1);
    const std::vector<float> coverage = sourceAlpha(source);
    const float white[] = {1, 1, 1};
    // The object's rows: below its middle the page may take the shadow set beneath it (Params::groundShadow),
    // which is ink like any other.
    const size_t width = size_t(source.width()), middleRow = middleCoveredRow(coverage, width);
    double worst = 0;
    size_t inked = 0, clear = 0;
    for (size_t p = 0; p < drawing.size() / 4; ++p) {
        const double a = ink[p * 4 + 3];
        ASSERT_GE(a, 0.0);
        ASSERT_LE(a, 1.0);
        for (int c = 0; c < 3; ++c) {
            const double paperLinear = shade[p * 4 + c];
            ASSERT_NEAR(barePaper(p, c, white), srgbFromLinear(paperLinear), 1e-6);
            const double over = ink[p * 4 + c] + (1.0 - a) * paperLinear;
            // Within an 8-bit step, beyond what the layer's half-float alpha can hold: near full ink its
            // ulp (2^-11 below 1) moves the over's linear value by ulp * paper, which the sRGB curve
            // magnifies up to 12.92 times in the darks.
            const double linear = drawing[p * 4 + c];
            const double slope =
                linear <= 0.0031308 ? 12.92 : 1.055 / 2.4 * std::pow(linear, 1.0 / 2.4 - 1.0);
            const double alphaUlp = std::ldexp(1.0, a >= 0.5 ? -11 : -12);
            const double error = std::abs(srgbFromLinear(over) - srgbFromLinear(linear));
            worst = std::max(worst, error - slope * paperLinear * alphaUlp);
        }
        inked += a > 0.5;
        // Paper left out: where Cycles drew nothing there is no ink at all, but for that shadow.
        if (coverage[p] == 0.0f && p / width < middleRow) {
            EXPECT_EQ(a, 0.0) << "pixel " << p;
            ++clear;
        }
    }
    EXPECT_LE(worst, kStep8) << "beyond the half-float alpha's own precision";
    // Not a vacuous pass: the layer holds ink and clear paper, and the paper has relief above white.
    EXPECT_GT(inked, drawing.size() / 4 / 20);
    EXPECT_GT(clear, drawing.size() / 4 / 20);
    EXPECT_GT(maxShade, 1.0);
    std::printf("ink layer, EXR: worst |over - drawing| beyond the alpha's half-float step %.5f (1/255 = "
                "%.5f), %zu inked pixels\n",
                worst, kStep8, inked);
}

// 16-bit PNG, coloured ink and paper (sepia-conte): the straight ink over the bare paper, blended on the
// sRGB-encoded values as an image editor does, is the drawing. Its paper stays below white (its brightest
// bump is 0.99) so the drawing's PNG is not clipped where the over of the unclipped paper would not be.
TEST_F(InkLayer, Png16OverTheDisplayPaperIsTheDrawing) {
    ASSERT_EQ(run({"-o", (dir / "drawing.png").string(), "--bit-depth", "16", "--preset", "sepia-conte"}), 0);
    ASSERT_EQ(run({"-o", (dir / "ink.png").string(), "--bit-depth", "16", "--preset", "sepia-conte",
                   "--paper", "none"}),
              0);
    // The preset's own paper shade (its paper-relief is not the default's); its colours are
    // tools/charcoal/presets.cpp's.
    ASSERT_EQ(run({"--debug-view", "paper", "--preset", "sepia-conte", "-o", (dir / "shade.exr").string(),
                   "--exr-type", "float"}),
              0);
    shade = readRgba(dir / "shade.exr");
    const float inkColor[] = {0.32f, 0.18f, 0.09f}, paperColor[] = {0.96f, 0.91f, 0.8f};
    const io::ImageRgba16 drawing = io::readPng16(dir / "drawing.png"), ink = io::readPng16(dir / "ink.png");
    ASSERT_EQ(drawing.pixels.size(), shade.size());
    double worst = 0;
    size_t inked = 0;
    for (size_t p = 0; p < shade.size() / 4; ++p) {
        const double a = ink.pixels[p * 4 + 3] / 65535.0;
        for (int c = 0; c < 3; ++c) {
            const double straight = ink.pixels[p * 4 + c] / 65535.0;
            // Straight alpha: the colour is the ink's wherever there is ink.
            if (a > 0) {
                ASSERT_NEAR(straight, inkColor[c], 1.0 / 1024) << "pixel " << p;
            }
            const double over = a * straight + (1.0 - a) * barePaper(p, c, paperColor);
            ASSERT_LT(barePaper(p, c, paperColor), 1.0);
            worst = std::max(worst, std::abs(over - drawing.pixels[p * 4 + c] / 65535.0));
        }
        inked += a > 0.5;
    }
    EXPECT_LE(worst, kStep8);
    EXPECT_GT(inked, shade.size() / 4 / 20);
    std::printf("ink layer, PNG16: worst |over - drawing| %.5f (1/255 = %.5f), %zu inked pixels\n", worst,
                kStep8, inked);
}

// The 8-bit PNG holds the same straight layer (its sRGB target encodes the ink colour back), and
// --passthrough still copies the input's channels next to the ink's R G B A.
TEST_F(InkLayer, Png8IsStraightInkAndPassthroughKeepsTheInputsChannels) {
    ASSERT_EQ(run({"-o", (dir / "ink8.png").string(), "--preset", "sepia-conte", "--paper", "none"}), 0);
    const io::ImageRgba8 ink = io::readPng(dir / "ink8.png");
    const int inkColor[] = {82, 46, 23}; // sepia-conte's 0.32, 0.18, 0.09 in 8 bits
    size_t inked = 0;
    for (size_t p = 0; p < ink.pixels.size() / 4; ++p) {
        if (ink.pixels[p * 4 + 3] == 0) continue;
        ++inked;
        for (int c = 0; c < 3; ++c)
            ASSERT_NEAR(ink.pixels[p * 4 + c], inkColor[c], 1) << "pixel " << p;
    }
    EXPECT_GT(inked, ink.pixels.size() / 4 / 20);

    ASSERT_EQ(run({"-o", (dir / "ink.exr").string(), "--paper", "none", "--passthrough"}), 0);
    io::ExrFile file(dir / "ink.exr", 1);
    std::vector<std::string> names;
    for (const io::ExrChannel& channel : file.channels())
        names.push_back(channel.name);
    for (const char* name : {"A", "B", "G", "R", "ViewLayer.Combined.A", "ViewLayer.UV.U"})
        EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
    ASSERT_EQ(run({"-o", (dir / "ink_alone.exr").string(), "--paper", "none"}), 0);
    EXPECT_EQ(readRgba(dir / "ink.exr"), readRgba(dir / "ink_alone.exr")) << "the same ink beside the copies";
}

TEST_F(CompositeCli, PaperNoneIsRefusedWithADebugViewAndAnUnknownValueIsNamed) {
    CliResult r = composite({blenderFixture().string(), "-o", (dir / "x.png").string(), "--paper", "none",
                             "--debug-view", "grain"});
    EXPECT_EQ(r.exitCode, 64);
    EXPECT_TRUE(contains(r.err, "--paper none")) << r.err;
    r = composite({blenderFixture().string(), "-o", (dir / "x.png").string(), "--paper", "transparent"});
    EXPECT_EQ(r.exitCode, 64);
    EXPECT_TRUE(contains(r.err, "--paper 'transparent': expected drawn or none")) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
}

} // namespace
} // namespace charcoal::testing
