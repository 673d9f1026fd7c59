#include "offline/raster/mesh.h"

#include "charcoal/error.h"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <system_error>

#include <glm/gtc/matrix_inverse.hpp>

namespace charcoal::raster {
namespace {

std::string quoted(const std::filesystem::path& path) {
    return "'" + path.string() + "'";
}

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
    throw Error("cannot read model " + quoted(path) + ": " + what);
}

// Fails early with a message of our own: assimp's answer to a missing or empty file is a vague one.
void checkReadable(const std::filesystem::path& path) {
    std::error_code error;
    const auto status = std::filesystem::status(path, error);
    if (status.type() == std::filesystem::file_type::not_found) fail(path, "no such file");
    if (error) fail(path, error.message());
    if (std::filesystem::is_directory(status)) fail(path, "it is a directory, expected a model file");
    std::ifstream probe(path, std::ios::binary);
    if (!probe) fail(path, "the file cannot be opened (permission denied?)");
    if (std::filesystem::file_size(path, error) == 0 && !error) fail(path, "the file is empty");
}

std::string assimpMessage(const Assimp::Importer& importer) {
    const std::string message = importer.GetErrorString();
    return message.empty() ? "no further detail" : message;
}

void checkFinitePositions(const std::filesystem::path& path, const aiScene& scene) {
    for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
        const aiMesh& mesh = *scene.mMeshes[m];
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
            const aiVector3D& p = mesh.mVertices[v];
            if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) continue;
            fail(path, "vertex " + std::to_string(v) + " of mesh " + std::to_string(m) + " ('" +
                           mesh.mName.C_Str() + "') has a non-finite position, expected finite coordinates");
        }
    }
}

const aiScene* importScene(Assimp::Importer& importer, const std::filesystem::path& path) {
    // Points and lines are dropped: an OBJ with vertices and no faces would otherwise arrive as a huge point
    // cloud, which a triangle rasterizer cannot draw.
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    // A file holding only a skeleton must report "no triangles", not render assimp's stand-in bone mesh.
    importer.SetPropertyBool(AI_CONFIG_IMPORT_NO_SKELETON_MESHES, true);
    // Collapsed triangles are removed (they have no normal), but tiny well-formed ones are kept: the area
    // check would delete whole small-scale models.
    importer.SetPropertyBool(AI_CONFIG_PP_FD_REMOVE, true);
    importer.SetPropertyBool(AI_CONFIG_PP_FD_CHECKAREA, false);
    // Smooth across gentle curvature, keep the creases of boxy models.
    importer.SetPropertyFloat(AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE, 80.0f);
    // Attributes we never use would otherwise keep identical vertices apart.
    importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_COLORS |
                                                            aiComponent_TANGENTS_AND_BITANGENTS |
                                                            aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
                                                            aiComponent_LIGHTS | aiComponent_CAMERAS);
    // Reading and post-processing are separate so the message can tell a file assimp cannot parse from one
    // it parsed but that holds nothing a triangle rasterizer can draw.
    const aiScene* scene = nullptr;
    try {
        scene = importer.ReadFile(path.string(), 0);
    } catch (const std::exception& exception) {
        fail(path, std::string("assimp failed: ") + exception.what());
    }
    if (!scene) fail(path, "corrupt or unsupported file (assimp: " + assimpMessage(importer) + ")");
    // Checked before post-processing, which would silently delete a mesh with NaN positions.
    checkFinitePositions(path, *scene);
    const unsigned flags = aiProcess_ValidateDataStructure | aiProcess_Triangulate | aiProcess_SortByPType |
                           aiProcess_FindDegenerates | aiProcess_FindInvalidData | aiProcess_RemoveComponent |
                           aiProcess_GenSmoothNormals | aiProcess_JoinIdenticalVertices;
    try {
        scene = importer.ApplyPostProcessing(flags);
    } catch (const std::exception& exception) {
        fail(path, std::string("assimp failed: ") + exception.what());
    }
    if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->mRootNode)
        fail(path, "the file holds no usable triangles, expected a triangle mesh (assimp: " +
                       assimpMessage(importer) + ")");
    return scene;
}

bool everyMeshHasUvs(const aiScene& scene) {
    bool any = false;
    for (unsigned i = 0; i < scene.mNumMeshes; ++i) {
        const aiMesh& mesh = *scene.mMeshes[i];
        if (!(mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
        if (!mesh.HasTextureCoords(0)) return false;
        any = true;
    }
    return any;
}

glm::mat4 toGlm(const aiMatrix4x4& m) {
    // aiMatrix4x4 is row-major (a1..a4 is the first row); glm is column-major.
    return glm::mat4(m.a1, m.b1, m.c1, m.d1, m.a2, m.b2, m.c2, m.d2, m.a3, m.b3, m.c3, m.d3, m.a4, m.b4, m.c4,
                     m.d4);
}

// Appends one instance of an aiMesh, transformed, keeping only the vertices its triangles use.
void appendMesh(const std::filesystem::path& path, const aiMesh& source, const glm::mat4& transform,
                bool keepUvs, Mesh& mesh) {
    constexpr uint32_t unused = std::numeric_limits<uint32_t>::max();
    std::vector<uint32_t> remap(source.mNumVertices, unused);
    const glm::mat3 normalMatrix = glm::inverseTranspose(glm::mat3(transform));
    // A mirroring transform turns counter-clockwise triangles clockwise; swapping two corners restores it.
    const bool mirrored = glm::determinant(glm::mat3(transform)) < 0;
    for (unsigned f = 0; f < source.mNumFaces; ++f) {
        const aiFace& face = source.mFaces[f];
        if (face.mNumIndices != 3) continue;
        uint32_t corners[3];
        for (unsigned c = 0; c < 3; ++c) {
            const unsigned index = face.mIndices[c];
            if (remap[index] == unused) {
                if (mesh.vertices.size() >= unused) fail(path, "more than 2^32 - 1 vertices");
                const aiVector3D& p = source.mVertices[index];
                Vertex vertex{};
                vertex.position = glm::vec3(transform * glm::vec4(p.x, p.y, p.z, 1.0f));
                if (!std::isfinite(vertex.position.x) || !std::isfinite(vertex.position.y) ||
                    !std::isfinite(vertex.position.z))
                    fail(path,
                         "a vertex of mesh '" + std::string(source.mName.C_Str()) +
                             "' leaves float range under its node transform, expected finite coordinates");
                if (source.HasNormals()) {
                    const aiVector3D& n = source.mNormals[index];
                    vertex.normal = normalMatrix * glm::vec3(n.x, n.y, n.z);
                }
                if (keepUvs) {
                    const aiVector3D& t = source.mTextureCoords[0][index];
                    vertex.uv = glm::vec2(t.x, 1.0f - t.y); // OpenGL's bottom-up v to Vulkan's top-down
                }
                remap[index] = static_cast<uint32_t>(mesh.vertices.size());
                mesh.vertices.push_back(vertex);
            }
            corners[c] = remap[index];
        }
        if (mirrored) std::swap(corners[1], corners[2]);
        mesh.indices.insert(mesh.indices.end(), corners, corners + 3);
    }
}

void appendNode(const std::filesystem::path& path, const aiScene& scene, const aiNode& node,
                const glm::mat4& parent, bool keepUvs, Mesh& mesh) {
    const glm::mat4 transform = parent * toGlm(node.mTransformation);
    for (unsigned i = 0; i < node.mNumMeshes; ++i)
        appendMesh(path, *scene.mMeshes[node.mMeshes[i]], transform, keepUvs, mesh);
    for (unsigned i = 0; i < node.mNumChildren; ++i)
        appendNode(path, scene, *node.mChildren[i], transform, keepUvs, mesh);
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

Mesh loadMesh(const std::filesystem::path& path, UpAxis up) {
    checkReadable(path);
    // (x, y, z) -> (x, z, -y): Z-up becomes Y-up, handedness kept, applied as the root node's parent.
    const glm::mat4 root = up == UpAxis::Z ? glm::mat4(glm::vec4(1, 0, 0, 0), glm::vec4(0, 0, -1, 0),
                                                       glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, 0, 1))
                                           : glm::mat4(1.0f);
    Assimp::Importer importer;
    const aiScene* scene = importScene(importer, path);

    Mesh mesh;
    mesh.hasArtistUvs = everyMeshHasUvs(*scene);
    appendNode(path, *scene, *scene->mRootNode, root, mesh.hasArtistUvs, mesh);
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
