// The command line, root and subcommands, as `charcoal` and the Python module (Renderer.run) run it.
#include "tools/charcoal/command_line.h"

#include "charcoal/version.h"
#include "tools/charcoal/cli_common.h"
#include "tools/charcoal/parse_errors.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace charcoal::tools {
namespace {

// The root --help lists each command by a one-line synopsis; its whole description opens the command's
// own --help, as a man page's NAME line and its DESCRIPTION section.
class CommandListFormatter : public CLI::Formatter {
public:
    std::string make_subcommand(const CLI::App* sub) const override {
        std::stringstream out;
        CLI::detail::format_help(out, sub->get_display_name(true), synopsis(*sub), get_column_width());
        return out.str();
    }

private:
    static std::string synopsis(const CLI::App& sub) {
        static constexpr std::pair<const char*, const char*> kSynopses[] = {
            {"render", "draw a mesh (OBJ, 3DS, PLY, glTF...) in charcoal, to PNG or EXR"},
            {"composite",
             "draw EXR G-buffers (Blender, Nuke, Arnold, our own) in charcoal, a frame or a sequence"},
            {"gbuffer", "write a mesh's G-buffer to EXR, a frame or a turntable sequence"},
            {"sweep", "a labelled contact sheet of one or two parameters over a range, for picking values"},
            {"diff", "compare two images (numeric metrics or FLIP) with CI thresholds and a heat map"},
            {"presets", "list the built-in presets, or print one as a starting file"},
            {"textures", "write the generated noise and paper textures as PNG"},
            {"devices", "list the Vulkan devices and the one used by default"},
            {"animate", "turn a PNG frame sequence into one animated PNG"},
        };
        for (const auto& [name, text] : kSynopses)
            if (sub.get_name() == name) return text;
        return sub.get_description();
    }
};

} // namespace

int runCommandLine(std::vector<std::string> args, const CommandEnvironment& environment) {
    CLI::App root("charcoal: G-buffers to charcoal drawings on Vulkan (after Majumder & Gopi, NPAR 2002)",
                  "charcoal");
    root.require_subcommand(1);
    root.formatter(std::make_shared<CommandListFormatter>());
    root.set_version_flag("--version", std::string("charcoal ") + charcoal::versionString());
    root.footer(
        exitStatusHelp() +
        "  'charcoal diff' has its own: 0 pass, 1 warning, 2 failure, 3 and up errors (see its --help)\n"
        "\n"
        "Limits (docs/robustness.md):\n"
        "  models     imported in a child process: at most 10 s, and 2 GiB + 16 bytes per byte of the file\n"
        "             of memory; a crash or hang of the importer is an error naming the file\n"
        "  EXR, PNG   at most 16384 pixels per side (PNG: 2^28 pixels); an incomplete EXR is refused before\n"
        "             its pixels are allocated; diff decodes at most 4 GiB per image, only --channels\n"
        "  outputs    never one of the command's inputs; written whole or not at all\n"
        "\n"
        "Environment:\n"
        "  CHARCOAL_DEVICE          device index to use when --device is not given (see 'charcoal devices')\n"
        "  CHARCOAL_PIPELINE_CACHE  directory of the Vulkan pipeline cache kept between runs, or 'off'\n"
        "                           [default $XDG_CACHE_HOME/charcoal, else ~/.cache/charcoal]; one file "
        "per\n"
        "                           driver and version, written atomically, only when a run added to it\n"
        "\n"
        "Run 'charcoal COMMAND --help' for the flags of each command.\n");
    std::vector<Command> commands = {addRenderCommand(root),   addCompositeCommand(root, environment),
                                     addGBufferCommand(root),  addSweepCommand(root),
                                     addDiffCommand(root),     addPresetsCommand(root),
                                     addTexturesCommand(root), addDevicesCommand(root),
                                     addAnimateCommand(root)};
    for (Command& command : commands)
        command.app->get_formatter()->column_width(34);

    // CLI11 takes the arguments last first. `charcoal diff` also accepts idiff's spellings (-fail 0.02).
    if (!args.empty() && args.front() == "diff") {
        int status = runGuarded("charcoal diff", [&] {
            translateIdiffSpellings(args);
            return int(kExitOk);
        });
        if (status != kExitOk) return status;
    }
    std::reverse(args.begin(), args.end());
    try {
        root.parse(args);
    } catch (const CLI::CallForHelp& e) {
        return root.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return root.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return root.exit(e);
    } catch (const CLI::ParseError& e) {
        const CLI::App& app = innermostParsed(root);
        return reportParseError(programName(root, app), app, e);
    } catch (const std::exception& e) {
        // A malformed flag value (--light 1,2) is thrown by our own parsers during parsing.
        const CLI::App& app = innermostParsed(root);
        std::cerr << programName(root, app) << ": error: " << e.what() << "\n";
        return kExitUsage;
    }
    for (Command& command : commands)
        if (command.app->parsed()) return runGuarded(programName(root, *command.app), command.run);
    return kExitUsage;
}

} // namespace charcoal::tools
