// The importer's child process: a crash, a hang, an exhausted memory limit or a corrupted result becomes an
// error naming the file, and the tool goes on (docs/robustness.md).
#include "offline/raster/isolated_import.h"
#include "offline/raster/mesh_stream.h"
#include "offline/raster/smooth_normals.h"

#include "charcoal/error.h"
#include "error_message.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstring>
#include <vector>

#include <sys/mman.h>
#include <unistd.h>

namespace charcoal::raster {
namespace {

using namespace std::chrono_literals;

const std::filesystem::path kModel = "model.ply";

Mesh oneTriangle() {
    Mesh mesh;
    mesh.vertices = {
        {{0, 0, 0}, {0, 0, 1}, {0, 0}}, {{1, 0, 0}, {0, 0, 1}, {1, 0}}, {{0, 1, 0}, {0, 0, 1}, {0, 1}}};
    mesh.indices = {0, 1, 2};
    return mesh;
}

TEST(IsolatedImport, MeshComesBackWhole) {
    const Mesh mesh = importIsolated(kModel, oneTriangle, {});
    ASSERT_EQ(mesh.vertices.size(), 3u);
    EXPECT_EQ(mesh.indices, (std::vector<uint32_t>{0, 1, 2}));
    EXPECT_EQ(std::memcmp(mesh.vertices.data(), oneTriangle().vertices.data(), 3 * sizeof(Vertex)), 0);
}

TEST(IsolatedImport, CrashIsNamedWithItsSignal) {
    const std::string message = errorOf([] {
        importIsolated(kModel,
                       []() -> Mesh {
                           std::raise(SIGSEGV);
                           return {};
                       },
                       {});
    });
    EXPECT_EQ(message, "cannot read model 'model.ply': the importer crashed (SIGSEGV)");
}

TEST(IsolatedImport, HangIsAbandonedAtTheDeadline) {
    const auto start = std::chrono::steady_clock::now();
    const std::string message = errorOf([] {
        importIsolated(kModel,
                       []() -> Mesh {
                           for (;;)
                               ::pause();
                       },
                       {300ms, 0});
    });
    const auto elapsed = std::chrono::steady_clock::now() - start;
    EXPECT_NE(message.find("cannot read model 'model.ply': gave up after 0.3 s"), std::string::npos)
        << message;
    EXPECT_LT(elapsed, 3s);
}

TEST(IsolatedImport, BusyLoopIsAbandonedToo) {
    const std::string message = errorOf([] {
        importIsolated(kModel,
                       []() -> Mesh {
                           std::atomic<uint64_t> spins{0};
                           for (;;)
                               spins.fetch_add(1, std::memory_order_relaxed);
                       },
                       {200ms, 0});
    });
    EXPECT_NE(message.find("gave up after 0.2 s"), std::string::npos) << message;
}

TEST(IsolatedImport, ImporterErrorsPassThroughUnchanged) {
    const std::string message = errorOf([] {
        importIsolated(kModel, []() -> Mesh { throw Error("cannot read model 'model.ply': no faces"); }, {});
    });
    EXPECT_EQ(message, "cannot read model 'model.ply': no faces");
}

TEST(IsolatedImport, MemoryLimitStopsAGreedyImporter) {
    if (!importMemoryLimited()) GTEST_SKIP() << "no address-space limit under AddressSanitizer";
    const std::string message = errorOf([] {
        importIsolated(kModel,
                       []() -> Mesh {
                           std::vector<std::vector<char>> hog;
                           for (;;)
                               hog.emplace_back(64 << 20, 'x'); // touched, so it is really used
                       },
                       {10s, uint64_t(256) << 20});
    });
    EXPECT_EQ(message,
              "cannot read model 'model.ply': the importer ran out of memory (its limit is 256 MiB): the "
              "file's counts claim more than that, or the model is too big for it");
}

// The parent's reader against streams the child never writes.
StreamResult readBytes(const std::vector<char>& bytes) {
    const int fd = ::memfd_create("stream", 0);
    EXPECT_GE(fd, 0);
    EXPECT_EQ(::write(fd, bytes.data(), bytes.size()), ssize_t(bytes.size()));
    ::lseek(fd, 0, SEEK_SET);
    StreamResult result = readMeshResult(fd, std::chrono::steady_clock::now() + 5s);
    ::close(fd);
    return result;
}

std::vector<char> encoded(const Mesh& mesh) {
    const int fd = ::memfd_create("stream", 0);
    EXPECT_TRUE(writeMeshResult(fd, mesh));
    std::vector<char> bytes(size_t(::lseek(fd, 0, SEEK_CUR)));
    ::pread(fd, bytes.data(), bytes.size(), 0);
    ::close(fd);
    return bytes;
}

TEST(MeshStream, RoundTripsAndRefusesWhatTheChildNeverWrites) {
    std::vector<char> good = encoded(oneTriangle());
    EXPECT_EQ(readBytes(good).kind, StreamResult::Kind::Mesh);

    std::vector<char> cut(good.begin(), good.end() - 5);
    EXPECT_EQ(readBytes(cut).kind, StreamResult::Kind::Incomplete);

    Mesh bad = oneTriangle();
    bad.indices[2] = 7;
    EXPECT_EQ(readBytes(encoded(bad)).kind, StreamResult::Kind::Malformed);

    // A header claiming 2^31 vertices (64 GiB) must not allocate them: memory follows the bytes that arrive.
    std::vector<char> huge(good.begin(), good.begin() + 5);
    const uint64_t counts[2] = {uint64_t(1) << 31, uint64_t(3) << 31};
    huge.insert(huge.end(), reinterpret_cast<const char*>(counts),
                reinterpret_cast<const char*>(counts) + 16);
    huge.push_back(0);
    EXPECT_EQ(readBytes(huge).kind, StreamResult::Kind::Incomplete);

    EXPECT_EQ(readBytes({'n', 'o', 'p', 'e', 1}).kind, StreamResult::Kind::Malformed);
}

TEST(SmoothNormals, CreasesAboveTheAngleStaySharp) {
    // Two triangles folded 90 degrees along the shared edge (0,0,0)-(1,0,0).
    const std::vector<glm::vec3> positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const std::vector<uint32_t> corners = {0, 1, 2, 1, 0, 3};
    const auto sharp = smoothCornerNormals(positions, corners, 80);
    EXPECT_EQ(sharp[0], glm::vec3(0, 0, 1));
    EXPECT_EQ(sharp[4], glm::vec3(0, 1, 0));
    const auto smooth = smoothCornerNormals(positions, corners, 100);
    EXPECT_NEAR(smooth[0].y, std::sqrt(0.5f), 1e-6f);
    EXPECT_NEAR(smooth[0].z, std::sqrt(0.5f), 1e-6f);
}

// The case that took assimp over 60 s: 100,000 copies of one triangle, every corner at one of three points.
TEST(SmoothNormals, ManyCoincidentCornersStayLinear) {
    const std::vector<glm::vec3> positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    std::vector<uint32_t> corners;
    for (int i = 0; i < 100000; ++i)
        corners.insert(corners.end(), {0, 1, 2});
    const auto start = std::chrono::steady_clock::now();
    const auto normals = smoothCornerNormals(positions, corners, 80);
    EXPECT_LT(std::chrono::steady_clock::now() - start, 2s);
    EXPECT_EQ(normals[299999], glm::vec3(0, 0, 1));

    // A fan of 100,000 distinct directions around one point: no crease test, still fast and unit length.
    std::vector<glm::vec3> fan = {{0, 0, 0}};
    corners.clear();
    for (int i = 0; i < 100000; ++i) {
        const float a = float(i) * 6.2831853f / 100000.0f;
        fan.push_back({std::cos(a), std::sin(a), 0.5f});
        fan.push_back({std::cos(a + 1e-5f), std::sin(a + 1e-5f), 0.5f});
        corners.insert(corners.end(), {0, uint32_t(fan.size() - 2), uint32_t(fan.size() - 1)});
    }
    const auto fanStart = std::chrono::steady_clock::now();
    const auto fanNormals = smoothCornerNormals(fan, corners, 80);
    EXPECT_LT(std::chrono::steady_clock::now() - fanStart, 2s);
    EXPECT_NEAR(glm::length(fanNormals[0]), 1.0f, 1e-5f);
}

} // namespace
} // namespace charcoal::raster
