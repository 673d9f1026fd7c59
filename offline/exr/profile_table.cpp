#include "offline/exr/profile_table.h"

#include "charcoal/error.h"
#include "offline/exr/blender_names.h"
#include "offline/exr/charcoal_profile.h"

#include <algorithm>
#include <set>

namespace charcoal::exr {
namespace {

// --- blender: <ViewLayer>.<Pass>.<Channel> --------------------------------------------------------------

bool hasBlenderPassName(const ChannelIndex& index) {
    for (const std::string& name : index.names()) {
        std::string layer, pass, channel;
        if (splitBlenderName(name, layer, pass, channel) && isBlenderPass(pass)) return true;
    }
    return false;
}

std::string listed(const std::set<std::string>& layers) {
    std::vector<std::string> names;
    for (const std::string& layer : layers)
        names.push_back(quotedName(layer));
    return names.empty() ? std::string("none") : joined(names);
}

// The view layer with G-buffer passes (normal or UV); the requested one must have some known pass.
std::string chooseBlenderLayer(const ChannelIndex& index, const std::string& requested) {
    std::set<std::string> all, withData;
    for (const std::string& name : index.names()) {
        std::string layer, pass, channel;
        if (!splitBlenderName(name, layer, pass, channel) || !isBlenderPass(pass)) continue;
        all.insert(layer);
        if (pass == "Normal" || pass == "UV") withData.insert(layer);
    }
    const std::string file = quotedName(index.file().path().string());
    if (!requested.empty()) {
        if (!all.count(requested))
            throw Error("input " + file + " has no view layer '" + requested + "'; its layers are " +
                        listed(all));
        return requested;
    }
    if (withData.size() == 1) return *withData.begin();
    if (withData.size() > 1)
        throw Error("input " + file + " has several view layers with G-buffer passes (" + listed(withData) +
                    "); choose one with --layer NAME");
    return all.size() == 1 ? *all.begin() : std::string();
}

std::array<RoleNames, kRoleCount> blenderRoles() {
    std::array<RoleNames, kRoleCount> roles;
    for (const BlenderPass& pass : blenderPasses()) {
        std::vector<std::string> names;
        for (const std::string& channel : pass.channels)
            names.push_back("<layer>." + std::string(pass.pass) + "." + channel);
        roles[size_t(pass.role)].channels.push_back(names);
    }
    return roles;
}

std::vector<ProfileSpec> makeBuiltinProfiles() {
    std::vector<ProfileSpec> table;

    ProfileSpec charcoal;
    charcoal.name = "charcoal";
    charcoal.description =
        "what 'charcoal gbuffer' writes: N.X/Y/Z, A, intensity, uv.U/V (+ its light and camera)";
    charcoal.claims = [](const ChannelIndex& index) {
        const Imf::Header& header = index.file().header(0);
        return header.find(kProfileAttribute) != header.end();
    };
    charcoal.roles[size_t(Role::Normal)].channels = {{"N.X", "N.Y", "N.Z"}};
    charcoal.roles[size_t(Role::Uv)].channels = {{"uv.U", "uv.V"}};
    charcoal.roles[size_t(Role::Intensity)].channels = {{"intensity"}};
    charcoal.roles[size_t(Role::Coverage)].channels = {{"A"}};
    charcoal.roles[size_t(Role::Depth)].channels = {{"Z"}};
    charcoal.fallback = "nuke"; // beauty, albedo and position, when a user adds them
    table.push_back(std::move(charcoal));

    ProfileSpec blender;
    blender.name = "blender";
    blender.description =
        "<ViewLayer>.Normal.X/Y/Z, .UV.U/V, .Combined.R/G/B/A, .Depth.Z, .Position.X/Y/Z, "
        ".DiffCol.R/G/B (Blender 4: 'Diffuse Color'); --layer picks the view layer when several "
        "have passes";
    blender.claims = [](const ChannelIndex& index) {
        const Imf::Header& header = index.file().header(0);
        return header.find("BlenderMultiChannel") != header.end() || hasBlenderPassName(index);
    };
    blender.chooseLayer = chooseBlenderLayer;
    blender.roles = blenderRoles();
    table.push_back(std::move(blender));

    ProfileSpec nuke;
    nuke.name = "nuke";
    nuke.description =
        "Nuke, Arnold, generic: N.X/Y/Z or N.R/G/B or N.red/..., uv.U/V or UV.*, R G B A, Z, P.X/Y/Z";
    nuke.claims = [](const ChannelIndex&) { return true; };
    nuke.roles[size_t(Role::Normal)].layers = {"N", "Normal", "normal", "normals", "Normals"};
    nuke.roles[size_t(Role::Uv)].layers = {"uv", "UV", "st", "UVs"};
    nuke.roles[size_t(Role::Intensity)].channels = {{"intensity"}, {"charcoal.intensity"}};
    nuke.roles[size_t(Role::Coverage)].channels = {{"A"},          {"a"},     {"rgba.A"},
                                                   {"rgba.alpha"}, {"alpha"}, {"beauty.A"}};
    nuke.roles[size_t(Role::Beauty)] = {{"rgba", "beauty", "RGBA"}, {{"R", "G", "B"}, {"r", "g", "b"}}};
    nuke.roles[size_t(Role::Depth)].channels = {{"Z"}, {"depth.Z"}, {"Depth.Z"}, {"depth"}, {"z"}, {"Z.Z"}};
    nuke.roles[size_t(Role::Albedo)].layers = {"albedo", "Albedo", "diffuse_albedo", "DiffCol",
                                               "diffuse_color"};
    nuke.roles[size_t(Role::Position)].layers = {"P", "Pworld", "P_world", "position", "Position"};
    // Object IDs: an ID channel, or Arnold's and Nuke's Cryptomatte AOV's rank-0 ID.
    nuke.roles[size_t(Role::ObjectId)].channels = {{"id"},
                                                   {"ID"},
                                                   {"objectId"},
                                                   {"object_id"},
                                                   {"crypto_object00.R"},
                                                   {"crypto_object00.r"},
                                                   {"CryptoObject00.R"},
                                                   {"CryptoObject00.r"}};
    table.push_back(std::move(nuke));
    return table;
}

} // namespace

std::span<const ProfileSpec> builtinProfiles() {
    static const std::vector<ProfileSpec> table = makeBuiltinProfiles();
    return table;
}

const ProfileSpec& findProfile(std::span<const ProfileSpec> table, const std::string& name) {
    for (const ProfileSpec& spec : table)
        if (spec.name == name) return spec;
    throw Error("--profile '" + name + "': expected " + profileChoices(table));
}

std::string profileChoices(std::span<const ProfileSpec> table) {
    std::string out = "auto";
    for (size_t i = 0; i < table.size(); ++i)
        out += (i + 1 == table.size() ? " or " : ", ") + table[i].name;
    return out;
}

std::string profileHelp(std::span<const ProfileSpec> table) {
    constexpr size_t kColumns = 104; // as the rest of --help
    size_t width = 0;
    for (const ProfileSpec& spec : table)
        width = std::max(width, spec.name.size());
    const std::string indent(2 + width + 2, ' ');
    std::string out;
    for (const ProfileSpec& spec : table) {
        std::string line = "  " + spec.name + std::string(width + 2 - spec.name.size(), ' ');
        // Word-wrapped, continuation lines under the description's first word.
        for (size_t start = 0; start < spec.description.size();) {
            size_t end = spec.description.find(' ', start);
            if (end == std::string::npos) end = spec.description.size();
            std::string word = spec.description.substr(start, end - start);
            if (line.size() + word.size() > kColumns && line.size() > indent.size()) {
                out += line + "\n";
                line = indent;
            } else if (line.size() > indent.size()) {
                line += " ";
            }
            line += word;
            start = end + 1;
        }
        out += line + "\n";
    }
    return out;
}

} // namespace charcoal::exr
