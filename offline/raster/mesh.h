// offline/raster/mesh.h — loading a model file into one indexed triangle mesh ready for the G-buffer raster pass.
//
// loadMesh reads any format assimp reads (OBJ, 3DS, PLY, glTF, FBX, ...), triangulates it, applies the node
// transforms, and merges every mesh of the scene into one. Points and lines are dropped; normals the file
// lacks are generated smooth (creases kept above 80 degrees); identical vertices are joined.
//
// Untrusted files: assimp runs in a child process with a time and a memory limit (isolated_import.h), so
// a file that crashes or hangs the importer becomes an error naming the file, never a crash or a hang of
// the tool; every step of the import is linear in the file's size (scene_import.h, smooth_normals.h).
//
// Texture coordinates. When every triangle mesh of the file has texture coordinates in channel 0 they are
// kept and hasArtistUvs is true. Assimp hands them over in the OpenGL convention (v = 0 at the bottom of the
// picture); we flip them, v' = 1 - v, so v = 0 is the top row of a texture uploaded top-down, as Vulkan
// samples it. Otherwise generateUvs replaces them all, so one model never mixes two parameterisations.
//
// Generated parameterisation (generateUvs): an oblique planar projection of the position relative to the
// bounding sphere, scaled so it does not depend on the model's size:
//     p = (position - boundsCenter) / boundsRadius          (inside the unit ball)
//     u = (p.x - p.z) / sqrt(2)
//     v = (p.x - 2 p.y + p.z) / sqrt(6)
// (u, v) are the picture of the model seen from the (+x, +y, +z) octant along (-1, -1, -1), world +Y up in
// the texture (v grows downwards), so both lie in [-1, 1]. The map is linear, hence continuous: there is no
// seam and no triangle interpolates across the texture. The oblique direction keeps every axis-aligned face
// of boxy models non-degenerate; surfaces nearly parallel to (1, 1, 1) see the grain stretched, which is the
// price of having no seam. The UV feeds a repeating noise texture, so values outside [0, 1] are intended.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace charcoal::raster {

// The raster pass's vertex layout: binding 0, locations 0 (position), 1 (normal), 2 (uv).
struct Vertex {
    glm::vec3 position;
    glm::vec3 normal; // unit length
    glm::vec2 uv;
};
static_assert(sizeof(Vertex) == 32, "Vertex must be tightly packed: the vertex input layout assumes it");

struct Mesh {
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices; // triangle list, counter-clockwise as the file gives it
    bool hasArtistUvs = false;     // true when the uvs come from the file rather than generateUvs
    glm::vec3 boundsCenter{0};     // a sphere containing every vertex
    float boundsRadius = 0;
};

struct BoundingSphere {
    glm::vec3 center{0};
    float radius = 0;
};

// Which model axis points up. Our world is Y-up (as assimp delivers OBJ, 3DS, glTF...); models authored
// Z-up (CAD, some FBX and PLY exports) are turned -90 degrees about X on load.
enum class UpAxis { Y, Z };

// The limits of one import (docs/robustness.md): past them the import is abandoned with an error.
struct ImportLimits {
    std::chrono::milliseconds timeout{10000}; // wall clock, and CPU time in the importer
    uint64_t memoryBytes = 0; // the importer's address space; 0: 2 GiB + 16 bytes per byte of the file
};

// Throws charcoal::Error "cannot read model 'PATH': ..." when the file is missing, a directory, unreadable or
// empty: a message of our own, early (assimp's answer to those is a vague one), for a tool to say before
// anything slower (loadMesh checks it first too).
void checkModelFile(const std::filesystem::path& path);

// Reads the file at `path`. Throws charcoal::Error naming the file when it is missing, unreadable, corrupt
// or of an unsupported format (with assimp's message), holds no triangle, or has a non-finite position;
// and when the importer crashed, did not finish within limits.timeout or ran out of memory.
Mesh loadMesh(const std::filesystem::path& path, UpAxis up = UpAxis::Y, const ImportLimits& limits = {});

// Overwrites every vertex's uv with the generated parameterisation above (boundsCenter and boundsRadius must
// be set) and clears hasArtistUvs.
void generateUvs(Mesh& mesh);

// A sphere containing every point: the smaller of Ritter's sphere and the box-centred one, its radius the
// largest distance from the chosen centre measured in double and enlarged by a relative 1e-6, so containment
// survives float rounding in whoever checks it. Returns a zero sphere for no points.
BoundingSphere boundingSphere(std::span<const Vertex> vertices);

} // namespace charcoal::raster
