// Presets (tools/charcoal/presets.h, docs/presets.md): the file format round-trips every Params field bit for
// bit, every field of the table is a key, bad files are refused naming the file, the key and the value, and
// `--preset` draws exactly what the equivalent flags draw.
#include "cli_runner.h"
#include "error_message.h"
#include "offline/exr/camera_track.h"
#include "offline/io/png.h"
#include "tools/charcoal/param_options.h"
#include "tools/charcoal/presets.h"

#include <CLI/CLI.hpp>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <set>
#include <sstream>

#include <sys/stat.h>

namespace charcoal::testing {
namespace {

using tools::parsePreset;
using tools::Preset;

constexpr const char* kBunny = "/usr/share/glmark2/models/bunny.obj";

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

// Params with every table field moved off its default by its step, the choices off their first value and
// another seed: a field the format forgot would come back at its default.
Params everythingChanged() {
    Params p;
    for (const ParamField& field : paramFields()) {
        float* v = field.get(p);
        for (int i = 0; i < field.components; ++i)
            v[i] = v[i] + field.step <= field.max ? v[i] + field.step : v[i] - field.step;
    }
    for (const ParamChoice& choice : paramChoices())
        choice.set(p, uint32_t(choice.values.size() - 1));
    p.seed = 4000000123u;
    return p;
}

TEST(Presets, EveryFieldRoundTripsBitForBit) {
    const Params changed = everythingChanged();
    ASSERT_EQ(validateParams(changed), "");
    Preset back = parsePreset(tools::presetJson(changed, "all of them"), "test");
    EXPECT_TRUE(back.params == changed);
    EXPECT_EQ(back.description, "all of them");
    // Every key of the tables is written, and nothing else.
    nlohmann::json file = nlohmann::json::parse(tools::presetJson(changed, ""));
    std::set<std::string> keys;
    for (const auto& [key, value] : file["params"].items())
        keys.insert(key);
    std::set<std::string> expected{"seed"};
    for (const ParamField& field : paramFields())
        expected.insert(field.name);
    for (const ParamChoice& choice : paramChoices())
        expected.insert(choice.name);
    EXPECT_EQ(keys, expected);
}

TEST(Presets, EachKeySetsItsFieldAlone) {
    for (const ParamField& field : paramFields()) {
        SCOPED_TRACE(field.name);
        Params changed;
        float* v = field.get(changed);
        v[0] = v[0] + field.step <= field.max ? v[0] + field.step : v[0] - field.step;
        nlohmann::json value =
            field.components == 1 ? nlohmann::json(v[0]) : nlohmann::json::array({v[0], v[1], v[2]});
        nlohmann::json file = {{"charcoal_preset", 1}, {"params", {{field.name, value}}}};
        Preset preset = parsePreset(file.dump(), "test");
        EXPECT_TRUE(preset.params == changed);
        EXPECT_EQ(preset.keys, std::set<std::string>{field.name});
    }
    Preset keepsDefaults = parsePreset(R"({"charcoal_preset": 1, "params": {}})", "test");
    EXPECT_TRUE(keepsDefaults.params == Params{});
}

TEST(Presets, BuiltinPresetsAreValidAndDistinct) {
    std::set<std::string> names;
    for (const tools::BuiltinPreset& builtin : tools::builtinPresets()) {
        SCOPED_TRACE(builtin.name);
        EXPECT_TRUE(names.insert(builtin.name).second) << "duplicate name";
        Preset preset = tools::loadPreset(builtin.name);
        EXPECT_FALSE(preset.description.empty());
        EXPECT_EQ(validateParams(preset.params), "");
        EXPECT_FALSE(preset.keys.count("light")) << "a built-in look must not move the scene's light";
    }
    EXPECT_TRUE(tools::loadPreset("default").params == Params{});
    EXPECT_EQ(tools::loadPreset("article").params.grain, GrainModel::Classic);
}

TEST(Presets, BadFilesNameTheFileTheKeyAndTheValue) {
    struct Case {
        const char* json;
        const char* message;
    } cases[] = {
        {R"({"charcoal_preset": 1, "params": {"ratio": 1.5}})",
         "preset 'p.json': params.ratio = 1.5 is out of range [0, 1]"},
        {R"({"charcoal_preset": 1, "params": {"ratoi": 0.5}})",
         "unknown key 'params.ratoi' (did you mean params.ratio?)"},
        {R"({"charcoal_preset": 1, "params": {"ratio": "0.5"}})",
         "params.ratio = \"0.5\": expected a number"},
        {R"({"charcoal_preset": 1, "params": {"light": [1, 2]}})",
         "params.light = [1,2]: expected [X, Y, Z], 3 numbers"},
        {R"({"charcoal_preset": 1, "params": {"grain": "fine"}})",
         "params.grain = \"fine\": expected one of coherent, classic"},
        {R"({"charcoal_preset": 1, "params": {"seed": -1}})", "params.seed = -1: expected a whole number"},
        {R"({"charcoal_preset": 1, "params": {"light": [0, 0, 0]}})", "light = 0,0,0 has no direction"},
        {R"({"charcoal_preset": 1, "ratio": 0.5, "params": {}})",
         "'ratio' is a parameter: it goes inside \"params\""},
        {R"({"charcoal_preset": 2, "params": {}})", "\"charcoal_preset\" must be 1, got 2"},
        {R"({"params": {}})", "\"charcoal_preset\" must be 1 (it is missing)"},
        {R"({"charcoal_preset": 1})", "\"params\" is missing"},
        {R"({"charcoal_preset": 1, "params": {"ratio": 0.5,}})",
         "preset 'p.json': not JSON: parse error at line 1"},
        {R"([1, 2])", "expected a JSON object"},
        // A number beyond a double: nlohmann-json throws out_of_range, not parse_error (the fuzzer's find in
        // the camera track reader, which shares the catch).
        {R"({"charcoal_preset": 1, "params": {"alpha": 1e400}})",
         "preset 'p.json': not JSON: number overflow parsing '1e400'"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.json);
        std::string message = errorOf([&] { parsePreset(c.json, "p.json"); });
        EXPECT_TRUE(contains(message, c.message)) << message;
        EXPECT_TRUE(message.rfind("preset 'p.json': ", 0) == 0) << message;
    }
}

// The flags as the command line parses them, resolved.
tools::ResolvedParams resolvedWith(const std::vector<std::string>& flags) {
    CLI::App app;
    tools::ParamOptions options;
    tools::addParamOptions(app, options);
    std::vector<std::string> reversed(flags.rbegin(), flags.rend()); // CLI11 takes them last first
    app.parse(reversed);
    return tools::resolveParams(options);
}

Params resolvedFrom(const std::vector<std::string>& flags) {
    return resolvedWith(flags).params;
}

// Issue #28: --medium light with Params{}'s black ink on white paper drew a photographic negative. It gets
// the chalk's own colours unless a colour was chosen, by a flag or by the preset.
TEST(Presets, TheLightMediumBringsItsOwnColoursUnlessOneIsChosen) {
    const Params light = resolvedFrom({"--medium", "light"});
    const Params chalk = tools::loadPreset(tools::kLightMediumColours).params;
    EXPECT_EQ(light.inkColor, chalk.inkColor);
    EXPECT_EQ(light.paperColor, chalk.paperColor);
    EXPECT_EQ(light.inkColor, (Vec3{0.95f, 0.94f, 0.9f})) << "chalk white";
    EXPECT_EQ(light.paperColor, (Vec3{0.16f, 0.19f, 0.24f})) << "on blue-grey";
    const Params chosen = resolvedFrom({"--medium", "light", "--ink-color", "0.2,0.1,0"});
    EXPECT_EQ(chosen.inkColor, (Vec3{0.2f, 0.1f, 0.0f}));
    EXPECT_EQ(chosen.paperColor, Params{}.paperColor) << "one colour chosen: the other is left as it was";
    const Params preset = resolvedFrom({"--preset", "toned-paper", "--medium", "light"});
    const Params toned = tools::loadPreset("toned-paper").params;
    EXPECT_EQ(preset.paperColor, toned.paperColor) << "the preset's paper colour is a choice";
    const Params dark = resolvedFrom({"--medium", "dark"});
    EXPECT_EQ(dark.inkColor, Params{}.inkColor);
}

// The classic grain is the article's pass, whose figures (and the goldens made from them) are black on
// white: it takes those colours unless one is chosen; the drawing keeps Params{}' cream sheet.
TEST(Presets, TheClassicGrainDrawsTheArticlesBlackOnWhiteUnlessAColourIsChosen) {
    const Params classic = resolvedFrom({"--grain", "classic"});
    EXPECT_EQ(classic.inkColor, kArticleInkColor);
    EXPECT_EQ(classic.paperColor, kArticlePaperColor);
    EXPECT_EQ(resolvedFrom({"--preset", "article"}).paperColor, kArticlePaperColor) << "the article's preset";
    EXPECT_NE(Params{}.paperColor, kArticlePaperColor) << "the drawing's page is not the article's";
    EXPECT_EQ(resolvedFrom({}).paperColor, Params{}.paperColor);
    const Params chosen = resolvedFrom({"--grain", "classic", "--paper-color", "0.9,0.8,0.7"});
    EXPECT_EQ(chosen.paperColor, (Vec3{0.9f, 0.8f, 0.7f}));
    EXPECT_EQ(chosen.inkColor, Params{}.inkColor);
    EXPECT_EQ(resolvedFrom({"--grain", "classic", "--ink-color", "0.2,0.1,0"}).paperColor,
              Params{}.paperColor)
        << "one colour chosen: the other is left as it was";
    EXPECT_EQ(resolvedFrom({"--grain", "classic", "--medium", "light"}).paperColor,
              tools::loadPreset(tools::kLightMediumColours).params.paperColor)
        << "the light medium's colours first";
}

// paramFlags names what resolveParams would otherwise replace: Params in Params{}' colours with the classic
// grain or the light medium (as the viewer's panel makes them) come back from their flags as they were.
TEST(Presets, TheFlagsOfAPageInTheDefaultColoursDrawIt) {
    for (const char* flag : {"--grain classic", "--medium light"}) {
        Params params;
        if (std::string(flag) == "--grain classic")
            params.grain = GrainModel::Classic;
        else
            params.medium = Medium::Light;
        const std::string flags = tools::paramFlags(params);
        EXPECT_NE(flags.find("--paper-color 0.95,0.93,0.87"), std::string::npos) << flags;
        std::vector<std::string> words;
        std::istringstream in(flags);
        for (std::string word; in >> word;)
            words.push_back(word);
        EXPECT_EQ(resolvedFrom(words), params) << flag << ": " << flags;
    }
    EXPECT_EQ(tools::paramFlags(Params{}), "") << "the default page needs no flag";
    Params chosen;
    chosen.grain = GrainModel::Classic;
    chosen.paperColor = kArticlePaperColor;
    EXPECT_EQ(tools::paramFlags(chosen), "--paper-color 1,1,1 --grain classic");
}

// The one colour chosen and the other kept: dark ink on white paper with the light medium still draws the
// negative, and the command says so; a light ink on a dark paper, or the dark medium, says nothing.
TEST(Presets, TheLightMediumWarnsOfANegative) {
    const tools::ResolvedParams negative = resolvedWith({"--medium", "light", "--ink-color", "0.2,0.1,0"});
    ASSERT_EQ(negative.warnings.size(), 1u);
    EXPECT_NE(negative.warnings[0].find("ink (0.2,0.1,0) is darker than the paper (0.95,0.93,0.87)"),
              std::string::npos)
        << negative.warnings[0];
    EXPECT_NE(negative.warnings[0].find("--preset white-chalk"), std::string::npos) << negative.warnings[0];
    EXPECT_EQ(resolvedWith({"--medium", "light", "--paper-color", "0.1,0.1,0.1"}).warnings.size(), 1u)
        << "the black ink kept is darker still";
    EXPECT_TRUE(
        resolvedWith({"--medium", "light", "--ink-color", "0.9,0.9,0.9", "--paper-color", "0.2,0.2,0.2"})
            .warnings.empty());
    EXPECT_TRUE(resolvedWith({"--medium", "light"}).warnings.empty());
    EXPECT_TRUE(resolvedWith({"--ink-color", "0.2,0.1,0"}).warnings.empty());
    TempDir dir;
    CliResult r = runCli({"render", kBunny, "-o", (dir / "negative.png").string(), "--medium", "light",
                          "--ink-color", "0,0,0", "--size", "32x24", "-q"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("charcoal render: warning: --medium light lays the ink where the light falls"),
              std::string::npos)
        << r.err;
}

TEST(PresetsCli, APresetDrawsWhatItsFlagsDraw) {
    TempDir dir;
    writeFile(dir / "look.json", R"({"charcoal_preset": 1, "description": "test look", "params":
        {"ratio": 0.3, "alpha": 3.5, "grain": "classic", "ink-color": [0.3, 0.2, 0.1], "seed": 9}})");
    const std::vector<std::string> size = {"--size", "96x64", "-q"};
    auto render = [&](const std::string& name, std::vector<std::string> flags) {
        std::vector<std::string> args = {"render", kBunny, "-o", (dir / name).string()};
        args.insert(args.end(), size.begin(), size.end());
        args.insert(args.end(), flags.begin(), flags.end());
        CliResult r = runCli(args);
        EXPECT_EQ(r.exitCode, 0) << r.err;
        return readFile(dir / name);
    };
    std::string flags = render("flags.png", {"--ratio", "0.3", "--alpha", "3.5", "--grain", "classic",
                                             "--ink-color", "0.3,0.2,0.1", "--seed", "9"});
    EXPECT_EQ(render("preset.png", {"--preset", (dir / "look.json").string()}), flags);
    // A flag after the preset wins, whatever the order on the command line.
    std::string override = render("override.png", {"--alpha", "2", "--preset", (dir / "look.json").string()});
    EXPECT_EQ(override, render("override_flags.png", {"--ratio", "0.3", "--alpha", "2", "--grain", "classic",
                                                      "--ink-color", "0.3,0.2,0.1", "--seed", "9"}));
    EXPECT_NE(override, flags);
    // A built-in by name, and `charcoal presets NAME` prints a file that draws the same.
    std::string builtin = render("builtin.png", {"--preset", "sepia-conte"});
    CliResult printed = runCli({"presets", "sepia-conte"});
    ASSERT_EQ(printed.exitCode, 0) << printed.err;
    writeFile(dir / "printed.json", printed.out);
    EXPECT_EQ(render("printed.png", {"--preset", (dir / "printed.json").string()}), builtin);
}

// `charcoal presets NAME` prints every field but the light, which no built-in sets: a printed light would
// override each EXR's own in composite, so the file would not draw what the preset draws.
TEST(PresetsCli, APrintedBuiltinPresetLeavesTheLightOutAndCompositesTheSame) {
    for (const tools::BuiltinPreset& builtin : tools::builtinPresets()) {
        SCOPED_TRACE(builtin.name);
        CliResult printed = runCli({"presets", builtin.name});
        ASSERT_EQ(printed.exitCode, 0) << printed.err;
        nlohmann::json file = nlohmann::json::parse(printed.out);
        EXPECT_FALSE(file["params"].contains("light")) << printed.out;
        Preset back = parsePreset(printed.out, "printed");
        EXPECT_EQ(tools::presetJson(back.params, ""),
                  tools::presetJson(tools::loadPreset(builtin.name).params, ""));
    }
    TempDir dir;
    const std::string gb = (dir / "lit.exr").string();
    CliResult g = runCli({"gbuffer", kBunny, "--size", "64x48", "--light", "1,0.2,0.3", "-o", gb, "-q"});
    ASSERT_EQ(g.exitCode, 0) << g.err;
    CliResult printed = runCli({"presets", "sepia-conte"});
    ASSERT_EQ(printed.exitCode, 0) << printed.err;
    writeFile(dir / "mine.json", printed.out);
    auto composite = [&](const std::string& name, const std::string& preset) {
        CliResult r = runCli({"composite", gb, "-o", (dir / name).string(), "--preset", preset, "-q"});
        EXPECT_EQ(r.exitCode, 0) << r.err;
        return readFile(dir / name);
    };
    EXPECT_EQ(composite("mine.png", (dir / "mine.json").string()), composite("builtin.png", "sepia-conte"));
}

// A preset that sets the classic grain or the light medium and no colour draws in that look's own colours
// (applyOwnColours); printed, it names them, so the file draws what the preset draws, not Params{}' cream.
TEST(PresetsCli, APrintedPresetNamesTheColoursItDrawsIn) {
    TempDir dir;
    writeFile(dir / "classic.json",
              R"({"charcoal_preset": 1, "params": {"grain": "classic", "ratio": 0.4}})");
    writeFile(dir / "chalk.json", R"({"charcoal_preset": 1, "params": {"medium": "light"}})");
    const Params chalk = tools::loadPreset(tools::kLightMediumColours).params;
    for (auto [file, paper] :
         {std::pair("classic.json", kArticlePaperColor), std::pair("chalk.json", chalk.paperColor)}) {
        SCOPED_TRACE(file);
        EXPECT_EQ(resolvedFrom({"--preset", (dir / file).string()}).paperColor, paper) << "as drawn";
        CliResult printed = runCli({"presets", (dir / file).string()});
        ASSERT_EQ(printed.exitCode, 0) << printed.err;
        writeFile(dir / "printed.json", printed.out);
        const Preset back = tools::loadPreset((dir / "printed.json").string());
        EXPECT_EQ(back.params.paperColor, paper) << printed.out;
        EXPECT_EQ(resolvedFrom({"--preset", (dir / "printed.json").string()}),
                  resolvedFrom({"--preset", (dir / file).string()}));
    }
}

// Each cell of a sweep is drawn in the colours `charcoal render` gives its flags: across --vary
// grain=coherent,classic the coherent cell is on the cream sheet and the classic one on the article's white,
// whichever the command's own --grain was.
TEST(PresetsCli, ASweepsCellsTakeTheColoursTheirGrainDrawsIn) {
    TempDir dir;
    for (const char* base : {"coherent", "classic"}) {
        SCOPED_TRACE(base);
        const std::string sheet = (dir / (std::string(base) + ".png")).string();
        CliResult r = runCli({"sweep", kBunny, "-o", sheet, "--vary", "grain=coherent,classic", "--grain",
                              base, "--size", "96x72", "-q"});
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const io::ImageRgba8 image = io::readPng(sheet);
        // The share of each half's pixels tinted as the cream page is (red above blue by more than 8 codes):
        // the left cell's half against the right's.
        auto tinted = [&](uint32_t x0, uint32_t x1) {
            size_t count = 0, all = 0;
            for (uint32_t y = 0; y < image.height; ++y)
                for (uint32_t x = x0; x < x1; ++x, ++all) {
                    const uint8_t* p = &image.pixels[(size_t(y) * image.width + x) * 4];
                    count += p[0] > p[2] + 8;
                }
            return double(count) / double(all);
        };
        const double coherent = tinted(0, image.width / 2), classic = tinted(image.width / 2, image.width);
        std::printf("%s sweep: cream-tinted pixels, coherent cell's half %.3f, classic's %.3f\n", base,
                    coherent, classic);
        // The coherent cell covers 0.38 of its half, the board and the captions the rest.
        EXPECT_GT(coherent, 0.25) << "the coherent cell is on the cream sheet";
        EXPECT_LT(classic, 0.01) << "the classic cell is on the article's white";
    }
}

TEST(PresetsCli, BadPresetsAreBadInputNamingTheFile) {
    TempDir dir;
    writeFile(dir / "bad.json", R"({"charcoal_preset": 1, "params": {"paper-relief": 9}})");
    for (const char* command : {"render", "composite", "gbuffer"}) {
        SCOPED_TRACE(command);
        const char* output = std::string(command) == "gbuffer" ? "o.exr" : "o.png";
        CliResult r = runCli(
            {command, "input", "-o", (dir / output).string(), "--preset", (dir / "bad.json").string()});
        EXPECT_EQ(r.exitCode, 1) << r.err;
        EXPECT_TRUE(contains(r.err, std::string("charcoal ") + command + ": error: preset '" +
                                        (dir / "bad.json").string() +
                                        "': params.paper-relief = 9 is out of range"))
            << r.err;
    }
    CliResult missing = runCli({"render", kBunny, "-o", (dir / "o.png").string(), "--preset", "sepia-cont"});
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_TRUE(contains(missing.err, "no built-in preset of that name (did you mean sepia-conte?)"))
        << missing.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "o.png"));
}

// Hostile preset and camera-track files (issue #27): each refused by name before it can hang, crash or be
// read whole. A FIFO with no writer once blocked open() for ever, /dev/zero grew without end, a directory
// read as "unexpected end of input", and 100,000 nested brackets overflowed the stack (SIGSEGV) while the
// error about them was formatted.
TEST(PresetsCli, SpecialHugeAndDeepFilesAreRefusedByName) {
    TempDir dir;
    const std::string deep = std::string(R"({"charcoal_preset": 1, "params": )") + std::string(100000, '[') +
                             std::string(100000, ']') + "}"; // valid JSON: what crashed was the message
    writeFile(dir / "deep.json", deep);
    EXPECT_TRUE(contains(errorOf([&] { tools::loadPreset((dir / "deep.json").string()); }),
                         "deep.json': nested more than 64 arrays and objects deep"));
    writeFile(dir / "deep_track.json",
              R"({"frames": )" + std::string(100000, '[') + std::string(100000, ']') + "}");
    EXPECT_TRUE(contains(errorOf([&] { exr::CameraTrack::load(dir / "deep_track.json"); }),
                         "nested more than 64 arrays and objects deep"));
    ASSERT_EQ(mkfifo((dir / "fifo.json").c_str(), 0600), 0);
    EXPECT_TRUE(contains(errorOf([&] { tools::loadPreset((dir / "fifo.json").string()); }),
                         "fifo.json' is not a regular file (it is a FIFO)"));
    EXPECT_TRUE(contains(errorOf([&] { tools::loadPreset("/dev/zero"); }),
                         "'/dev/zero' is not a regular file (it is a character device)"));
    EXPECT_TRUE(contains(errorOf([&] { tools::loadPreset(dir.path().string()); }),
                         "' is not a regular file (it is a directory)"));
    writeFile(dir / "huge.json", std::string(5u << 20, ' '));
    EXPECT_TRUE(contains(errorOf([&] { tools::loadPreset((dir / "huge.json").string()); }),
                         "huge.json' is 5242880 bytes, more than the 4 MiB allowed for a preset"));
    // From the command line: bad input (1), not a crash, and the error names the file.
    CliResult r =
        runCli({"render", kBunny, "-o", (dir / "o.png").string(), "--preset", (dir / "deep.json").string()});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_TRUE(contains(r.err, "deep.json': nested more than 64")) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "o.png"));
}

} // namespace
} // namespace charcoal::testing
