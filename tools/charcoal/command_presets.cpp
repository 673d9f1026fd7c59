// charcoal presets [NAME|FILE]: the built-in presets, or one preset written out whole as a starting file.
#include "tools/charcoal/cli_common.h"
#include "tools/charcoal/param_options.h"
#include "tools/charcoal/presets.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>

namespace charcoal::tools {

namespace {

int runPresets(const std::string& which) {
    if (which.empty()) {
        for (const BuiltinPreset& builtin : builtinPresets()) {
            Preset preset = parsePreset(builtin.json, std::string("built-in ") + builtin.name);
            std::printf("%-14s %s\n", builtin.name, preset.description.c_str());
        }
        return kExitOk;
    }
    // Every field written, so the file shows what each value is and can be edited from there; but the
    // light only when the preset sets it: a printed light would override each EXR's own, and the file
    // would no longer draw what the preset draws.
    Preset preset = loadPreset(which);
    const bool withLight = preset.keys.count("light") > 0;
    // The colours as the preset draws them: written out, a classic grain's or a light medium's own colours
    // (applyOwnColours) would otherwise become Params{}' cream, named in the file.
    applyOwnColours(preset.params, preset.keys.count("ink-color") || preset.keys.count("paper-color"));
    std::fputs(presetJson(preset.params, preset.description, withLight).c_str(), stdout);
    return kExitOk;
}

} // namespace

Command addPresetsCommand(CLI::App& root) {
    auto which = std::make_shared<std::string>();
    CLI::App* app =
        root.add_subcommand("presets", "list the built-in presets, or print one as a starting file");
    app->description("Without an argument, lists the built-in presets that --preset NAME takes (render, "
                     "composite, gbuffer,\n"
                     "sweep, charcoal_viewer). With a name or a file, checks it and prints it with every "
                     "parameter, in the\n"
                     "preset format (docs/presets.md): 'charcoal presets sepia-conte > mine.json' starts a "
                     "preset of your own.");
    app->add_option("preset", *which, "a built-in preset's name or a preset file")->option_text("NAME|FILE");
    app->footer("Examples:\n"
                "  charcoal presets\n"
                "  charcoal presets sepia-conte > out/mine.json\n"
                "\n" +
                exitStatusHelp());
    return {app, [which] { return runPresets(*which); }};
}

} // namespace charcoal::tools
