#include "offline/exr/channel_profiles.h"

#include "offline/exr/blender_names.h"
#include "offline/exr/charcoal_profile.h"
#include "charcoal/error.h"

#include <algorithm>
#include <map>
#include <set>

namespace charcoal::exr {
namespace {

struct RoleInfo {
    const char* name;
    int components;
};

constexpr RoleInfo kRoles[kRoleCount] = {
    {"normal", 3}, {"uv", 2}, {"intensity", 1}, {"coverage", 1}, {"beauty", 3}, {"depth", 1}, {"albedo", 3},
};

using Suffixes = std::vector<std::vector<std::string>>;

const Suffixes kVectorSuffixes = {
    {"X", "Y", "Z"}, {"x", "y", "z"}, {"R", "G", "B"}, {"r", "g", "b"}, {"red", "green", "blue"}};
const Suffixes kColorSuffixes = {{"R", "G", "B"}, {"r", "g", "b"}, {"red", "green", "blue"}};
const Suffixes kUvSuffixes = {{"U", "V"}, {"u", "v"}, {"X", "Y"},       {"x", "y"},
                              {"R", "G"}, {"r", "g"}, {"red", "green"}, {"s", "t"}};
const Suffixes kScalarSuffixes = {{"Z"}, {"z"}, {"X"}, {"x"}, {"R"}, {"r"}, {"A"}, {"a"}, {"Y"}};

const Suffixes& suffixesFor(Role role) {
    switch (role) {
    case Role::Normal:
        return kVectorSuffixes;
    case Role::Uv:
        return kUvSuffixes;
    case Role::Beauty:
    case Role::Albedo:
        return kColorSuffixes;
    default:
        return kScalarSuffixes;
    }
}

// What the generic (Nuke, Arnold, ...) profile looks for, most specific first: layers whose components
// carry the role's suffixes, then whole channel names.
struct GenericNames {
    std::vector<std::string> layers;
    std::vector<std::vector<std::string>> channels;
};

GenericNames genericNames(Role role) {
    switch (role) {
    case Role::Normal:
        return {{"N", "Normal", "normal", "normals", "Normals"}, {}};
    case Role::Uv:
        return {{"uv", "UV", "st", "UVs"}, {}};
    case Role::Intensity:
        return {{}, {{"intensity"}, {"charcoal.intensity"}}};
    case Role::Coverage:
        return {{}, {{"A"}, {"a"}, {"rgba.A"}, {"rgba.alpha"}, {"alpha"}, {"beauty.A"}}};
    case Role::Beauty:
        return {{"rgba", "beauty", "RGBA"}, {{"R", "G", "B"}, {"r", "g", "b"}}};
    case Role::Depth:
        return {{}, {{"Z"}, {"depth.Z"}, {"Depth.Z"}, {"depth"}, {"z"}, {"Z.Z"}}};
    case Role::Albedo:
        return {{"albedo", "Albedo", "diffuse_albedo", "DiffCol", "diffuse_color"}, {}};
    }
    return {};
}

// Built by appending: GCC 12 warns falsely (-Wrestrict) about "'" + string.
std::string quotedName(const std::string& name) {
    std::string out = "'";
    out += name;
    out += "'";
    return out;
}

std::string quoted(const std::filesystem::path& path) {
    return quotedName(path.string());
}

std::string joined(const std::vector<std::string>& items, const std::string& separator = ", ") {
    std::string out;
    for (const std::string& item : items)
        out += (out.empty() ? "" : separator) + item;
    return out;
}

// The channels visible to the mapping (one part with --part), by name.
class ChannelIndex {
public:
    ChannelIndex(const io::ExrFile& file, const std::string& part) : file_(file) {
        if (!part.empty()) {
            std::vector<std::string> names;
            for (int p = 0; p < file.partCount(); ++p) {
                names.push_back(quotedName(file.partName(p)));
                if (file.partName(p) == part) partIndex = p;
            }
            if (partIndex < 0)
                throw Error("input " + quoted(file.path()) + " has no part named '" + part +
                            "'; its parts are " + joined(names));
        }
        for (const io::ExrChannel& channel : file.channels())
            if (partIndex < 0 || channel.part == partIndex) byName_[channel.name].push_back(&channel);
    }

    int partIndex = -1; // the part --part chose; -1: every part

    // Throws when the name is in several parts: which one is meant cannot be guessed.
    const io::ExrChannel* find(const std::string& name) const {
        auto it = byName_.find(name);
        if (it == byName_.end()) return nullptr;
        if (it->second.size() > 1) {
            std::vector<std::string> parts;
            for (const io::ExrChannel* c : it->second)
                parts.push_back(quotedName(file_.partName(c->part)));
            throw Error("input " + quoted(file_.path()) + ": channel '" + name + "' is in parts " +
                        joined(parts) + "; choose one with --part NAME");
        }
        return it->second.front();
    }

    // All of `names`, or nothing.
    std::vector<const io::ExrChannel*> findAll(const std::vector<std::string>& names) const {
        std::vector<const io::ExrChannel*> found;
        for (const std::string& name : names)
            if (const io::ExrChannel* channel = find(name))
                found.push_back(channel);
            else
                return {};
        return found;
    }

    std::vector<const io::ExrChannel*> findLayer(const std::string& layer, Role role) const {
        for (const std::vector<std::string>& suffixes : suffixesFor(role)) {
            if (int(suffixes.size()) != roleComponents(role)) continue;
            std::vector<std::string> names;
            for (const std::string& suffix : suffixes)
                names.push_back(layer + "." + suffix);
            if (auto found = findAll(names); !found.empty()) return found;
        }
        return {};
    }

    std::vector<std::string> names() const {
        std::vector<std::string> out;
        for (const auto& [name, channels] : byName_)
            out.push_back(name);
        return out;
    }

private:
    const io::ExrFile& file_;
    std::map<std::string, std::vector<const io::ExrChannel*>> byName_;
};

// Layers with any known pass, and those with data passes (normal or UV), in name order.
void blenderLayers(const ChannelIndex& index, std::set<std::string>& all, std::set<std::string>& withData) {
    for (const std::string& name : index.names()) {
        std::string layer, pass, channel;
        if (!splitBlenderName(name, layer, pass, channel) || !isBlenderPass(pass)) continue;
        all.insert(layer);
        if (pass == "Normal" || pass == "UV") withData.insert(layer);
    }
}

std::string chooseBlenderLayer(const io::ExrFile& file, const ChannelIndex& index,
                               const std::string& requested) {
    std::set<std::string> all, withData;
    blenderLayers(index, all, withData);
    auto list = [](const std::set<std::string>& layers) {
        std::vector<std::string> names;
        for (const std::string& layer : layers)
            names.push_back(quotedName(layer));
        return names.empty() ? std::string("none") : joined(names);
    };
    if (!requested.empty()) {
        if (!all.count(requested))
            throw Error("input " + quoted(file.path()) + " has no view layer '" + requested +
                        "'; its layers are " + list(all));
        return requested;
    }
    if (withData.size() == 1) return *withData.begin();
    if (withData.size() > 1)
        throw Error("input " + quoted(file.path()) + " has several view layers with G-buffer passes (" +
                    list(withData) + "); choose one with --layer NAME");
    return all.size() == 1 ? *all.begin() : std::string();
}

Profile detect(const io::ExrFile& file, const ChannelIndex& index) {
    const Imf::Header& header = file.header(0);
    if (header.find(kProfileAttribute) != header.end()) return Profile::Charcoal;
    if (header.find("BlenderMultiChannel") != header.end()) return Profile::Blender;
    for (const std::string& name : index.names()) {
        std::string layer, pass, channel;
        if (splitBlenderName(name, layer, pass, channel) && isBlenderPass(pass)) return Profile::Blender;
    }
    return Profile::Nuke;
}

std::vector<const io::ExrChannel*> findGeneric(const ChannelIndex& index, Role role) {
    GenericNames names = genericNames(role);
    for (const std::string& layer : names.layers)
        if (auto found = index.findLayer(layer, role); !found.empty()) return found;
    for (const std::vector<std::string>& channels : names.channels)
        if (auto found = index.findAll(channels); !found.empty()) return found;
    return {};
}

std::vector<const io::ExrChannel*> findCharcoal(const ChannelIndex& index, Role role) {
    switch (role) {
    case Role::Normal:
        return index.findAll({"N.X", "N.Y", "N.Z"});
    case Role::Uv:
        return index.findAll({"uv.U", "uv.V"});
    case Role::Intensity:
        return index.findAll({"intensity"});
    case Role::Coverage:
        return index.findAll({"A"});
    case Role::Depth:
        return index.findAll({"Z"});
    default:
        return findGeneric(index, role);
    }
}

std::vector<const io::ExrChannel*> findBlender(const ChannelIndex& index, const std::string& layer,
                                               Role role) {
    for (const BlenderPass& pass : blenderPasses()) {
        if (pass.role != role) continue;
        std::vector<std::string> names;
        for (const std::string& channel : pass.channels)
            names.push_back(layer + "." + pass.pass + "." + channel);
        if (auto found = index.findAll(names); !found.empty()) return found;
    }
    return {};
}

std::vector<const io::ExrChannel*> findOverride(const io::ExrFile& file, const ChannelIndex& index,
                                                const ChannelOverride& override) {
    const int components = roleComponents(override.role);
    std::vector<const io::ExrChannel*> found;
    if (override.name.find(',') != std::string::npos) {
        std::vector<std::string> names;
        size_t start = 0;
        for (size_t comma; (comma = override.name.find(',', start)) != std::string::npos; start = comma + 1)
            names.push_back(override.name.substr(start, comma - start));
        names.push_back(override.name.substr(start));
        if (int(names.size()) != components)
            throw Error("--channel " + std::string(roleName(override.role)) + "=" + override.name + ": the " +
                        roleName(override.role) + " role has " + std::to_string(components) +
                        " component(s), expected that many channel names");
        for (const std::string& name : names) {
            const io::ExrChannel* channel = index.find(name);
            if (!channel)
                throw Error("--channel " + std::string(roleName(override.role)) + "=" + override.name +
                            ": input " + quoted(file.path()) + " has no channel '" + name +
                            "'; its channels are " + joined(index.names()));
            found.push_back(channel);
        }
        return found;
    }
    if (components == 1)
        if (const io::ExrChannel* channel = index.find(override.name)) return {channel};
    found = index.findLayer(override.name, override.role);
    if (found.empty())
        throw Error("--channel " + std::string(roleName(override.role)) + "=" + override.name + ": input " +
                    quoted(file.path()) + " has no channel or layer '" + override.name + "' with " +
                    std::to_string(components) + " component(s); its channels are " + joined(index.names()));
    return found;
}

// The channel names a profile looks for, for the missing-role message.
std::string expectedNames(Profile profile, const std::string& layer, Role role) {
    if (profile == Profile::Blender) {
        std::string prefix = (layer.empty() ? std::string("<ViewLayer>") : layer) + ".";
        for (const BlenderPass& pass : blenderPasses())
            if (pass.role == role) return prefix + pass.pass + "." + joined(pass.channels, "/");
        return "--channel " + std::string(roleName(role)) + "=NAME";
    }
    GenericNames names = genericNames(role);
    if (profile == Profile::Charcoal) {
        static const char* charcoal[kRoleCount] = {"N.X/Y/Z", "uv.U/V", "intensity", "A", "R/G/B", "Z", ""};
        if (*charcoal[size_t(role)]) return charcoal[size_t(role)];
    }
    if (!names.layers.empty()) return names.layers.front() + "." + joined(suffixesFor(role).front(), "/");
    return joined(names.channels.front(), "/");
}

} // namespace

const char* roleName(Role role) {
    return kRoles[size_t(role)].name;
}

int roleComponents(Role role) {
    return kRoles[size_t(role)].components;
}

Role parseRole(const std::string& name) {
    std::vector<std::string> names;
    for (size_t i = 0; i < kRoleCount; ++i) {
        if (name == kRoles[i].name) return Role(i);
        names.push_back(kRoles[i].name);
    }
    throw Error("unknown role '" + name + "', expected one of " + joined(names));
}

const char* profileName(Profile profile) {
    switch (profile) {
    case Profile::Auto:
        return "auto";
    case Profile::Blender:
        return "blender";
    case Profile::Nuke:
        return "nuke";
    case Profile::Charcoal:
        return "charcoal";
    }
    return "?";
}

Profile parseProfile(const std::string& name) {
    for (Profile p : {Profile::Auto, Profile::Blender, Profile::Nuke, Profile::Charcoal})
        if (name == profileName(p)) return p;
    throw Error("--profile '" + name + "': expected auto, blender, nuke or charcoal");
}

ChannelOverride parseChannelOverride(const std::string& text) {
    size_t equals = text.find('=');
    if (equals == std::string::npos || equals == 0 || equals + 1 == text.size())
        throw Error("--channel '" + text + "': expected ROLE=NAME, e.g. normal=N or uv=s,t");
    try {
        return {parseRole(text.substr(0, equals)), text.substr(equals + 1)};
    } catch (const Error& e) {
        throw Error("--channel '" + text + "': " + e.what());
    }
}

int ChannelMapping::primaryPart() const {
    for (Role role : {Role::Normal, Role::Uv, Role::Beauty, Role::Intensity, Role::Coverage})
        if (has(role)) return (*this)[role].front()->part;
    return 0;
}

ChannelMapping mapChannels(const io::ExrFile& file, const ProfileRequest& request) {
    ChannelIndex index(file, request.part);
    ChannelMapping mapping;
    mapping.part = index.partIndex;
    mapping.profile = request.profile == Profile::Auto ? detect(file, index) : request.profile;
    if (mapping.profile == Profile::Blender) mapping.layer = chooseBlenderLayer(file, index, request.layer);
    for (size_t i = 0; i < kRoleCount; ++i) {
        Role role = Role(i);
        switch (mapping.profile) {
        case Profile::Blender:
            mapping.roles[i] = findBlender(index, mapping.layer, role);
            break;
        case Profile::Charcoal:
            mapping.roles[i] = findCharcoal(index, role);
            break;
        default:
            mapping.roles[i] = findGeneric(index, role);
            break;
        }
    }
    for (const ChannelOverride& override : request.overrides)
        mapping.roles[size_t(override.role)] = findOverride(file, index, override);
    return mapping;
}

void requireRoles(const io::ExrFile& file, const ChannelMapping& mapping, std::span<const Role> required,
                  const std::string& needs) {
    std::vector<std::string> missing, found;
    for (Role role : required)
        if (!mapping.has(role))
            missing.push_back(
                std::string(roleName(role)) + " (" + expectedNames(mapping.profile, mapping.layer, role) +
                // Coverage also comes from finite depth when there is no alpha.
                (role == Role::Coverage
                     ? ", or finite depth in " + expectedNames(mapping.profile, mapping.layer, Role::Depth)
                     : std::string()) +
                ")");
    if (missing.empty()) return;
    for (size_t i = 0; i < kRoleCount; ++i) {
        if (!mapping.has(Role(i))) continue;
        std::vector<std::string> names;
        for (const io::ExrChannel* channel : mapping.roles[i])
            names.push_back(channel->name);
        found.push_back(std::string(kRoles[i].name) + " (" + joined(names) + ")");
    }
    std::vector<std::string> all; // of the chosen part only: the others were not looked at
    for (const io::ExrChannel& channel : file.channels())
        if (mapping.part < 0 || channel.part == mapping.part) all.push_back(channel.name);
    throw Error("input " + quoted(file.path()) + " lacks " + needs + ": missing " + joined(missing) +
                "; found " + (found.empty() ? std::string("no role") : joined(found)) + " with the " +
                profileName(mapping.profile) + " profile" +
                (mapping.layer.empty() ? std::string() : " (view layer '" + mapping.layer + "')") +
                (mapping.part < 0 ? "; the file's channels are "
                                  : "; the channels of part '" + file.partName(mapping.part) + "' are ") +
                joined(all) + ". Map roles by hand with --channel ROLE=NAME");
}

} // namespace charcoal::exr
