#include "offline/raster/scene_import.h"

#include "charcoal/error.h"
#include "offline/raster/smooth_normals.h"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <new>
#include <string>
#include <unordered_map>

#include <glm/gtc/matrix_inverse.hpp>

namespace charcoal::raster {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
    throw Error("cannot read model '" + path.string() + "': " + what);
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

const aiScene* readScene(Assimp::Importer& importer, const std::filesystem::path& path) {
    // Points and lines are dropped: an OBJ with vertices and no faces would otherwise arrive as a huge point
    // cloud, which a triangle rasterizer cannot draw.
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    // A file holding only a skeleton must report "no triangles", not render assimp's stand-in bone mesh.
    importer.SetPropertyBool(AI_CONFIG_IMPORT_NO_SKELETON_MESHES, true);
    // Collapsed triangles are removed (they have no normal), but tiny well-formed ones are kept: the area
    // check would delete whole small-scale models.
    importer.SetPropertyBool(AI_CONFIG_PP_FD_REMOVE, true);
    importer.SetPropertyBool(AI_CONFIG_PP_FD_CHECKAREA, false);
    // Attributes we never use are dropped early, so no step spends time on them.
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
    // assimp catches the bad_alloc of a count it believed (a PLY's 2^32 - 1 vertices): said as what it is,
    // the importer's memory limit reached, not as a corrupt file.
    if (!scene && assimpMessage(importer).find("bad_alloc") != std::string::npos) throw std::bad_alloc();
    if (!scene) fail(path, "corrupt or unsupported file (assimp: " + assimpMessage(importer) + ")");
    // Checked before post-processing, which would silently delete a mesh with NaN positions.
    checkFinitePositions(path, *scene);
    // Every step here is linear in the scene's size (see the header): no GenSmoothNormals, no
    // JoinIdenticalVertices.
    const unsigned flags = aiProcess_ValidateDataStructure | aiProcess_Triangulate | aiProcess_SortByPType |
                           aiProcess_FindDegenerates | aiProcess_FindInvalidData | aiProcess_RemoveComponent;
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

// Vertices are joined when all 32 bytes agree: exact, so one hash lookup per corner.
struct VertexHash {
    size_t operator()(const Vertex& v) const {
        uint64_t words[4];
        std::memcpy(words, &v, sizeof words);
        uint64_t h = 0x9e3779b97f4a7c15ull;
        for (uint64_t w : words) {
            h ^= w + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
            h = (h ^ (h >> 31)) * 0xbf58476d1ce4e5b9ull;
        }
        return size_t(h ^ (h >> 29));
    }
};
struct VertexEqual {
    bool operator()(const Vertex& a, const Vertex& b) const { return std::memcmp(&a, &b, sizeof a) == 0; }
};

// The triangles of an aiMesh, as indices into its vertices (faces of other sizes are skipped).
std::vector<uint32_t> triangleCorners(const aiMesh& source) {
    std::vector<uint32_t> corners;
    corners.reserve(size_t(source.mNumFaces) * 3);
    for (unsigned f = 0; f < source.mNumFaces; ++f) {
        const aiFace& face = source.mFaces[f];
        if (face.mNumIndices == 3) corners.insert(corners.end(), face.mIndices, face.mIndices + 3);
    }
    return corners;
}

// Appends one instance of an aiMesh, transformed, joining identical vertices.
void appendMesh(const std::filesystem::path& path, const aiMesh& source, const glm::mat4& transform,
                bool keepUvs, Mesh& mesh) {
    const std::vector<uint32_t> corners = triangleCorners(source);
    if (corners.size() > std::numeric_limits<uint32_t>::max())
        fail(path, "more than 2^32 - 1 triangle corners");
    const std::span<const glm::vec3> positions(reinterpret_cast<const glm::vec3*>(source.mVertices),
                                               source.mNumVertices);
    static_assert(sizeof(aiVector3D) == sizeof(glm::vec3));
    std::vector<glm::vec3> generated;
    if (!source.HasNormals()) generated = smoothCornerNormals(positions, corners, kSmoothingAngleDegrees);

    const glm::mat3 normalMatrix = glm::inverseTranspose(glm::mat3(transform));
    // A mirroring transform turns counter-clockwise triangles clockwise; swapping two corners restores it.
    const bool mirrored = glm::determinant(glm::mat3(transform)) < 0;
    std::unordered_map<Vertex, uint32_t, VertexHash, VertexEqual> joined;
    for (size_t c = 0; c < corners.size(); ++c) {
        const unsigned index = corners[c];
        const aiVector3D& p = source.mVertices[index];
        Vertex vertex{};
        vertex.position = glm::vec3(transform * glm::vec4(p.x, p.y, p.z, 1.0f));
        if (!std::isfinite(vertex.position.x) || !std::isfinite(vertex.position.y) ||
            !std::isfinite(vertex.position.z))
            fail(path, "a vertex of mesh '" + std::string(source.mName.C_Str()) +
                           "' leaves float range under its node transform, expected finite coordinates");
        const glm::vec3 normal =
            source.HasNormals()
                ? glm::vec3(source.mNormals[index].x, source.mNormals[index].y, source.mNormals[index].z)
                : generated[c];
        vertex.normal = normalMatrix * normal;
        if (keepUvs) {
            const aiVector3D& t = source.mTextureCoords[0][index];
            vertex.uv = glm::vec2(t.x, 1.0f - t.y); // OpenGL's bottom-up v to Vulkan's top-down
        }
        const auto [where, added] = joined.try_emplace(vertex, uint32_t(mesh.vertices.size()));
        if (added) {
            if (mesh.vertices.size() >= std::numeric_limits<uint32_t>::max())
                fail(path, "more than 2^32 - 1 vertices");
            mesh.vertices.push_back(vertex);
        }
        mesh.indices.push_back(where->second);
        if (mirrored && c % 3 == 2)
            std::swap(mesh.indices[mesh.indices.size() - 1], mesh.indices[mesh.indices.size() - 2]);
    }
}

void appendNode(const std::filesystem::path& path, const aiScene& scene, const aiNode& node,
                const glm::mat4& parent, bool keepUvs, Mesh& mesh, int depth) {
    // A crafted file can nest nodes arbitrarily deep; the recursion must not exhaust the stack.
    if (depth > 1024) fail(path, "the scene's node hierarchy is deeper than 1024 levels");
    const glm::mat4 transform = parent * toGlm(node.mTransformation);
    for (unsigned i = 0; i < node.mNumMeshes; ++i)
        appendMesh(path, *scene.mMeshes[node.mMeshes[i]], transform, keepUvs, mesh);
    for (unsigned i = 0; i < node.mNumChildren; ++i)
        appendNode(path, scene, *node.mChildren[i], transform, keepUvs, mesh, depth + 1);
}

} // namespace

Mesh importScene(const std::filesystem::path& path, UpAxis up) {
    // (x, y, z) -> (x, z, -y): Z-up becomes Y-up, handedness kept, applied as the root node's parent.
    const glm::mat4 root = up == UpAxis::Z ? glm::mat4(glm::vec4(1, 0, 0, 0), glm::vec4(0, 0, -1, 0),
                                                       glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, 0, 1))
                                           : glm::mat4(1.0f);
    Assimp::Importer importer;
    const aiScene* scene = readScene(importer, path);
    Mesh mesh;
    mesh.hasArtistUvs = everyMeshHasUvs(*scene);
    appendNode(path, *scene, *scene->mRootNode, root, mesh.hasArtistUvs, mesh, 0);
    return mesh;
}

} // namespace charcoal::raster
