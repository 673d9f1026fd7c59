#include "offline/exr/channel_profiles.h"

#include "charcoal/error.h"
#include "offline/io/quoted.h"

namespace charcoal::exr {
namespace {

using io::quoted;

std::string withLayer(const std::string& name, const std::string& layer) {
    const std::string placeholder = "<layer>";
    size_t at = name.find(placeholder);
    return at == std::string::npos ? name : name.substr(0, at) + layer + name.substr(at + placeholder.size());
}

// The first of the row's names complete in the file, layers before channel lists.
std::vector<const io::ExrChannel*> findRole(const ChannelIndex& index, const RoleNames& names, Role role,
                                            const std::string& layer) {
    for (const std::string& name : names.layers)
        if (auto found = index.findLayer(withLayer(name, layer), role); !found.empty()) return found;
    for (const std::vector<std::string>& channels : names.channels) {
        std::vector<std::string> resolved;
        for (const std::string& name : channels)
            resolved.push_back(withLayer(name, layer));
        if (auto found = index.findAll(resolved); !found.empty()) return found;
    }
    return {};
}

bool empty(const RoleNames& names) {
    return names.layers.empty() && names.channels.empty();
}

// The names the row (or its fallback) lists for the role.
const RoleNames* namesFor(std::span<const ProfileSpec> table, const ProfileSpec& profile, Role role) {
    if (!empty(profile.roles[size_t(role)])) return &profile.roles[size_t(role)];
    if (profile.fallback.empty()) return nullptr;
    const RoleNames& fallback = findProfile(table, profile.fallback).roles[size_t(role)];
    return empty(fallback) ? nullptr : &fallback;
}

std::vector<const io::ExrChannel*> findOverride(const io::ExrFile& file, const ChannelIndex& index,
                                                const ChannelOverride& override) {
    const int components = roleComponents(override.role);
    const std::string flag = "--channel " + std::string(roleName(override.role)) + "=" + override.name;
    std::vector<const io::ExrChannel*> found;
    if (override.name.find(',') != std::string::npos) {
        std::vector<std::string> names;
        size_t start = 0;
        for (size_t comma; (comma = override.name.find(',', start)) != std::string::npos; start = comma + 1)
            names.push_back(override.name.substr(start, comma - start));
        names.push_back(override.name.substr(start));
        if (int(names.size()) != components)
            throw Error(flag + ": the " + roleName(override.role) + " role has " +
                        std::to_string(components) + " component(s), expected that many channel names");
        for (const std::string& name : names) {
            const io::ExrChannel* channel = index.find(name);
            if (!channel)
                throw Error(flag + ": input " + quoted(file.path()) + " has no channel '" + name +
                            "'; its channels are " + joined(index.names()));
            found.push_back(channel);
        }
        return found;
    }
    if (components == 1)
        if (const io::ExrChannel* channel = index.find(override.name)) return {channel};
    found = index.findLayer(override.name, override.role);
    if (found.empty())
        throw Error(flag + ": input " + quoted(file.path()) + " has no channel or layer '" + override.name +
                    "' with " + std::to_string(components) + " component(s); its channels are " +
                    joined(index.names()));
    return found;
}

// "N.X/Y/Z" for {N.X, N.Y, N.Z}: what the channels share up to their last dot, then each one's rest.
std::string compactNames(const std::vector<std::string>& names) {
    size_t dot = names.front().rfind('.');
    std::string prefix = dot == std::string::npos ? std::string() : names.front().substr(0, dot + 1);
    std::vector<std::string> rests;
    for (const std::string& name : names) {
        if (name.compare(0, prefix.size(), prefix) != 0) return joined(names, "/");
        rests.push_back(name.substr(prefix.size()));
    }
    return prefix + joined(rests, "/");
}

// The channel names a profile looks for first, for the missing-role message.
std::string expectedNames(const ChannelMapping& mapping, Role role, std::span<const ProfileSpec> table) {
    const RoleNames* names = namesFor(table, *mapping.profile, role);
    if (!names) return "--channel " + std::string(roleName(role)) + "=NAME";
    const std::string layer = mapping.layer.empty() ? std::string("<ViewLayer>") : mapping.layer;
    if (!names->layers.empty())
        return withLayer(names->layers.front(), layer) + "." + joined(roleSuffixes(role).front(), "/");
    std::vector<std::string> first;
    for (const std::string& name : names->channels.front())
        first.push_back(withLayer(name, layer));
    return compactNames(first);
}

} // namespace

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

ChannelMapping mapChannels(const io::ExrFile& file, const ProfileRequest& request,
                           std::span<const ProfileSpec> table) {
    ChannelIndex index(file, request.part);
    ChannelMapping mapping;
    mapping.table = table;
    mapping.part = index.partIndex();
    if (request.profile == "auto") {
        for (const ProfileSpec& spec : table)
            if (spec.claims && spec.claims(index)) {
                mapping.profile = &spec;
                break;
            }
        if (!mapping.profile)
            throw Error("input " + quoted(file.path()) + " follows none of the profiles " +
                        profileChoices(table) + ": choose one with --profile NAME");
    } else {
        mapping.profile = &findProfile(table, request.profile);
    }
    if (mapping.profile->chooseLayer) mapping.layer = mapping.profile->chooseLayer(index, request.layer);
    for (size_t i = 0; i < kRoleCount; ++i)
        if (const RoleNames* names = namesFor(table, *mapping.profile, Role(i)))
            mapping.roles[i] = findRole(index, *names, Role(i), mapping.layer);
    for (const ChannelOverride& override : request.overrides)
        mapping.roles[size_t(override.role)] = override.name == kNoChannels
                                                   ? std::vector<const io::ExrChannel*>{}
                                                   : findOverride(file, index, override);
    return mapping;
}

namespace {

// A Blender user is told where Blender enables the passes: the names alone do not say it.
std::string blenderHint(const ProfileSpec& profile) {
    if (profile.name != std::string("blender")) return {};
    return "; in Blender: View Layer Properties > Passes > Data > Normal, UV (Cycles only) and Z, Render "
           "Properties > Film > Transparent (the coverage), or the Charcoal add-on's Enable Charcoal Passes "
           "(docs/blender.md)";
}

} // namespace

void requireRoles(const io::ExrFile& file, const ChannelMapping& mapping, std::span<const Role> required,
                  const std::string& needs) {
    std::span<const ProfileSpec> table = mapping.table;
    std::vector<std::string> missing, found;
    for (Role role : required)
        if (!mapping.has(role))
            missing.push_back(
                std::string(roleName(role)) + " (" + expectedNames(mapping, role, table) +
                // Coverage also comes from finite depth when there is no alpha.
                (role == Role::Coverage ? ", or finite depth in " + expectedNames(mapping, Role::Depth, table)
                                        : std::string()) +
                // The grain's anchor may also be a position, or depth to reconstruct one.
                (role == Role::Uv ? ", or a position in " + expectedNames(mapping, Role::Position, table) +
                                        ", or depth in " + expectedNames(mapping, Role::Depth, table)
                                  : std::string()) +
                ")");
    if (missing.empty()) return;
    for (size_t i = 0; i < kRoleCount; ++i) {
        if (!mapping.has(Role(i))) continue;
        std::vector<std::string> names;
        for (const io::ExrChannel* channel : mapping.roles[i])
            names.push_back(channel->name);
        found.push_back(std::string(roleName(Role(i))) + " (" + joined(names) + ")");
    }
    std::vector<std::string> all; // of the chosen part only: the others were not looked at
    for (const io::ExrChannel& channel : file.channels())
        if (mapping.part < 0 || channel.part == mapping.part) all.push_back(channel.name);
    throw Error("input " + quoted(file.path()) + " lacks " + needs + ": missing " + joined(missing) +
                "; found " + (found.empty() ? std::string("no role") : joined(found)) + " with the " +
                mapping.profile->name + " profile" +
                (mapping.layer.empty() ? std::string() : " (view layer '" + mapping.layer + "')") +
                (mapping.part < 0 ? "; the file's channels are "
                                  : "; the channels of part '" + file.partName(mapping.part) + "' are ") +
                joined(all) + ". Map roles by hand with --channel ROLE=NAME" + blenderHint(*mapping.profile));
}

} // namespace charcoal::exr
