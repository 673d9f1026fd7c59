#include "offline/raster/mesh.h"

#include "charcoal/error.h"
#include "error_message.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include <unistd.h>

namespace charcoal::raster {
namespace {

const std::filesystem::path modelDirectory = "/usr/share/glmark2/models";

class MeshTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        directory = std::filesystem::temp_directory_path() /
                    ("charcoal-mesh-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
        std::filesystem::remove_all(directory);
        std::filesystem::create_directories(directory);
    }
    void TearDown() override {
        std::error_code ignored;
        std::filesystem::remove_all(directory, ignored);
    }

    std::filesystem::path writeFile(const std::string& name, const std::string& contents) const {
        const std::filesystem::path path = directory / name;
        std::ofstream(path, std::ios::binary) << contents;
        return path;
    }

    static Mesh loadModel(const std::string& name) {
        const std::filesystem::path path = modelDirectory / name;
        if (!std::filesystem::exists(path)) return {};
        return loadMesh(path);
    }

    std::filesystem::path directory;
};

// Runs `load` and returns the charcoal::Error message, failing the test if nothing was thrown.
glm::vec3 faceNormal(const Mesh& mesh, size_t firstIndex) {
    const glm::vec3 a = mesh.vertices[mesh.indices[firstIndex]].position;
    const glm::vec3 b = mesh.vertices[mesh.indices[firstIndex + 1]].position;
    const glm::vec3 c = mesh.vertices[mesh.indices[firstIndex + 2]].position;
    return glm::cross(b - a, c - a);
}

void expectWellFormed(const Mesh& mesh) {
    ASSERT_FALSE(mesh.vertices.empty());
    ASSERT_EQ(mesh.indices.size() % 3, 0u);
    for (uint32_t index : mesh.indices)
        ASSERT_LT(index, mesh.vertices.size());
    for (const Vertex& vertex : mesh.vertices) {
        ASSERT_NEAR(glm::length(vertex.normal), 1.0f, 1e-4f);
        ASSERT_TRUE(std::isfinite(vertex.uv.x) && std::isfinite(vertex.uv.y));
        ASSERT_LE(glm::distance(vertex.position, mesh.boundsCenter), mesh.boundsRadius);
    }
}

TEST_F(MeshTest, BunnyLoadsWithSmoothNormalsAndTightBounds) {
    const Mesh mesh = loadModel("bunny.obj");
    if (mesh.vertices.empty()) GTEST_SKIP() << "glmark2-data's bunny.obj is not installed";
    expectWellFormed(mesh);
    // The file has 34835 positions and 69666 faces: shared (smooth) normals keep the vertex count near the
    // position count, where flat normals would need one vertex per face corner.
    EXPECT_GT(mesh.vertices.size(), 30000u);
    EXPECT_LT(mesh.vertices.size(), 40000u);
    EXPECT_EQ(mesh.indices.size(), 69666u * 3);
    EXPECT_FALSE(mesh.hasArtistUvs);

    // The generated normals agree with the winding: they point out of the surface.
    size_t agreeing = 0;
    for (size_t i = 0; i < mesh.indices.size(); i += 3) {
        const glm::vec3 average = mesh.vertices[mesh.indices[i]].normal +
                                  mesh.vertices[mesh.indices[i + 1]].normal +
                                  mesh.vertices[mesh.indices[i + 2]].normal;
        if (glm::dot(faceNormal(mesh, i), average) > 0) ++agreeing;
    }
    EXPECT_GT(agreeing, mesh.indices.size() / 3 * 99 / 100);

    // Tight: no bigger than the sphere around the bounding box.
    glm::vec3 low(mesh.vertices[0].position), high(low);
    for (const Vertex& vertex : mesh.vertices) {
        low = glm::min(low, vertex.position);
        high = glm::max(high, vertex.position);
    }
    EXPECT_LE(mesh.boundsRadius, glm::distance(low, high) * 0.5f * 1.0001f);
}

TEST_F(MeshTest, BunnyGeneratedUvsAreSeamlessAndSizeIndependent) {
    Mesh mesh = loadModel("bunny.obj");
    if (mesh.vertices.empty()) GTEST_SKIP() << "glmark2-data's bunny.obj is not installed";
    for (const Vertex& vertex : mesh.vertices) {
        ASSERT_LE(std::abs(vertex.uv.x), 1.0001f);
        ASSERT_LE(std::abs(vertex.uv.y), 1.0001f);
    }
    // No triangle stretches across the texture, as an atan2 wrap would: the projection onto unit axes never
    // spans more than the triangle's longest edge in radii, and the bunny's biggest triangles stay small.
    for (size_t i = 0; i < mesh.indices.size(); i += 3) {
        glm::vec2 low(1e9f), high(-1e9f);
        float longestEdge = 0;
        for (size_t c = 0; c < 3; ++c) {
            const Vertex& vertex = mesh.vertices[mesh.indices[i + c]];
            const Vertex& next = mesh.vertices[mesh.indices[i + (c + 1) % 3]];
            low = glm::min(low, vertex.uv);
            high = glm::max(high, vertex.uv);
            longestEdge = std::max(longestEdge, glm::distance(vertex.position, next.position));
        }
        const float span = std::max(high.x - low.x, high.y - low.y);
        ASSERT_LE(span, longestEdge / mesh.boundsRadius * 1.001f + 1e-6f) << "triangle " << i / 3;
        ASSERT_LT(span, 0.25f) << "triangle " << i / 3;
    }
    // The documented formula, and the same uvs for the model scaled and moved.
    const Vertex probe = mesh.vertices[1234];
    const glm::vec3 p = (probe.position - mesh.boundsCenter) / mesh.boundsRadius;
    EXPECT_NEAR(probe.uv.x, (p.x - p.z) / std::sqrt(2.0f), 1e-5f);
    EXPECT_NEAR(probe.uv.y, (p.x - 2 * p.y + p.z) / std::sqrt(6.0f), 1e-5f);
    Mesh scaled = mesh;
    for (Vertex& vertex : scaled.vertices)
        vertex.position = vertex.position * 250.0f + glm::vec3(7, -3, 11);
    scaled.boundsCenter = mesh.boundsCenter * 250.0f + glm::vec3(7, -3, 11);
    scaled.boundsRadius = mesh.boundsRadius * 250.0f;
    generateUvs(scaled);
    for (size_t i = 0; i < mesh.vertices.size(); i += 97) {
        ASSERT_NEAR(scaled.vertices[i].uv.x, mesh.vertices[i].uv.x, 1e-4f);
        ASSERT_NEAR(scaled.vertices[i].uv.y, mesh.vertices[i].uv.y, 1e-4f);
    }
}

TEST_F(MeshTest, Horse3dsLoads) {
    const Mesh mesh = loadModel("horse.3ds");
    if (mesh.vertices.empty()) GTEST_SKIP() << "glmark2-data's horse.3ds is not installed";
    expectWellFormed(mesh);
    EXPECT_GT(mesh.indices.size() / 3, 1000u);
    EXPECT_GT(mesh.boundsRadius, 0.0f);
}

TEST_F(MeshTest, ObjUvsAreFlippedSoVZeroIsTheTop) {
    const auto path = writeFile("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                            "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                                            "f 1/1 2/2 3/3\nf 1/1 3/3 4/4\n");
    const Mesh mesh = loadMesh(path);
    expectWellFormed(mesh);
    EXPECT_TRUE(mesh.hasArtistUvs);
    ASSERT_EQ(mesh.indices.size(), 6u);
    for (const Vertex& vertex : mesh.vertices) {
        // OBJ's vt (0, 0) is the bottom-left of the picture; in Vulkan's top-down rows that is v = 1.
        EXPECT_FLOAT_EQ(vertex.uv.x, vertex.position.x);
        EXPECT_FLOAT_EQ(vertex.uv.y, 1.0f - vertex.position.y);
        EXPECT_NEAR(vertex.normal.z, 1.0f, 1e-5f); // generated, facing the counter-clockwise side
    }
}

// One triangle, instanced by a translated node and a mirrored node; glTF's uvs are top-down already.
TEST_F(MeshTest, GltfNodesAreAppliedMergedAndKeepTheirWinding) {
    const float data[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, /* uvs */ 0, 0, 1, 0, 0, 1};
    std::ofstream(directory / "triangle.bin", std::ios::binary)
        .write(reinterpret_cast<const char*>(data), sizeof data);
    const auto path = writeFile("triangle.gltf", R"({
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0, 1]}],
        "nodes": [{"mesh": 0, "translation": [10, 0, 0]}, {"mesh": 0, "scale": [-1, 1, 1]}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}}]}],
        "buffers": [{"uri": "triangle.bin", "byteLength": 60}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                        {"buffer": 0, "byteOffset": 36, "byteLength": 24}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                       "min": [0, 0, 0], "max": [1, 1, 0]},
                      {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"}]
    })");
    const Mesh mesh = loadMesh(path);
    expectWellFormed(mesh);
    EXPECT_TRUE(mesh.hasArtistUvs);
    ASSERT_EQ(mesh.indices.size(), 6u);
    float lowX = 1e9f, highX = -1e9f;
    for (const Vertex& vertex : mesh.vertices) {
        lowX = std::min(lowX, vertex.position.x);
        highX = std::max(highX, vertex.position.x);
        EXPECT_FLOAT_EQ(vertex.uv.x,
                        std::abs(vertex.position.x) > 5 ? vertex.position.x - 10 : -vertex.position.x);
        EXPECT_FLOAT_EQ(vertex.uv.y, vertex.position.y);
    }
    EXPECT_FLOAT_EQ(lowX, -1.0f);
    EXPECT_FLOAT_EQ(highX, 11.0f);
    for (size_t i = 0; i < mesh.indices.size(); i += 3)
        EXPECT_GT(glm::dot(faceNormal(mesh, i), mesh.vertices[mesh.indices[i]].normal), 0.0f) << i / 3;
}

TEST_F(MeshTest, MissingFileIsNamed) {
    const auto path = directory / "absent.obj";
    const std::string message = errorOf([&] { loadMesh(path); });
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
}

TEST_F(MeshTest, CorruptFileIsNamedWithAssimpsReason) {
    const auto path = writeFile("broken.3ds", "\x4d\x4d\xff\xff\xff\x7f garbage");
    const std::string message = errorOf([&] { loadMesh(path); });
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    EXPECT_NE(message.find("assimp"), std::string::npos) << message;
}

TEST_F(MeshTest, TruncatedModelIsNamed) {
    const std::filesystem::path horse = modelDirectory / "horse.3ds";
    if (!std::filesystem::exists(horse)) GTEST_SKIP() << "glmark2-data's horse.3ds is not installed";
    std::ifstream in(horse, std::ios::binary);
    std::string head(3000, '\0');
    in.read(head.data(), std::streamsize(head.size()));
    const auto path = writeFile("half.3ds", head);
    const std::string message = errorOf([&] { loadMesh(path); });
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
}

TEST_F(MeshTest, EmptyFileIsNamed) {
    const auto path = writeFile("empty.obj", "");
    const std::string message = errorOf([&] { loadMesh(path); });
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    EXPECT_NE(message.find("empty"), std::string::npos) << message;
}

TEST_F(MeshTest, PointsOnlyFileHasNoTriangles) {
    const auto path = writeFile("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
    const std::string message = errorOf([&] { loadMesh(path); });
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    EXPECT_NE(message.find("no usable triangles"), std::string::npos) << message;
}

TEST_F(MeshTest, NonFinitePositionIsRefused) {
    const auto path = writeFile("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
    const std::string message = errorOf([&] { loadMesh(path); });
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    EXPECT_NE(message.find("non-finite"), std::string::npos) << message;
}

TEST_F(MeshTest, DirectoryIsRefused) {
    const std::string message = errorOf([&] { loadMesh(directory); });
    EXPECT_NE(message.find(directory.string()), std::string::npos) << message;
}

TEST(BoundingSphere, ContainsEveryPointAndHandlesNone) {
    EXPECT_EQ(boundingSphere({}).radius, 0.0f);
    std::vector<Vertex> points;
    for (int i = 0; i < 1000; ++i) {
        const float t = float(i) * 0.731f;
        points.push_back(
            {glm::vec3(std::sin(t) * 3 + 100, std::cos(t * 1.7f) * 2, std::sin(t * 0.3f)), {}, {}});
    }
    const BoundingSphere sphere = boundingSphere(points);
    for (const Vertex& point : points)
        ASSERT_LE(glm::distance(point.position, sphere.center), sphere.radius);
    EXPECT_LT(sphere.radius, 4.0f);
}

} // namespace
} // namespace charcoal::raster
