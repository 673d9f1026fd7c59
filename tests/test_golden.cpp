// The goldens' tolerance, measured for each grain model against its own golden: two renders on one machine
// pass it (they are bit-identical), and a one-step change of any Params field that changes that model's
// picture (charcoal::paramFields() with ParamField::models, each Vec3 component on its own) or of the seed
// fails it (a field that acts only under other settings: against a render under them, contextOf()). The
// tolerance is the one golden_bunny_256 and golden_bunny_256_coherent use (tests/CMakeLists.txt).
#include "cli_runner.h"

#include "charcoal/params.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <ostream>
#include <sstream>

namespace charcoal::testing {
namespace {

const char* const kBunny = "/usr/share/glmark2/models/bunny.obj";

const char* modelName(GrainModel model) {
    return model == GrainModel::Classic ? "classic" : "coherent";
}

const char* goldenOf(GrainModel model) {
    return model == GrainModel::Classic ? CHARCOAL_GOLDEN_CLASSIC : CHARCOAL_GOLDEN_COHERENT;
}

// The same arguments as the golden test's COMMAND (less --validate, which does not change a pixel).
CliResult render(GrainModel model, const std::filesystem::path& out,
                 const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args{"render", kBunny, "-o", out.string(), "-q"};
    if (std::find(extra.begin(), extra.end(), "--size") == extra.end())
        args.insert(args.end(), {"--size", "256x256"});
    if (model == GrainModel::Classic) args.insert(args.end(), {"--grain", "classic", "--samples", "1"});
    args.insert(args.end(), extra.begin(), extra.end());
    return runCli(args);
}

CliResult diffWithGoldenTolerance(const std::filesystem::path& actual, const std::string& golden,
                                  const std::string& failPercent = CHARCOAL_GOLDEN_FAIL_PERCENT) {
    return runCli({"diff", actual.string(), golden, "--fail", CHARCOAL_GOLDEN_FAIL, "--fail-percent",
                   failPercent, "--json"});
}

// The number after "key": in charcoal diff's JSON (flat enough not to need a parser).
double jsonValue(const std::string& json, const std::string& key) {
    size_t at = json.find("\"" + key + "\": ");
    if (at == std::string::npos) return -1;
    return std::atof(json.c_str() + at + key.size() + 4);
}

std::string figures(const std::string& json) {
    char text[160];
    std::snprintf(text, sizeof text, "mean %.5f  max %.4f  RMSE %.5f  over %s: %.2f%% of pixels",
                  jsonValue(json, "mean_error"), jsonValue(json, "max_error"), jsonValue(json, "rms_error"),
                  CHARCOAL_GOLDEN_FAIL, 100.0 * jsonValue(json, "fraction_over_fail"));
    return text;
}

class GoldenDeterminism : public ::testing::TestWithParam<GrainModel> {};

TEST_P(GoldenDeterminism, TwoRendersAreBitIdenticalAndPassTheGolden) {
    TempDir dir;
    const GrainModel model = GetParam();
    ASSERT_EQ(render(model, dir / "first.png", {"--validate"}).exitCode, 0);
    ASSERT_EQ(render(model, dir / "second.png").exitCode, 0);
    EXPECT_EQ(readFile(dir / "first.png"), readFile(dir / "second.png")) << "same driver, same parameters";
    CliResult vsGolden = diffWithGoldenTolerance(dir / "first.png", goldenOf(model));
    // 0 or 1: within the golden's tolerance. A warning (1) is any difference at all: the golden may have
    // been made on another CPU, whose llvmpipe code differs by an 8-bit step here and there
    // (docs/determinism.md); 2 is a failure.
    EXPECT_LE(vsGolden.exitCode, 1) << "the render no longer matches " << goldenOf(model) << " (see "
                                    << "docs/image-tests.md to update it on purpose)\n"
                                    << vsGolden.out;
    std::printf("%s: two runs: identical bytes; against the golden: %s\n", modelName(model),
                figures(vsGolden.out).c_str());
}

INSTANTIATE_TEST_SUITE_P(GrainModels, GoldenDeterminism,
                         ::testing::Values(GrainModel::Coherent, GrainModel::Classic),
                         [](const ::testing::TestParamInfo<GrainModel>& m) { return modelName(m.param); });

struct Nudge {
    GrainModel model;              // whose golden it is compared with
    std::string label;             // test name: "classic_ambient", "coherent_light_x", "classic_seed"
    std::vector<std::string> args; // the flag and its value
    // Where the field acts only under other settings (the manual key's points; the ground, which the
    // bunny alone has none of; the isotropic grain, which the marks replace; the lit page), the settings
    // it is stepped under, compared with a render under them instead of the golden.
    std::vector<std::string> context;
    // The share of pixels over the threshold that fails (the golden's, or less for a field that changes
    // only the lines' pixels).
    std::string failPercent = CHARCOAL_GOLDEN_FAIL_PERCENT;
};

// The settings under which each such field changes the picture.
std::vector<std::string> contextOf(const std::string& field) {
    if (field == "exposure" || field == "white-point" || field == "black-point") return {"--key", "manual"};
    // The whole bunny is ground beyond a focus this near (its lift shows), and its far side beyond one
    // nearer its front (where the range decides how much).
    if (field == "ground-lift" || field == "ground-tone" || field == "vignette" || field == "stroke-planes")
        return {"--focus", "2"};
    if (field == "focus-range") return {"--focus", "3"};
    if (field == "grain-size") return {"--marks", "0"};
    // The lines are a pixel or two wide at 256 lines; at 512 a step of their width or wobble moves them.
    if (field == "line-width" || field == "line-wobble") return {"--size", "512x512"};
    // The page is flat by default: its light and relief show with the emboss.
    if (field == "paper-light" || field == "paper-relief") return {"--paper-emboss", "1"};
    return {};
}

// A step of the lines' width, wobble or breaks changes only the lines' pixels (the breaks only the lit
// side's: a line in shadow is unbroken): a few tenths of a per cent of the bunny's frame over the threshold
// (docs/determinism.md), under the golden's 1 %; a step of the tooth only the streaks the stick skips in
// the marks, 0.57 %; a step of the planes' turn only the ground's marks where the surface recedes from the
// view, 1.01 % of the bunny drawn as ground. A golden guarding them needs 0.1 %, which these steps are
// held to.
std::string failPercentOf(const std::string& field) {
    if (field == "line-width" || field == "line-wobble" || field == "line-breaks" || field == "tooth" ||
        field == "stroke-planes")
        return "0.1";
    return CHARCOAL_GOLDEN_FAIL_PERCENT;
}

std::string joined(const float* values, int components) {
    std::ostringstream out;
    for (int i = 0; i < components; ++i)
        out << (i ? "," : "") << values[i];
    return out.str();
}

// For each grain model, every field that changes its picture, by its step (down when up leaves the range),
// each component of a Vec3 on its own, and the seed.
std::vector<Nudge> nudges() {
    std::vector<Nudge> all;
    for (GrainModel model : {GrainModel::Coherent, GrainModel::Classic}) {
        const std::string prefix = std::string(modelName(model)) + "_";
        for (const ParamField& field : paramFields()) {
            if (!(field.models & (1u << uint32_t(model)))) continue;
            for (int c = 0; c < field.components; ++c) {
                // The classic golden is drawn on the article's black on white (--grain classic with no
                // colour given), so its colours are nudged from there, the other colour named with them.
                Params params;
                if (model == GrainModel::Classic) {
                    params.inkColor = kArticleInkColor;
                    params.paperColor = kArticlePaperColor;
                }
                float* values = field.get(params);
                values[c] += values[c] + field.step <= field.max ? field.step : -field.step;
                std::string label = prefix + field.name;
                if (field.components == 3) label += std::string("_") + "xyz"[c];
                for (char& ch : label)
                    ch = ch == '-' ? '_' : ch;
                std::vector<std::string> args{std::string("--") + field.name,
                                              joined(values, field.components)};
                if (model == GrainModel::Classic && field.name == std::string("ink-color"))
                    args.insert(args.end(), {"--paper-color", "1,1,1"});
                all.push_back(
                    {model, label, args,
                     model == GrainModel::Coherent ? contextOf(field.name) : std::vector<std::string>{},
                     model == GrainModel::Coherent ? failPercentOf(field.name)
                                                   : std::string(CHARCOAL_GOLDEN_FAIL_PERCENT)});
            }
        }
        all.push_back({model, prefix + "seed", {"--seed", std::to_string(Params{}.seed + 1)}});
    }
    return all;
}

// How ctest lists the case: "--ambient 0.15" rather than the struct's bytes.
void PrintTo(const Nudge& nudge, std::ostream* out) {
    *out << nudge.args[0] << " " << nudge.args[1];
}

class GoldenSensitivity : public ::testing::TestWithParam<Nudge> {};

TEST_P(GoldenSensitivity, OneStepFailsTheGolden) {
    TempDir dir;
    const Nudge& nudge = GetParam();
    std::vector<std::string> args = nudge.context;
    args.insert(args.end(), nudge.args.begin(), nudge.args.end());
    CliResult rendered = render(nudge.model, dir / "nudged.png", args);
    ASSERT_EQ(rendered.exitCode, 0) << rendered.err;
    std::string reference = goldenOf(nudge.model);
    if (!nudge.context.empty()) {
        reference = (dir / "reference.png").string();
        CliResult base = render(nudge.model, reference, nudge.context);
        ASSERT_EQ(base.exitCode, 0) << base.err;
    }
    CliResult result = diffWithGoldenTolerance(dir / "nudged.png", reference, nudge.failPercent);
    EXPECT_EQ(result.exitCode, 2) << nudge.args[0] << " " << nudge.args[1] << " passed the golden:\n"
                                  << result.out;
    std::printf("%-9s %-16s %-22s %s\n", modelName(nudge.model), nudge.args[0].c_str(), nudge.args[1].c_str(),
                figures(result.out).c_str());
}

INSTANTIATE_TEST_SUITE_P(EveryParamsField, GoldenSensitivity, ::testing::ValuesIn(nudges()),
                         [](const ::testing::TestParamInfo<Nudge>& nudge) { return nudge.param.label; });

} // namespace
} // namespace charcoal::testing
