#include "tools/charcoal/param_options.h"

#include "tools/charcoal/cli_common.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <sstream>

namespace charcoal::tools {

namespace {

std::string fieldText(const ParamField& field, const Params& params) {
    Params copy = params;
    const float* v = field.get(copy);
    std::string text;
    for (int i = 0; i < field.components; ++i)
        text += (i ? "," : "") + shortestDecimal(v[i]);
    return text;
}

std::string presetHelp() {
    std::string names;
    for (const BuiltinPreset& builtin : builtinPresets())
        names += std::string(names.empty() ? "" : ", ") + builtin.name;
    return "start from a preset: a JSON file (docs/presets.md) or a built-in one (" + names +
           "; 'charcoal presets' describes them); the flags below override it";
}

} // namespace

std::vector<std::string> paramNames() {
    std::vector<std::string> names;
    for (const ParamField& field : paramFields())
        names.emplace_back(field.name);
    for (const ParamChoice& choice : paramChoices())
        names.emplace_back(choice.name);
    names.emplace_back("seed");
    return names;
}

void addParamOptions(CLI::App& app, ParamOptions& options) {
    const char* group = "Charcoal parameters";
    app.add_option("--preset", options.preset, presetHelp())->option_text("FILE|NAME")->group(group);
    const Params defaults{};
    for (const ParamField& field : paramFields()) {
        std::ostringstream range;
        range << field.min << ".." << field.max;
        std::string description = std::string(field.description) + " [" + range.str() + "; default " +
                                  fieldText(field, defaults) + "]";
        std::string flag = field.name;
        app.add_option_function<std::string>(
               "--" + flag,
               [&options, &field, flag](const std::string& text) {
                   std::vector<float> values = parseNumbers(flag, text, field.components);
                   options.flags.push_back([&field, values](Params& params) {
                       std::copy(values.begin(), values.end(), field.get(params));
                   });
                   options.given.push_back(flag);
               },
               description)
            ->option_text(field.components == 3 ? "X,Y,Z" : "VALUE")
            ->group(group);
    }
    for (const ParamChoice& choice : paramChoices()) {
        std::string names;
        for (const char* value :
             choice.values) { // appended: GCC 12 warns falsely (-Wrestrict) about "|" + string
            if (!names.empty()) names += '|';
            names += value;
        }
        std::string flag = choice.name;
        app.add_option_function<std::string>(
               "--" + flag,
               [&options, &choice, flag, names](const std::string& text) {
                   for (uint32_t i = 0; i < choice.values.size(); ++i)
                       if (text == choice.values[i]) {
                           options.flags.push_back([&choice, i](Params& params) { choice.set(params, i); });
                           options.given.push_back(flag);
                           return;
                       }
                   throw UsageError("--" + flag + " '" + text + "': expected one of " + names);
               },
               std::string(choice.description) + " [default " + choice.values[choice.get(defaults)] + "]")
            ->option_text(names)
            ->group(group);
    }
    app.add_option_function<uint32_t>(
           "--seed",
           [&options](uint32_t seed) {
               options.flags.push_back([seed](Params& params) { params.seed = seed; });
               options.given.push_back("seed");
           },
           "seed of the noise and paper textures [default " + std::to_string(defaults.seed) + "]")
        ->option_text("N")
        ->group(group);
}

void applyOwnColours(Params& params, bool coloursGiven, std::vector<std::string>* warnings) {
    // The light medium with Params{}' black ink on its light paper would lay black where the light falls: a
    // photographic negative nobody asked for. Unless a colour was chosen, it gets its own: the white-chalk
    // preset's, chalk white on toned paper (one definition of them, the preset's).
    if (params.medium == Medium::Light && !coloursGiven) {
        const Params chalk = loadPreset(kLightMediumColours).params;
        params.inkColor = chalk.inkColor;
        params.paperColor = chalk.paperColor;
    } else if (params.grain == GrainModel::Classic && !coloursGiven) {
        // The article's grain on the article's page: its figures, and the goldens made from them, are black
        // on white; Params{}' cream sheet is the drawing's.
        params.inkColor = kArticleInkColor;
        params.paperColor = kArticlePaperColor;
    } else if (params.medium == Medium::Light && warnings) {
        // A colour chosen, the other kept: a dark ink on a light paper still draws the negative.
        auto luminance = [](const Vec3& c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; };
        auto text = [](const Vec3& c) {
            return shortestDecimal(c.x) + "," + shortestDecimal(c.y) + "," + shortestDecimal(c.z);
        };
        const Vec3 ink = params.inkColor, paper = params.paperColor;
        if (luminance(ink) < luminance(paper))
            warnings->push_back(
                "--medium light lays the ink where the light falls, and this ink (" + text(ink) +
                ") is darker than the paper (" + text(paper) +
                "): the drawing comes out as a negative; give a light ink on a darker paper (the " +
                std::string(kLightMediumColours) + " preset's: --preset " + kLightMediumColours + ")");
    }
}

ResolvedParams resolveParams(const ParamOptions& options) {
    // The flags alone first: an out-of-range flag is refused as the usage error it is, whatever the preset.
    Params flagsOnly;
    for (const auto& set : options.flags)
        set(flagsOnly);
    if (std::string problem = validateParams(flagsOnly); !problem.empty()) throw UsageError("--" + problem);

    ResolvedParams resolved;
    if (!options.preset.empty()) {
        resolved.preset = loadPreset(options.preset);
        resolved.params = resolved.preset->params;
        resolved.lightGiven = resolved.preset->keys.count("light") > 0;
    }
    for (const auto& set : options.flags)
        set(resolved.params);
    auto given = [&](const char* name) {
        return std::find(options.given.begin(), options.given.end(), name) != options.given.end() ||
               (resolved.preset && resolved.preset->keys.count(name) > 0);
    };
    resolved.lightGiven = given("light");
    resolved.coloursGiven = given("ink-color") || given("paper-color");
    applyOwnColours(resolved.params, resolved.coloursGiven, &resolved.warnings);
    if (std::string problem = validateParams(resolved.params); !problem.empty())
        throw UsageError("--" + problem);
    return resolved;
}

void printParamWarnings(const ResolvedParams& resolved, const char* program) {
    for (const std::string& warning : resolved.warnings)
        std::fprintf(stderr, "%s: warning: %s\n", program, warning.c_str());
}

std::string paramFlag(const Params& params, const ParamField& field) {
    return std::string("--") + field.name + " " + fieldText(field, params);
}

std::string paramFlags(const Params& params, const std::vector<std::string>& skip) {
    auto skipped = [&](const std::string& name) {
        return std::find(skip.begin(), skip.end(), name) != skip.end();
    };
    const Params defaults{};
    // Flags that name no colour get the look's own from resolveParams (applyOwnColours): where those are not
    // `params`' colours, a page in Params{}' colours is named, so the flags still draw it.
    Params recoloured = params;
    applyOwnColours(recoloured, false);
    const bool coloursNamed =
        params.inkColor != defaults.inkColor || params.paperColor != defaults.paperColor;
    const bool recolouredUnnamed = !coloursNamed && (recoloured.inkColor != params.inkColor ||
                                                     recoloured.paperColor != params.paperColor);
    std::string flags;
    for (const ParamField& field : paramFields()) {
        const bool named = field.name == std::string("paper-color") && recolouredUnnamed;
        if (!skipped(field.name) && (named || fieldText(field, params) != fieldText(field, defaults)))
            flags += (flags.empty() ? "" : " ") + paramFlag(params, field);
    }
    for (const ParamChoice& choice : paramChoices())
        if (!skipped(choice.name) && choice.get(params) != choice.get(defaults))
            flags += std::string(flags.empty() ? "" : " ") + "--" + choice.name + " " +
                     choice.values[choice.get(params)];
    if (!skipped("seed") && params.seed != defaults.seed)
        flags += std::string(flags.empty() ? "" : " ") + "--seed " + std::to_string(params.seed);
    return flags;
}

} // namespace charcoal::tools
