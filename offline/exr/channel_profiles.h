// offline/exr/channel_profiles.h — which channels of an EXR file hold which role of the G-buffer.
//
// The roles are those of offline/exr/roles.h; the naming conventions (profiles) are the rows of
// offline/exr/profile_table.h, detected from the file (the first row that claims it) or chosen with
// --profile. --channel ROLE=NAME overrides one role: NAME is a channel (one-component roles), a layer whose
// components are found with the role's suffixes (normal=Nw finds Nw.X Nw.Y Nw.Z), or an explicit list
// (uv=s,t).
#pragma once

#include "offline/exr/profile_table.h"
#include "offline/exr/roles.h"
#include "offline/io/exr_channels.h"

#include <array>
#include <span>
#include <string>
#include <vector>

namespace charcoal::exr {

struct ChannelOverride {
    Role role = Role::Normal;
    std::string name; // a channel, a layer, a comma-separated list of channels, or kNoChannels
};

// --channel ROLE=none: the role read from no channel, as if the file had none for it (uv=none: the grain
// anchored on the positions or the depth, as a file without a UV pass is).
inline constexpr const char* kNoChannels = "none";

// "ROLE=NAME", as --channel takes it. Throws charcoal::Error naming the text when malformed.
ChannelOverride parseChannelOverride(const std::string& text);

struct ProfileRequest {
    std::string profile = "auto"; // "auto" or a profile's name
    std::string layer;            // Blender view layer; empty: the only one that has data passes
    std::string part;             // only channels of the part with this name; empty: every part
    std::vector<ChannelOverride> overrides;
};

struct ChannelMapping {
    std::span<const ProfileSpec> table;   // the profiles it was mapped with
    const ProfileSpec* profile = nullptr; // the row of `table` used: detected or requested
    std::string layer;                    // the view layer used; empty for profiles without layers
    int part = -1;                        // the part --part chose; -1: every part
    std::array<std::vector<const io::ExrChannel*>, kRoleCount>
        roles; // into ExrFile::channels(); empty: absent

    const std::vector<const io::ExrChannel*>& operator[](Role role) const { return roles[size_t(role)]; }
    bool has(Role role) const { return !roles[size_t(role)].empty(); }
    // The part the G-buffer mostly comes from (the first of normal, uv, beauty found): its header is the
    // one an EXR output keeps.
    int primaryPart() const;
};

// Detects or applies the profile from `table`, picks the layer and finds every role the file has. Throws
// charcoal::Error naming the file when --part or --layer names nothing in it (listing what is there), when
// several view layers qualify and none was chosen, when a used channel name is in several parts, when an
// override names a channel the file lacks, or when --profile names no row of the table.
ChannelMapping mapChannels(const io::ExrFile& file, const ProfileRequest& request,
                           std::span<const ProfileSpec> table = builtinProfiles());

// Throws charcoal::Error when one of `required` is absent, with the roles found, the roles missing (each
// with the channel names the profile looks for) and the file's channel names. `needs` says what for.
void requireRoles(const io::ExrFile& file, const ChannelMapping& mapping, std::span<const Role> required,
                  const std::string& needs);

} // namespace charcoal::exr
