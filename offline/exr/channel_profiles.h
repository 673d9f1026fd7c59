// offline/exr/channel_profiles.h — which channels of an EXR file hold which part of the G-buffer.
//
// A role is one quantity the charcoal pass reads (docs/gbuffer.md, "EXR files"):
//   normal (3: x y z)  uv (2: u v)  intensity (1)  coverage (1: alpha)  beauty (3: r g b)  depth (1)
//   albedo (3: r g b, the diffuse colour; only used by --intensity lighting)
// A profile is a naming convention for them, detected from the file or chosen with --profile:
//   blender   multilayer files: <ViewLayer>.<Pass>.<Channel>, e.g. ViewLayer.Normal.X, ViewLayer.UV.U,
//             ViewLayer.Combined.A, ViewLayer.Depth.Z, ViewLayer.DiffCol.R (Blender 4: "Diffuse Color").
//             Layer names may contain dots ("ViewLayer.001"); the pass and channel are the last two fields.
//   nuke      Nuke, Arnold and most others: N.X/Y/Z or N.R/G/B or N.red/green/blue, uv.U/V or UV.*, bare
//             R G B A, Z or depth.Z.
//   charcoal  what `charcoal gbuffer` writes: N.X N.Y N.Z, A, intensity, uv.U uv.V.
// Detection: the charcoal.gbuffer header attribute means charcoal; Blender's BlenderMultiChannel attribute or
// any channel named <Layer>.<known Blender pass>.<Channel> means blender; anything else is nuke.
// --channel ROLE=NAME overrides one role: NAME is a channel (one-component roles), a layer whose components
// are found with the suffixes above (normal=Nw finds Nw.X Nw.Y Nw.Z), or an explicit list (uv=s,t).
#pragma once

#include "offline/io/exr_channels.h"

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace charcoal::exr {

enum class Role { Normal, Uv, Intensity, Coverage, Beauty, Depth, Albedo };
inline constexpr size_t kRoleCount = 7;

const char* roleName(Role role);
int roleComponents(Role role);
// Throws charcoal::Error listing the role names when `name` is none of them.
Role parseRole(const std::string& name);

enum class Profile { Auto, Blender, Nuke, Charcoal };

const char* profileName(Profile profile);
// Throws charcoal::Error listing the profile names when `name` is none of them.
Profile parseProfile(const std::string& name);

struct ChannelOverride {
    Role role = Role::Normal;
    std::string name; // a channel, a layer, or a comma-separated list of channels
};

// "ROLE=NAME", as --channel takes it. Throws charcoal::Error naming the text when malformed.
ChannelOverride parseChannelOverride(const std::string& text);

struct ProfileRequest {
    Profile profile = Profile::Auto;
    std::string layer; // Blender view layer; empty: the only one that has data passes
    std::string part;  // only channels of the part with this name; empty: every part
    std::vector<ChannelOverride> overrides;
};

struct ChannelMapping {
    Profile profile = Profile::Nuke; // never Auto
    std::string layer;               // the Blender view layer used; empty for the other profiles
    int part = -1;                   // the part --part chose; -1: every part
    std::array<std::vector<const io::ExrChannel*>, kRoleCount>
        roles; // into ExrFile::channels(); empty: absent

    const std::vector<const io::ExrChannel*>& operator[](Role role) const { return roles[size_t(role)]; }
    bool has(Role role) const { return !roles[size_t(role)].empty(); }
    // The part the G-buffer mostly comes from (the first of normal, uv, beauty found): its header is the
    // one an EXR output keeps.
    int primaryPart() const;
};

// Detects or applies the profile, picks the layer and finds every role the file has. Throws charcoal::Error
// naming the file when --part or --layer names nothing in it (listing what is there), when several Blender
// view layers qualify and none was chosen, when a used channel name is in several parts, or when an
// override names a channel the file lacks.
ChannelMapping mapChannels(const io::ExrFile& file, const ProfileRequest& request);

// Throws charcoal::Error when one of `required` is absent, with the roles found, the roles missing (each
// with the channel names the profile looks for) and the file's channel names. `needs` says what for.
void requireRoles(const io::ExrFile& file, const ChannelMapping& mapping, std::span<const Role> required,
                  const std::string& needs);

} // namespace charcoal::exr
