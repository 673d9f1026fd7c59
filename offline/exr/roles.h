// offline/exr/roles.h — the G-buffer roles an EXR file's channels can play (docs/gbuffer.md, "EXR files").
//
//   normal (3: x y z)  uv (2: u v)  intensity (1)  coverage (1: alpha)  beauty (3: r g b)  depth (1)
//   albedo (3: r g b, the diffuse colour; only used by --intensity lighting)
//   position (3: x y z, the surface's position: anchors the grain when there is no UV)
//   id (1: an object or material ID, or a Cryptomatte rank-0 hash: the lines between objects and the
//   figure and ground, offline/exr/figure_ground.h)
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace charcoal::exr {

enum class Role { Normal, Uv, Intensity, Coverage, Beauty, Depth, Albedo, Position, ObjectId };
inline constexpr size_t kRoleCount = 9;

const char* roleName(Role role);
int roleComponents(Role role);
// Throws charcoal::Error listing the role names when `name` is none of them.
Role parseRole(const std::string& name);

// The component suffixes a layer's channels may carry for the role, most usual first: {X,Y,Z}, {R,G,B},
// {red,green,blue}... for a normal; {U,V}, {s,t}... for a UV; {Z}, {R}, {A}... for one component.
const std::vector<std::vector<std::string>>& roleSuffixes(Role role);

// "a, b, c": the separator between items, nothing around them.
std::string joined(const std::vector<std::string>& items, const std::string& separator = ", ");
// 'name', quoted as the error messages quote names and paths.
std::string quotedName(const std::string& name);

} // namespace charcoal::exr
