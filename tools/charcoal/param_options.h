// tools/charcoal/param_options.h — the charcoal parameter flags of every drawing command, generated from
// charcoal::paramFields() and charcoal::paramChoices() (one flag per row, its range and default shown from
// the row and Params{}), --seed, and --preset FILE|NAME.
//
// The Params a command draws with are built in one order whatever the order on the command line:
// Params{}, then the preset's keys, then the flags given. A flag's bad value is a usage error (64); a bad
// preset file is bad input (1).
#pragma once

#include "charcoal/params.h"
#include "tools/charcoal/presets.h"

#include "tools/charcoal/cli_fwd.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace charcoal::tools {

struct ParamOptions {
    std::string preset; // --preset FILE|NAME; empty: none
    // One per parameter flag given, setting its field (values were parsed when the flag was).
    std::vector<std::function<void(Params&)>> flags;
    std::vector<std::string> given; // the flags' names, as in the table: "ratio", "light", "seed"
};

// Every parameter's name as flags, presets and sweeps spell it: the fields', the choices' and "seed".
std::vector<std::string> paramNames();

// Adds --preset, one flag per table row and --seed to `app`, in the group "Charcoal parameters".
void addParamOptions(CLI::App& app, ParamOptions& options);

struct ResolvedParams {
    Params params;
    std::optional<Preset> preset;
    // --light was given, or the preset sets it: `composite` then uses it instead of the file's light.
    bool lightGiven = false;
    // --ink-color or --paper-color was given, or the preset sets one (applyOwnColours).
    bool coloursGiven = false;
    // What the command should say on stderr before it draws (printParamWarnings).
    std::vector<std::string> warnings;
};

// Prints each of `resolved`'s warnings on stderr as "PROGRAM: warning: ...", `program` the prefix the
// command's own messages take ("charcoal render", "charcoal_viewer").
void printParamWarnings(const ResolvedParams& resolved, const char* program);

// The built-in preset whose colours the light medium takes when none is chosen: chalk white on blue-grey.
inline constexpr const char* kLightMediumColours = "white-chalk";

// Where neither colour was chosen (`coloursGiven` false), the colours of a look's own: the light medium's
// (kLightMediumColours'), else the classic grain's, the article's black on white (kArticleInkColor,
// kArticlePaperColor); Params{}' cream sheet otherwise. With a colour chosen and the light medium, a warning
// in `warnings` (when given) where the ink is darker than the paper: the drawing comes out as a negative.
// resolveParams, the viewer's presets and each cell of a sweep apply the same rule.
void applyOwnColours(Params& params, bool coloursGiven, std::vector<std::string>* warnings = nullptr);

// Params{} + preset + flags, and applyOwnColours. Throws UsageError when the flags alone give an invalid
// Params (a value out of range, a zero light), Error when the preset cannot be loaded.
ResolvedParams resolveParams(const ParamOptions& options);

// The flags that turn Params{} into `params`: every field, choice and seed that differs, in table order, as
// they would be typed ("--ratio 0.4 --ink-color 0.3,0.2,0.1"); numbers in their shortest exact form, so the
// flags reproduce `params` bit for bit (the paper's colour named when it is Params{}' and the classic grain or
// the light medium would otherwise take colours of their own). `skip` names fields left out ("light" when
// it is the file's).
std::string paramFlags(const Params& params, const std::vector<std::string>& skip = {});
// One field's flag as typed, whatever its value: "--light -1,0.6,0.6".
std::string paramFlag(const Params& params, const ParamField& field);

} // namespace charcoal::tools
