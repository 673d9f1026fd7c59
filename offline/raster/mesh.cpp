#include "offline/raster/mesh.h"

#include "charcoal/error.h"
#include "offline/io/quoted.h"
#include "offline/io/regular_file.h"
#include "offline/raster/isolated_import.h"
#include "offline/raster/scene_import.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <system_error>

namespace charcoal::raster {
namespace {

using io::quoted;

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
    throw Error("cannot read model " + quoted(path) + ": " + what);
}

// Normals the file got wrong (zero, NaN, or lost to a singular transform) fall back to the area-weighted
// normal of the triangles around the vertex, then to +Z, so the raster pass can rely on unit normals.
void repairNormals(Mesh& mesh) {
    std::vector<glm::vec3> faceSum(mesh.vertices.size(), glm::vec3(0));
    for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        const uint32_t a = mesh.indices[i], b = mesh.indices[i + 1], c = mesh.indices[i + 2];
        const glm::vec3 weighted = glm::cross(mesh.vertices[b].position - mesh.vertices[a].position,
                                              mesh.vertices[c].position - mesh.vertices[a].position);
        if (!std::isfinite(glm::dot(weighted, weighted))) continue;
        faceSum[a] += weighted;
        faceSum[b] += weighted;
        faceSum[c] += weighted;
    }
    auto usable = [](glm::vec3 n) {
        const float lengthSquared = glm::dot(n, n);
        return std::isfinite(lengthSquared) && lengthSquared > 1e-30f;
    };
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        glm::vec3& normal = mesh.vertices[i].normal;
        if (usable(normal))
            normal = glm::normalize(normal);
        else if (usable(faceSum[i]))
            normal = glm::normalize(faceSum[i]);
        else
            normal = glm::vec3(0, 0, 1);
    }
}

double distance(const glm::dvec3& a, const glm::vec3& b) {
    return glm::length(a - glm::dvec3(b));
}

double farthestDistance(std::span<const Vertex> vertices, const glm::dvec3& center) {
    double radius = 0;
    for (const Vertex& vertex : vertices)
        radius = std::max(radius, distance(center, vertex.position));
    return radius;
}

// Ritter's approximation: start from a far pair, grow the sphere to swallow every point outside it.
glm::dvec3 ritterCenter(std::span<const Vertex> vertices) {
    auto farthestFrom = [&](const glm::dvec3& from) {
        glm::dvec3 best = vertices[0].position;
        double bestDistance = -1;
        for (const Vertex& vertex : vertices) {
            const double d = distance(from, vertex.position);
            if (d > bestDistance) bestDistance = d, best = vertex.position;
        }
        return best;
    };
    const glm::dvec3 a = farthestFrom(vertices[0].position);
    const glm::dvec3 b = farthestFrom(a);
    glm::dvec3 center = (a + b) * 0.5;
    double radius = glm::length(b - a) * 0.5;
    for (const Vertex& vertex : vertices) {
        const double d = distance(center, vertex.position);
        if (d <= radius) continue;
        const double grown = (radius + d) * 0.5;
        center += (glm::dvec3(vertex.position) - center) * ((d - grown) / d);
        radius = grown;
    }
    return center;
}

} // namespace

void checkModelFile(const std::filesystem::path& path) {
    io::requireRegularFile(path, "model " + quoted(path), "a model file");
    std::error_code error;
    std::ifstream probe(path, std::ios::binary);
    if (!probe) fail(path, "the file cannot be opened (permission denied?)");
    if (std::filesystem::file_size(path, error) == 0 && !error) fail(path, "the file is empty");
}

BoundingSphere boundingSphere(std::span<const Vertex> vertices) {
    if (vertices.empty()) return {};
    glm::dvec3 low(vertices[0].position), high(vertices[0].position);
    for (const Vertex& vertex : vertices) {
        low = glm::min(low, glm::dvec3(vertex.position));
        high = glm::max(high, glm::dvec3(vertex.position));
    }
    const glm::dvec3 candidates[] = {ritterCenter(vertices), (low + high) * 0.5};
    BoundingSphere best{glm::vec3(0), std::numeric_limits<float>::infinity()};
    for (const glm::dvec3& candidate : candidates) {
        // The centre is rounded to float first so the radius is measured from the centre callers will see;
        // the relative margin absorbs the rounding of whoever measures distances again in float.
        const glm::vec3 center(candidate);
        const float radius = static_cast<float>(farthestDistance(vertices, center) * (1.0 + 1e-6));
        if (radius < best.radius) best = {center, radius};
    }
    return best;
}

void generateUvs(Mesh& mesh) {
    const float scale = mesh.boundsRadius > 0 ? 1.0f / mesh.boundsRadius : 1.0f;
    const glm::vec3 uAxis = glm::vec3(1, 0, -1) / std::sqrt(2.0f);
    const glm::vec3 vAxis = glm::vec3(1, -2, 1) / std::sqrt(6.0f);
    for (Vertex& vertex : mesh.vertices) {
        const glm::vec3 p = (vertex.position - mesh.boundsCenter) * scale;
        vertex.uv = glm::vec2(glm::dot(p, uAxis), glm::dot(p, vAxis));
    }
    mesh.hasArtistUvs = false;
}

Mesh loadMesh(const std::filesystem::path& path, UpAxis up, const ImportLimits& limits) {
    checkModelFile(path);
    Mesh mesh = importIsolated(
        path, [&] { return importScene(path, up); }, limits);
    if (mesh.indices.empty()) fail(path, "the file holds no triangles, expected a triangle mesh");

    repairNormals(mesh);
    const BoundingSphere bounds = boundingSphere(mesh.vertices);
    if (!std::isfinite(bounds.radius)) fail(path, "the model is too large to measure in float coordinates");
    if (!(bounds.radius > 0)) fail(path, "all vertices coincide, expected a model with extent");
    mesh.boundsCenter = bounds.center;
    mesh.boundsRadius = bounds.radius;
    if (!mesh.hasArtistUvs) generateUvs(mesh);
    return mesh;
}

} // namespace charcoal::raster
