// offline/raster/scene_import.h — the part of loading a model that runs assimp: reading the file and turning
// the scene into one indexed triangle mesh. It trusts assimp with the file, so loadMesh runs it in a child
// process (isolated_import.h); nothing here may be called in the tool's own process on untrusted input.
//
// Post-processing uses only assimp steps that are linear in the size of the scene (validation,
// triangulation, sorting by primitive type, removing degenerate faces, invalid data and unused components).
// Normals and the joining of identical vertices are ours (smooth_normals.h and a hash of the vertex):
// assimp's versions search neighbours per vertex, which is quadratic where many corners coincide.
#pragma once

#include "offline/raster/mesh.h"

#include <filesystem>

namespace charcoal::raster {

// Smooth across gentle curvature, keep the creases of boxy models.
inline constexpr float kSmoothingAngleDegrees = 80.0f;

// The mesh of the file: node transforms and `up` applied, normals from the file or generated (not yet
// repaired: zero where a triangle is degenerate), uvs flipped to Vulkan's top-down convention, identical
// vertices joined. hasArtistUvs is set; bounds are not. Throws charcoal::Error naming the file.
Mesh importScene(const std::filesystem::path& path, UpAxis up);

} // namespace charcoal::raster
