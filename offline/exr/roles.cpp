#include "offline/exr/roles.h"

#include "charcoal/error.h"

namespace charcoal::exr {
namespace {

struct RoleInfo {
    const char* name;
    int components;
};

constexpr RoleInfo kRoles[kRoleCount] = {
    {"normal", 3}, {"uv", 2},     {"intensity", 1}, {"coverage", 1}, {"beauty", 3},
    {"depth", 1},  {"albedo", 3}, {"position", 3},  {"id", 1},
};

using Suffixes = std::vector<std::vector<std::string>>;

const Suffixes kVectorSuffixes = {
    {"X", "Y", "Z"}, {"x", "y", "z"}, {"R", "G", "B"}, {"r", "g", "b"}, {"red", "green", "blue"}};
const Suffixes kColorSuffixes = {{"R", "G", "B"}, {"r", "g", "b"}, {"red", "green", "blue"}};
const Suffixes kUvSuffixes = {{"U", "V"}, {"u", "v"}, {"X", "Y"},       {"x", "y"},
                              {"R", "G"}, {"r", "g"}, {"red", "green"}, {"s", "t"}};
const Suffixes kScalarSuffixes = {{"Z"}, {"z"}, {"X"}, {"x"}, {"R"}, {"r"}, {"A"}, {"a"}, {"Y"}};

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

const std::vector<std::vector<std::string>>& roleSuffixes(Role role) {
    switch (role) {
    case Role::Normal:
    case Role::Position:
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

std::string joined(const std::vector<std::string>& items, const std::string& separator) {
    std::string out;
    for (const std::string& item : items)
        out += (out.empty() ? "" : separator) + item;
    return out;
}

// Built by appending: GCC 12 warns falsely (-Wrestrict) about "'" + string.
std::string quotedName(const std::string& name) {
    std::string out = "'";
    out += name;
    out += "'";
    return out;
}

} // namespace charcoal::exr
