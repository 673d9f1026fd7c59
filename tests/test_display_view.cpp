// `charcoal composite --display/--view` (exr::resolveDisplayView): the drawing's linear Rec. 709 values
// through an OpenColorIO display/view, on the real Cycles render with the sRGB display of
// tests/data/ocio/config.ocio. Its Standard view is the sRGB curve the PNG already has, so it must give
// today's PNG back (the transform is wired from the right space to the right place); its Gamma 2.2 and Raw
// views must give what their formulas say of the linear drawing.
#include "composite_cli_fixture.h"
#include "offline/io/png.h"
#include "srgb_curve.h"

#include <ImfStringAttribute.h>

#include <cmath>
#include <cstdlib>

namespace charcoal::testing {
namespace {

const std::filesystem::path kConfig = std::filesystem::path(CHARCOAL_TEST_DATA_DIR) / "ocio" / "config.ocio";

double clamp01(double v) {
    return v < 0 ? 0 : v > 1 ? 1 : v;
}

class DisplayView : public CompositeCli {
protected:
    void SetUp() override { ::unsetenv("OCIO"); }
    // The Cycles render drawn to `output` with `flags` (and the test config); the run must succeed.
    CliResult draw(const std::string& output, std::vector<std::string> flags, bool config = true) {
        std::vector<std::string> args = {blenderFixture().string(), "-o", (dir / output).string()};
        if (config) args.insert(args.end(), {"--ocio-config", kConfig.string()});
        args.insert(args.end(), flags.begin(), flags.end());
        CliResult r = composite(args);
        EXPECT_EQ(r.exitCode, 0) << r.err;
        return r;
    }
    // The drawing's own linear values, as the pass writes them for a float EXR.
    std::vector<float> linear(std::vector<std::string> flags = {}) {
        flags.insert(flags.end(), {"--exr-type", "float"});
        draw("linear.exr", flags, false);
        return readRgba(dir / "linear.exr");
    }
    // The largest difference, in 8-bit steps, between a PNG and `code(linear value)` for each colour
    // sample, and how many samples are off by more than rounding's one step.
    struct Agreement {
        int worst = 0;
        size_t beyondOne = 0, exact = 0, samples = 0;
    };
    template <typename Code>
    Agreement compare(const io::ImageRgba8& png, const std::vector<float>& lin, Code code) const {
        Agreement a;
        EXPECT_EQ(png.pixels.size(), lin.size());
        for (size_t i = 0; i < lin.size() && i < png.pixels.size(); ++i) {
            if (i % 4 == 3) {
                EXPECT_EQ(png.pixels[i], std::lround(255 * clamp01(lin[i]))) << "alpha is not a colour";
                continue;
            }
            const int d = std::abs(int(png.pixels[i]) - int(std::lround(255 * code(clamp01(lin[i])))));
            a.worst = std::max(a.worst, d);
            a.beyondOne += d > 1;
            a.exact += d == 0;
            ++a.samples;
        }
        return a;
    }
};

// The largest difference between two images' samples, and how many samples differ at all.
template <typename Image> std::pair<int, size_t> difference(const Image& a, const Image& b) {
    EXPECT_EQ(a.pixels.size(), b.pixels.size());
    int worst = 0;
    size_t differ = 0;
    for (size_t i = 0; i < a.pixels.size() && i < b.pixels.size(); ++i) {
        const int d = std::abs(int(a.pixels[i]) - int(b.pixels[i]));
        worst = std::max(worst, d);
        differ += d != 0;
    }
    return {worst, differ};
}

bool hasSrgbChunk(const std::string& png) {
    return png.find("sRGB") != std::string::npos;
}

TEST_F(DisplayView, StandardViewGivesTodaysPngBack) {
    draw("today.png", {}, false);
    CliResult r = draw("standard.png", {"--display", "sRGB", "--view", "Standard"});
    EXPECT_TRUE(contains(r.out, "output through display 'sRGB', view 'Standard'")) << r.out;
    const io::ImageRgba8 today = io::readPng(dir / "today.png");
    const auto [worst, differ] = difference(today, io::readPng(dir / "standard.png"));
    EXPECT_LE(worst, 1) << "the round trip through linear must be the identity within one 8-bit step";
    std::printf("sRGB/Standard vs today's PNG: worst %d step(s), %zu of %zu samples differ\n", worst, differ,
                today.pixels.size());
    // The same for 16 bits, against today's 16-bit PNG (the same linear values through the same curve).
    draw("today16.png", {"--bit-depth", "16"}, false);
    draw("standard16.png", {"--display", "sRGB", "--bit-depth", "16"});
    const int worst16 =
        difference(io::readPng16(dir / "today16.png"), io::readPng16(dir / "standard16.png")).first;
    EXPECT_LE(worst16, 65535 / 255);
    std::printf("sRGB/Standard vs today's 16-bit PNG: worst %d of 65535\n", worst16);
    // The ink layer's PNG colour is straight: converted as it is, not unpremultiplied.
    draw("ink.png", {"--paper", "none"}, false);
    draw("ink_standard.png", {"--paper", "none", "--display", "sRGB"});
    EXPECT_LE(difference(io::readPng(dir / "ink.png"), io::readPng(dir / "ink_standard.png")).first, 1);
    // Only the config knows what a display's code values mean: no sRGB chunk claims it for them.
    EXPECT_TRUE(hasSrgbChunk(readFile(dir / "today.png")));
    EXPECT_FALSE(hasSrgbChunk(readFile(dir / "standard.png")));
    // --display alone takes the display's default view; --view alone the config's default display.
    draw("display_only.png", {"--display", "sRGB"});
    EXPECT_EQ(readFile(dir / "display_only.png"), readFile(dir / "standard.png"));
    draw("gamma_explicit.png", {"--display", "sRGB", "--view", "Gamma 2.2"});
    draw("view_only.png", {"--view", "Gamma 2.2"});
    EXPECT_EQ(readFile(dir / "view_only.png"), readFile(dir / "gamma_explicit.png"));
}

TEST_F(DisplayView, GammaAndRawViewsAreTheirFormulasOfTheLinearDrawing) {
    const std::vector<float> lin = linear();
    draw("gamma.png", {"--display", "sRGB", "--view", "Gamma 2.2"});
    draw("raw.png", {"--display", "sRGB", "--view", "Raw"});
    const io::ImageRgba8 gamma = io::readPng(dir / "gamma.png"), raw = io::readPng(dir / "raw.png");
    const Agreement g = compare(gamma, lin, [](double v) { return std::pow(v, 1 / 2.2); });
    const Agreement w = compare(raw, lin, [](double v) { return v; });
    // One step at most (a value on a rounding boundary); OpenColorIO's power is not libm's to the last bit.
    EXPECT_LE(g.worst, 1);
    EXPECT_GT(double(g.exact), 0.99 * double(g.samples));
    EXPECT_EQ(w.worst, 0) << "Raw stores the linear values as they are";
    // And they are not today's sRGB: a pure 2.2 power lifts the shadows the sRGB curve's linear toe keeps
    // (by up to 8.5 steps, at 0.002) and lowers the mid-tones (by up to 1.5, at 0.41); Raw is far darker.
    const Agreement srgb = compare(gamma, lin, srgbFromLinear);
    EXPECT_GT(srgb.beyondOne, 0u) << "the Gamma 2.2 view must differ from the sRGB curve somewhere";
    const Agreement rawAsSrgb = compare(raw, lin, srgbFromLinear);
    EXPECT_GT(rawAsSrgb.worst, 40);
    std::printf(
        "Gamma 2.2: worst %d step(s), %.2f%% exact; as sRGB %zu samples beyond one step. Raw: worst %d; "
        "as sRGB worst %d\n",
        g.worst, 100.0 * double(g.exact) / double(g.samples), srgb.beyondOne, w.worst, rawAsSrgb.worst);
}

// ACEScg input and a display/view: the beauty's luminance is taken in Rec. 709 (test_colour_space.cpp
// checks the weights M^T luma709), the display/view applies to the drawing after: the ACEScg drawing is
// not the Rec. 709 one, and each is its view's formula of its own linear drawing.
TEST_F(DisplayView, AcescgInputThroughTheDisplayIsTheAcescgDrawingThroughTheView) {
    const std::vector<std::string> acescg = {"--ocio-config", kConfig.string(), "--colorspace", "ACEScg"};
    const std::vector<float> lin709 = linear(), linAcescg = linear(acescg);
    ASSERT_EQ(lin709.size(), linAcescg.size());
    double luminance709 = 0, luminanceAcescg = 0;
    for (size_t i = 0; i < lin709.size(); i += 4) {
        luminance709 += 0.2126 * lin709[i] + 0.7152 * lin709[i + 1] + 0.0722 * lin709[i + 2];
        luminanceAcescg += 0.2126 * linAcescg[i] + 0.7152 * linAcescg[i + 1] + 0.0722 * linAcescg[i + 2];
    }
    EXPECT_NE(luminance709, luminanceAcescg) << "the ACEScg beauty must change the drawing";

    draw("gamma709.png", {"--view", "Gamma 2.2"});
    draw("gammaAcescg.png", {"--colorspace", "ACEScg", "--view", "Gamma 2.2"});
    const io::ImageRgba8 g709 = io::readPng(dir / "gamma709.png"),
                         gAcescg = io::readPng(dir / "gammaAcescg.png");
    auto gamma = [](double v) { return std::pow(v, 1 / 2.2); };
    EXPECT_LE(compare(gAcescg, linAcescg, gamma).worst, 1);
    EXPECT_LE(compare(g709, lin709, gamma).worst, 1);
    EXPECT_GT(compare(gAcescg, lin709, gamma).beyondOne, 0u) << "the ACEScg drawing is not the Rec. 709 one";
    std::printf("mean linear luminance of the drawing: Rec. 709 beauty %.5f, ACEScg beauty %.5f\n",
                luminance709 / double(lin709.size() / 4), luminanceAcescg / double(lin709.size() / 4));
}

// An EXR through a display/view is display-referred: the view's values, its colour space named.
TEST_F(DisplayView, ExrThroughTheDisplayHoldsTheViewsValuesAndNamesItsSpace) {
    const std::vector<float> lin = linear();
    draw("standard.exr", {"--display", "sRGB", "--view", "Standard", "--exr-type", "float"});
    const std::vector<float> standard = readRgba(dir / "standard.exr");
    ASSERT_EQ(standard.size(), lin.size());
    double worst = 0;
    for (size_t i = 0; i < lin.size(); ++i)
        worst = std::max(worst, std::abs(standard[i] - (i % 4 == 3 ? lin[i] : srgbFromLinear(lin[i]))));
    EXPECT_LT(worst, 1e-4);
    io::ExrFile file(dir / "standard.exr", 1);
    const auto* name = file.header(0).findTypedAttribute<Imf::StringAttribute>("colorspace");
    ASSERT_NE(name, nullptr);
    EXPECT_EQ(name->value(), "srgb_display");
    // The ink layer's EXR colour is premultiplied: the view applies to colour / alpha, alpha kept.
    const std::vector<float> ink = linear({"--paper", "none"});
    draw("ink_standard.exr", {"--display", "sRGB", "--exr-type", "float", "--paper", "none"});
    const std::vector<float> inkStandard = readRgba(dir / "ink_standard.exr");
    ASSERT_EQ(ink.size(), inkStandard.size());
    double worstInk = 0;
    size_t partial = 0;
    for (size_t p = 0; p < ink.size() / 4; ++p) {
        const double a = ink[p * 4 + 3];
        ASSERT_EQ(inkStandard[p * 4 + 3], ink[p * 4 + 3]);
        partial += a > 0 && a < 1;
        for (int c = 0; c < 3; ++c) {
            const double colour = ink[p * 4 + c],
                         expected = a > 0 && a < 1 ? srgbFromLinear(colour / a) * a : srgbFromLinear(colour);
            worstInk = std::max(worstInk, std::abs(inkStandard[p * 4 + c] - expected));
        }
    }
    EXPECT_GT(partial, 0u) << "the ink layer must have partly covered pixels for this to mean anything";
    EXPECT_LT(worstInk, 1e-4);
    // A colour space and a display/view both say what the values are: one or the other.
    CliResult r = composite({blenderFixture().string(), "-o", (dir / "both.exr").string(), "--ocio-config",
                             kConfig.string(), "--output-colorspace", "ACEScg", "--display", "sRGB"});
    EXPECT_EQ(r.exitCode, 64);
    EXPECT_TRUE(contains(r.err, "--output-colorspace and --display/--view both choose")) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "both.exr"));
}

TEST_F(DisplayView, BadDisplayOrViewIsRefusedListingTheConfigsAndNothingIsWritten) {
    writeFile(dir / "out.png", "sentinel");
    auto refused = [&](std::vector<std::string> flags, const std::string& message) {
        std::vector<std::string> args = {blenderFixture().string(), "-o", (dir / "out.png").string()};
        args.insert(args.end(), flags.begin(), flags.end());
        CliResult r = composite(args);
        EXPECT_EQ(r.exitCode, 1) << r.err;
        EXPECT_TRUE(contains(r.err, message)) << "stderr lacks \"" << message << "\": " << r.err;
        EXPECT_EQ(readFile(dir / "out.png"), "sentinel") << "an existing output is never clobbered";
        for (const std::string& file : dir.files())
            EXPECT_FALSE(contains(file, ".tmp-")) << file;
    };
    const std::string config = kConfig.string();
    refused({"--ocio-config", config, "--display", "P3"},
            "display 'P3' (--display) is not in the OpenColorIO config '" + config + "', which has: sRGB");
    refused({"--ocio-config", config, "--display", "sRGB", "--view", "Filmic"},
            "view 'Filmic' (--view) is not a view of display 'sRGB' in the OpenColorIO config '" + config +
                "', which has: Standard, Gamma 2.2, Raw");
    refused({"--ocio-config", config, "--view", "Log"},
            "view 'Log' (--view) is not a view of display 'sRGB'");
    refused({"--display", "sRGB"}, "--display sRGB needs an OpenColorIO config");
    refused({"--view", "Standard"}, "--view Standard needs an OpenColorIO config");
}

TEST_F(DisplayView, HelpDocumentsTheFlags) {
    CliResult r = runCli({"composite", "--help"});
    ASSERT_EQ(r.exitCode, 0);
    for (const char* text : {"--display NAME", "--view NAME", "DisplayViewTransform", "default display",
                             "default view", "untagged", "not with --output-colorspace"})
        EXPECT_TRUE(contains(r.out, text)) << text << " missing from: " << r.out;
}

} // namespace
} // namespace charcoal::testing
