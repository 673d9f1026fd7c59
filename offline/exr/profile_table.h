// offline/exr/profile_table.h — the EXR naming conventions charcoal knows, as data: one row per profile.
//
// A profile says where each G-buffer role's channels are, and whether a file follows it. Adding one is
// adding a row to builtinProfiles() (profile_table.cpp): detection, mapping, the missing-role message, the
// --profile values and the composite --help text all come from the rows. tests/test_exr_profile_table.cpp
// adds a fictitious one to a table of its own to show it.
#pragma once

#include "offline/exr/channel_index.h"
#include "offline/exr/roles.h"

#include <array>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace charcoal::exr {

// Where one role's channels may be, tried in order: first the layers (their components found with the
// role's suffixes: "N" finds N.X N.Y N.Z, or N.R N.G N.B...), then whole channel-name lists. "<layer>" in a
// name stands for the view layer the profile chose (ProfileSpec::chooseLayer).
struct RoleNames {
    std::vector<std::string> layers;
    std::vector<std::vector<std::string>> channels;
};

struct ProfileSpec {
    std::string name;        // what --profile takes: "blender"
    std::string description; // one line of --help: the names it reads
    // True when the file follows this convention. Auto-detection takes the first row that claims the
    // file, so the catch-all row comes last.
    std::function<bool(const ChannelIndex&)> claims;
    // For files with several layers of passes (Blender's view layers): the layer to read, given the one
    // asked for with --layer (empty: choose). Throws charcoal::Error naming the file when the requested
    // layer is absent or several qualify. Empty function: the profile has no layers and --layer is unused.
    std::function<std::string(const ChannelIndex&, const std::string& requested)> chooseLayer;
    std::array<RoleNames, kRoleCount> roles;
    // A row whose names serve the roles this one lists none for (the charcoal profile's beauty); empty: none.
    std::string fallback;
};

// blender, nuke (the catch-all: Nuke, Arnold and most renderers) and charcoal (what `charcoal gbuffer`
// writes), detected in the order charcoal, blender, nuke.
std::span<const ProfileSpec> builtinProfiles();

// The row named `name`; throws charcoal::Error listing "auto" and the table's names when there is none.
const ProfileSpec& findProfile(std::span<const ProfileSpec> table, const std::string& name);
// "auto, blender, nuke or charcoal": the values --profile takes.
std::string profileChoices(std::span<const ProfileSpec> table);
// The table as --help shows it: one "  name  description" line per row.
std::string profileHelp(std::span<const ProfileSpec> table);

} // namespace charcoal::exr
