// The beauty's colour space (offline/exr/colour_space.h): with the small OpenColorIO config of
// tests/data/ocio, an ACEScg beauty's intensity is the luminance of its Rec. 709 conversion, as the maths
// says; without a config a file saying it is ACEScg is read as before and warned about.
#include "composite_cli_fixture.h"
#include "offline/exr/gbuffer_from_exr.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>

#include <cstdlib>

namespace charcoal::testing {
namespace {

const std::filesystem::path kConfig = std::filesystem::path(CHARCOAL_TEST_DATA_DIR) / "ocio" / "config.ocio";

// ACEScg (AP1, D60) to linear Rec. 709 (D65, Bradford), row by row: the config's matrix.
constexpr double kAp1To709[3][3] = {{1.7048586763, -0.6217160219, -0.0832993717},
                                    {-0.1300768242, 1.1407357748, -0.0105598017},
                                    {-0.0239640729, -0.1289755402, 1.1530140837}};
constexpr double kRec709Luma[3] = {0.2126, 0.7152, 0.0722};

// A copy of the fixture with a string attribute added.
void copyWithAttribute(const std::filesystem::path& from, const std::filesystem::path& to, const char* name,
                       const std::string& value) {
    rewriteExr(from, to, {}, [&](Imf::Header& header) { header.insert(name, Imf::StringAttribute(value)); });
}

// One channel of the fixture, one float per pixel.
std::vector<float> channel(const io::ExrFile& file, const std::string& name) {
    for (const io::ExrChannel& c : file.channels())
        if (c.name == name) {
            std::vector<float> values(size_t(file.width()) * size_t(file.height()));
            io::ChannelTarget target{&c,
                                     io::SampleType::Float,
                                     reinterpret_cast<char*>(values.data()),
                                     sizeof(float),
                                     sizeof(float) * size_t(file.width()),
                                     0};
            file.read({&target, 1});
            return values;
        }
    ADD_FAILURE() << "no channel " << name;
    return {};
}

// The decoder's intensity: saturate(Y / coverage) of the beauty, Y the luminance in the reference space.
TEST(ColourSpace, AcescgBeautyIntensityIsTheLuminanceOfItsRec709Conversion) {
    io::ExrFile file(blenderFixture(), 1);
    const exr::ChannelMapping mapping = exr::mapChannels(file, {});
    exr::Interpretation rec709, acescg;
    acescg.colour = {kConfig.string(), "ACEScg"};
    const exr::DecodedExr plain = exr::decodeGBuffer(file, mapping, rec709);
    const exr::DecodedExr converted = exr::decodeGBuffer(file, mapping, acescg);
    ASSERT_EQ(plain.intensity, exr::IntensitySource::Beauty);

    // The maths: Y = luma709 . (M rgb) = (M^T luma709) . rgb, ACEScg's own luminance weights; white is
    // still white (they sum to 1, to the matrix's 10 digits and the adaptation's rounding: 1.00004), reds
    // weigh more and greens and blues less.
    double weights[3] = {0, 0, 0};
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            weights[c] += kRec709Luma[r] * kAp1To709[r][c];
    EXPECT_NEAR(weights[0], 0.2677, 1e-4);
    EXPECT_NEAR(weights[1], 0.6744, 1e-4);
    EXPECT_NEAR(weights[2], 0.0580, 1e-4);
    EXPECT_NEAR(weights[0] + weights[1] + weights[2], 1.0, 1e-4);

    const std::vector<float> r = channel(file, "ViewLayer.Combined.R"),
                             g = channel(file, "ViewLayer.Combined.G"),
                             b = channel(file, "ViewLayer.Combined.B"),
                             a = channel(file, "ViewLayer.Combined.A");
    // Passed on scene-linear (the pass's key brings it into range), never negative.
    auto nonNegative = [](double v) { return v < 0 ? 0 : v; };
    double worstAcescg = 0, worstRec709 = 0, largestChange = 0;
    size_t covered = 0;
    for (size_t p = 0; p < a.size(); ++p) {
        if (converted.gbuffer.normalCoverage[p * 4 + 3] <= 0) continue;
        ++covered;
        const double rgb[3] = {r[p], g[p], b[p]};
        double y709 = 0, yAcescg = 0;
        for (int c = 0; c < 3; ++c)
            y709 += kRec709Luma[c] * rgb[c], yAcescg += weights[c] * rgb[c];
        const double expected709 = nonNegative(y709 / a[p]), expectedAcescg = nonNegative(yAcescg / a[p]);
        worstRec709 = std::max(worstRec709, std::abs(plain.gbuffer.intensityUv[p * 4] - expected709));
        worstAcescg = std::max(worstAcescg, std::abs(converted.gbuffer.intensityUv[p * 4] - expectedAcescg));
        largestChange = std::max(largestChange, std::abs(expectedAcescg - expected709));
    }
    ASSERT_GT(covered, a.size() / 10);
    EXPECT_LT(worstRec709, 1e-5) << "the Rec. 709 path is today's";
    EXPECT_LT(worstAcescg, 1e-5) << "converted to the reference, then Rec. 709 luminance";
    EXPECT_GT(largestChange, 0.005) << "the two paths must differ on this file for the test to mean anything";
    std::printf(
        "ACEScg vs Rec. 709 intensity: largest change %.4f over %zu covered pixels; worst error %.2g\n",
        largestChange, covered, worstAcescg);
}

TEST_F(CompositeCli, ColourSpaceFromTheFileOrOcioIsUsedAndWithoutAConfigWarned) {
    copyWithAttribute(blenderFixture(), dir / "acescg.exr", "colorspace", "ACEScg");
    ::unsetenv("OCIO");
    // No config: today's drawing, and one warning saying why it may be wrong.
    CliResult r = composite({(dir / "acescg.exr").string(), "-o", (dir / "plain.png").string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "warning: '" + (dir / "acescg.exr").string() +
                                    "' says its colour space is 'ACEScg' (its colorspace attribute)"))
        << r.err;
    CliResult fixture = composite({blenderFixture().string(), "-o", (dir / "fixture.png").string()});
    ASSERT_EQ(fixture.exitCode, 0) << fixture.err;
    EXPECT_FALSE(contains(fixture.err, "warning")) << "a file that says nothing is not warned about";
    EXPECT_EQ(readFile(dir / "plain.png"), readFile(dir / "fixture.png"));

    // $OCIO honoured, the attribute naming the input space: converted, and said so on the first line.
    ::setenv("OCIO", kConfig.c_str(), 1);
    r = composite({(dir / "acescg.exr").string(), "-o", (dir / "ocio.png").string()});
    ::unsetenv("OCIO");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "beauty ACEScg to scene_linear 'lin_rec709'")) << r.out;
    EXPECT_FALSE(contains(r.err, "warning")) << r.err;
    EXPECT_NE(readFile(dir / "ocio.png"), readFile(dir / "plain.png"));
    // --ocio-config and --colorspace on the file that says nothing: the same drawing.
    r = composite({blenderFixture().string(), "-o", (dir / "flags.png").string(), "--ocio-config",
                   kConfig.string(), "--colorspace", "ACEScg"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(readFile(dir / "flags.png"), readFile(dir / "ocio.png"));
}

// An EXR drawing written in ACEScg is the Rec. 709 one through the inverse matrix, and says so.
TEST_F(CompositeCli, ExrOutputInAnotherColourSpaceIsTheInverseMatrixOfTheRec709One) {
    ::unsetenv("OCIO");
    CliResult r =
        composite({blenderFixture().string(), "-o", (dir / "rec709.exr").string(), "--exr-type", "float"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    r = composite({blenderFixture().string(), "-o", (dir / "acescg.exr").string(), "--exr-type", "float",
                   "--ocio-config", kConfig.string(), "--output-colorspace", "ACEScg"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::vector<float> rec709 = readRgba(dir / "rec709.exr"), acescg = readRgba(dir / "acescg.exr");
    ASSERT_EQ(rec709.size(), acescg.size());
    // M (ACEScg to Rec. 709) applied to the ACEScg output gives back the Rec. 709 one: to half precision,
    // the pass's output, plus the conversion's float rounding.
    double worst = 0;
    for (size_t p = 0; p < rec709.size() / 4; ++p) {
        for (int row = 0; row < 3; ++row) {
            double back = 0;
            for (int c = 0; c < 3; ++c)
                back += kAp1To709[row][c] * acescg[p * 4 + c];
            worst = std::max(worst, std::abs(back - rec709[p * 4 + row]));
        }
        ASSERT_EQ(acescg[p * 4 + 3], rec709[p * 4 + 3]) << "alpha is not a colour";
    }
    EXPECT_LT(worst, 1e-4);
    io::ExrFile file(dir / "acescg.exr", 1);
    const auto* name = file.header(0).findTypedAttribute<Imf::StringAttribute>("colorspace");
    ASSERT_NE(name, nullptr);
    EXPECT_EQ(name->value(), "ACEScg");

    r = composite({blenderFixture().string(), "-o", (dir / "x.png").string(), "--ocio-config",
                   kConfig.string(), "--output-colorspace", "ACEScg"});
    EXPECT_EQ(r.exitCode, 64);
    EXPECT_TRUE(contains(r.err, "--output-colorspace converts an EXR output")) << r.err;
    r = composite({blenderFixture().string(), "-o", (dir / "x.exr").string(), "--ocio-config",
                   kConfig.string(), "--output-colorspace", "P3-D65"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "colour space 'P3-D65' (--output-colorspace) is not in")) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.exr"));
}

TEST_F(CompositeCli, BadColourSettingsAreRefusedNamingWhatIsWrong) {
    ::unsetenv("OCIO");
    CliResult r =
        composite({blenderFixture().string(), "-o", (dir / "x.png").string(), "--colorspace", "ACEScg"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "--colorspace ACEScg needs an OpenColorIO config")) << r.err;
    r = composite({blenderFixture().string(), "-o", (dir / "x.png").string(), "--ocio-config",
                   kConfig.string(), "--colorspace", "ACES2065-1"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "colour space 'ACES2065-1' (--colorspace) is not in the OpenColorIO config"))
        << r.err;
    EXPECT_TRUE(contains(r.err, "which has: lin_rec709, ACEScg, srgb_display, raw")) << r.err;
    writeFile(dir / "broken.ocio", "ocio_profile_version: 2\ncolorspaces: [\n");
    r = composite({blenderFixture().string(), "-o", (dir / "x.png").string(), "--ocio-config",
                   (dir / "broken.ocio").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "cannot read the OpenColorIO config '" + (dir / "broken.ocio").string() +
                                    "' (--ocio-config): yaml-cpp: error at line 3"))
        << r.err;
    // Issue #28: the file was named twice, OCIO's message repeating ours.
    const std::string broken = (dir / "broken.ocio").string();
    EXPECT_EQ(r.err.find(broken, r.err.find(broken) + 1), std::string::npos) << r.err;
    r = composite({blenderFixture().string(), "-o", (dir / "x.png").string(), "--ocio-config",
                   (dir / "none.ocio").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "error: the OpenColorIO config '" + (dir / "none.ocio").string() +
                                    "' (--ocio-config) does not exist"))
        << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
}

} // namespace
} // namespace charcoal::testing
