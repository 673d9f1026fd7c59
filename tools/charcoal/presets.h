// tools/charcoal/presets.h — presets: Params in a small JSON file (docs/presets.md), and the built-in ones.
//
//   {
//     "charcoal_preset": 1,
//     "description": "sepia conte on cream paper",
//     "params": { "alpha": 2.5, "ink-color": [0.35, 0.2, 0.1], "grain": "coherent", "seed": 1 }
//   }
//
// "params" holds any of the keys of charcoal::paramFields() (a number, or [X, Y, Z] for three components),
// of charcoal::paramChoices() (one of its names) and "seed" (a whole number); a key left out keeps
// Params{}'s value, so a preset written before a field existed still loads. Every key and value is checked:
// an unknown key, a wrong type or an out-of-range value is refused with the file, the key and the value.
#pragma once

#include "charcoal/params.h"

#include <filesystem>
#include <set>
#include <span>
#include <string>

namespace charcoal::tools {

struct Preset {
    std::string source; // the file, or "built-in NAME"
    std::string description;
    Params params;              // Params{} with the preset's keys applied
    std::set<std::string> keys; // the keys of "params" the preset sets
};

struct BuiltinPreset {
    const char* name;
    const char* json; // in the file format
};

// The built-in presets, by name: `--preset NAME`, `charcoal presets`.
std::span<const BuiltinPreset> builtinPresets();

// Throws charcoal::Error "preset 'SOURCE': ..." naming the key and value when `json` is not a valid preset.
Preset parsePreset(const std::string& json, const std::string& source);

// A built-in preset's name, else a file. Throws Error (a missing or unreadable file, a bad preset).
Preset loadPreset(const std::string& nameOrFile);

// The file for `params`, every field written, numbers in their shortest exact decimal form (a float read
// back is the same float). Without `withLight` the light is left out, so the file keeps each scene's own
// light as the built-in presets do (a preset's light overrides an EXR's).
std::string presetJson(const Params& params, const std::string& description, bool withLight = true);

// Writes presetJson atomically. Throws Error naming the file.
void savePreset(const std::filesystem::path& path, const Params& params, const std::string& description);

} // namespace charcoal::tools
