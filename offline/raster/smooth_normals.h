// offline/raster/smooth_normals.h — vertex normals for meshes that come without them, in time linear in the
// number of triangles whatever the file holds.
//
// What assimp's aiProcess_GenSmoothNormals computes, without its quadratic cost: every corner of a triangle
// gets the normalized sum of the unit face normals of the corners at the same position whose normal lies
// within `maxAngleDegrees` of its own (creases sharper than that stay sharp). Assimp finds those corners with
// a spatial sort per vertex, so N corners at one point (an OBJ repeating one face 100,000 times, a fan
// around a pole) cost N^2 comparisons: over 60 s for 100,000 faces. Here corners are grouped by exact
// position once, and within a group by distinct face direction; the crease test compares directions, not
// corners, and a group with more than kMaxCreaseDirections distinct directions is smoothed without the
// crease test, which bounds the work at kMaxCreaseDirections comparisons per corner.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace charcoal::raster {

inline constexpr size_t kMaxCreaseDirections = 256;

// `corners` holds three indices into `positions` per triangle. Returns one normal per corner: unit length,
// or zero where every contributing triangle is degenerate (the caller repairs those).
std::vector<glm::vec3> smoothCornerNormals(std::span<const glm::vec3> positions,
                                           std::span<const uint32_t> corners, float maxAngleDegrees);

} // namespace charcoal::raster
