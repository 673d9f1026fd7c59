#include "offline/raster/smooth_normals.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

namespace charcoal::raster {
namespace {

// Positions and directions are compared by their bits: the grouping is exact, so it needs no epsilon
// (which is what forces assimp's spatial sort) and a hash map finds a group in constant time.
struct Bits {
    uint32_t x, y, z;
    bool operator==(const Bits&) const = default;
};

Bits bitsOf(const glm::vec3& v) {
    Bits bits{};
    std::memcpy(&bits.x, &v.x, 4);
    std::memcpy(&bits.y, &v.y, 4);
    std::memcpy(&bits.z, &v.z, 4);
    return bits;
}

bool operator<(const Bits& a, const Bits& b) {
    if (a.x != b.x) return a.x < b.x;
    if (a.y != b.y) return a.y < b.y;
    return a.z < b.z;
}

// splitmix64's finaliser: positions come from the file, so a weak hash would let a crafted file put every
// vertex in one bucket.
uint64_t mix(uint64_t v) {
    v = (v ^ (v >> 30)) * 0xbf58476d1ce4e5b9ull;
    v = (v ^ (v >> 27)) * 0x94d049bb133111ebull;
    return v ^ (v >> 31);
}

struct BitsHash {
    size_t operator()(const Bits& b) const {
        return size_t(mix(mix((uint64_t(b.x) << 32) | b.y) ^ (uint64_t(b.z) + 0x9e3779b97f4a7c15ull)));
    }
};

glm::vec3 normalizedOrZero(const glm::vec3& v) {
    const float length = glm::length(v);
    return (std::isfinite(length) && length > 0) ? v / length : glm::vec3(0);
}

glm::vec3 faceNormal(std::span<const glm::vec3> positions, std::span<const uint32_t> corners,
                     size_t triangle) {
    const glm::vec3& a = positions[corners[triangle * 3]];
    const glm::vec3& b = positions[corners[triangle * 3 + 1]];
    const glm::vec3& c = positions[corners[triangle * 3 + 2]];
    return normalizedOrZero(glm::cross(b - a, c - a));
}

// One position's corners, each with its face's direction: writes every corner's smoothed normal.
class GroupSmoother {
public:
    GroupSmoother(const std::vector<glm::vec3>& faceNormals, float limit, std::vector<glm::vec3>& out)
        : faceNormals_(faceNormals), limit_(limit), out_(out) {}

    void smooth(std::span<uint32_t> members) {
        if (members.size() <= 16) return smoothSmall(members);
        // Corners sharing a direction get the same result: sort by direction and work on the distinct ones.
        std::sort(members.begin(), members.end(),
                  [&](uint32_t a, uint32_t b) { return bitsOf(normal(a)) < bitsOf(normal(b)); });
        runs_.clear();
        for (size_t i = 0; i < members.size(); ++i)
            if (i == 0 || !(bitsOf(normal(members[i])) == bitsOf(normal(members[i - 1]))))
                runs_.push_back({i, 0});
        for (size_t r = 0; r < runs_.size(); ++r)
            runs_[r].count = (r + 1 < runs_.size() ? runs_[r + 1].first : members.size()) - runs_[r].first;
        const bool crease = runs_.size() <= kMaxCreaseDirections;
        glm::vec3 total(0);
        if (!crease)
            for (const Run& run : runs_)
                total += float(run.count) * normal(members[run.first]);
        for (const Run& run : runs_) {
            const glm::vec3 own = normal(members[run.first]);
            glm::vec3 sum = total;
            if (crease)
                for (const Run& other : runs_) {
                    const glm::vec3 theirs = normal(members[other.first]);
                    if (&other == &run || glm::dot(own, theirs) >= limit_) sum += float(other.count) * theirs;
                }
            const glm::vec3 result = normalizedOrZero(sum);
            for (size_t i = run.first; i < run.first + run.count; ++i)
                out_[members[i]] = result;
        }
    }

private:
    struct Run {
        size_t first, count;
    };
    const std::vector<glm::vec3>& faceNormals_;
    float limit_;
    std::vector<glm::vec3>& out_;
    std::vector<Run> runs_;

    const glm::vec3& normal(uint32_t corner) const { return faceNormals_[corner / 3]; }

    // The common case (a handful of triangles around a vertex): compare corners directly.
    void smoothSmall(std::span<const uint32_t> members) {
        for (uint32_t corner : members) {
            glm::vec3 sum(0);
            for (uint32_t other : members)
                if (other == corner || glm::dot(normal(corner), normal(other)) >= limit_)
                    sum += normal(other);
            out_[corner] = normalizedOrZero(sum);
        }
    }
};

} // namespace

std::vector<glm::vec3> smoothCornerNormals(std::span<const glm::vec3> positions,
                                           std::span<const uint32_t> corners, float maxAngleDegrees) {
    const size_t triangles = corners.size() / 3;
    std::vector<glm::vec3> faceNormals(triangles);
    for (size_t t = 0; t < triangles; ++t)
        faceNormals[t] = faceNormal(positions, corners, t);

    // Every corner's position group, then the groups' corners contiguous (counting sort).
    std::unordered_map<Bits, uint32_t, BitsHash> groupOf;
    groupOf.reserve(std::min(positions.size(), corners.size()));
    std::vector<uint32_t> cornerGroup(triangles * 3);
    for (size_t c = 0; c < triangles * 3; ++c)
        cornerGroup[c] =
            groupOf.try_emplace(bitsOf(positions[corners[c]]), uint32_t(groupOf.size())).first->second;
    std::vector<uint32_t> start(groupOf.size() + 1, 0);
    for (uint32_t group : cornerGroup)
        ++start[group + 1];
    for (size_t g = 0; g < groupOf.size(); ++g)
        start[g + 1] += start[g];
    std::vector<uint32_t> members(cornerGroup.size());
    std::vector<uint32_t> fill(start.begin(), start.end() - 1);
    for (size_t c = 0; c < cornerGroup.size(); ++c)
        members[fill[cornerGroup[c]]++] = uint32_t(c);

    std::vector<glm::vec3> out(triangles * 3, glm::vec3(0));
    GroupSmoother smoother(faceNormals, std::cos(glm::radians(maxAngleDegrees)), out);
    for (size_t g = 0; g < groupOf.size(); ++g)
        smoother.smooth(std::span<uint32_t>(members).subspan(start[g], start[g + 1] - start[g]));
    return out;
}

} // namespace charcoal::raster
