#include "offline/exr/figure_ground.h"

#include "charcoal/error.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <unordered_map>

namespace charcoal::exr {
namespace {

struct ObjectStats {
    uint32_t bits = 0; // the original ID's bits
    uint64_t pixels = 0;
    bool top = false, bottom = false, left = false, right = false;
    double normal[3] = {0, 0, 0}; // the sum of its pixels' normals
    uint64_t facingMean = 0;      // its pixels within kPlanarDegrees of the mean normal
    int edges() const { return int(top) + int(bottom) + int(left) + int(right); }
};

bool named(const std::vector<std::string>& names, float id) {
    return std::find(names.begin(), names.end(), idName(id)) != names.end();
}

// For the rule of planes: each object's pixels whose normal lies within kPlanarDegrees of the object's mean
// normal (the sum in ObjectStats::normal, made unit here).
void countFacingTheMean(std::vector<ObjectStats>& stats, const std::vector<float>& numbered,
                        const std::vector<uint8_t>& covered, std::span<const float> normals) {
    const auto length = [](const auto* v) {
        return std::sqrt(double(v[0]) * v[0] + double(v[1]) * v[1] + double(v[2]) * v[2]);
    };
    for (ObjectStats& s : stats) {
        const double l = length(s.normal);
        for (double& c : s.normal)
            c = l > 0 ? c / l : 0.0;
    }
    const double cosine = std::cos(double(kPlanarDegrees) * std::numbers::pi / 180.0);
    for (size_t i = 0; i < numbered.size(); ++i) {
        if (!covered[i]) continue;
        ObjectStats& s = stats[size_t(numbered[i])];
        const float* n = &normals[i * 4];
        const double l = length(n);
        if (l > 0 && n[0] * s.normal[0] + n[1] * s.normal[1] + n[2] * s.normal[2] >= cosine * l)
            ++s.facingMean;
    }
}

} // namespace

std::string idName(float id) {
    if (std::isfinite(id) && id == std::floor(id) && std::fabs(id) < 16777216.0f)
        return std::to_string(int64_t(id));
    char hex[16];
    std::snprintf(hex, sizeof(hex), "%08x", std::bit_cast<uint32_t>(id));
    return hex;
}

std::string hashName(const std::string& hex) {
    return idName(std::bit_cast<float>(uint32_t(std::stoul(hex, nullptr, 16))));
}

std::string parseObjectIdName(const std::string& text) {
    const auto all = [&](bool hex) {
        return std::all_of(text.begin(), text.end(), [&](char c) {
            const auto u = static_cast<unsigned char>(c);
            return (hex ? std::isxdigit(u) : std::isdigit(u)) != 0;
        });
    };
    if (text.empty())
        throw Error("an empty object ID: expected an IndexOB number, a Cryptomatte hash (8 hex digits) or an "
                    "object's name in the file's Cryptomatte manifest");
    if (all(false) && text.size() <= 8) {
        const unsigned long number = std::stoul(text);
        if (number < 16777216ul) return std::to_string(number);
    }
    if (text.size() == 8 && all(true)) return hashName(text);
    return text; // a name, resolved with the file's manifest (resolveObjectNames)
}

bool isObjectName(const std::string& canonical) {
    const bool number =
        !canonical.empty() && canonical.size() <= 8 &&
        std::all_of(canonical.begin(), canonical.end(), [](char c) { return c >= '0' && c <= '9'; });
    const bool hash = canonical.size() == 8 && std::all_of(canonical.begin(), canonical.end(), [](char c) {
                          return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
                      });
    return !number && !hash;
}

FigureGround figureGround(const std::vector<float>& ids, const std::vector<uint8_t>& covered, uint32_t width,
                          uint32_t height, const GroundChoice& choice, std::span<const float> normals) {
    const size_t pixels = size_t(width) * height;
    FigureGround out;
    out.ids.assign(pixels, 0.0f);
    out.ground.assign(pixels, 0.0f);
    std::unordered_map<uint32_t, uint32_t> number; // original bits -> 1, 2, 3...
    std::vector<ObjectStats> stats(1);             // stats[0]: unused, IDs start at 1
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            const size_t i = size_t(y) * width + x;
            if (!covered[i]) continue;
            // +0 and -0 are one ID; the bits tell everything else apart.
            const uint32_t bits = ids[i] == 0.0f ? 0u : std::bit_cast<uint32_t>(ids[i]);
            auto [it, added] = number.try_emplace(bits, uint32_t(stats.size()));
            if (added) stats.push_back({bits});
            ObjectStats& s = stats[it->second];
            ++s.pixels;
            s.top |= y == 0;
            s.bottom |= y + 1 == height;
            s.left |= x == 0;
            s.right |= x + 1 == width;
            if (normals.size() >= pixels * 4)
                for (int c = 0; c < 3; ++c)
                    s.normal[c] += normals[i * 4 + c];
            out.ids[i] = float(it->second);
        }
    const bool planes = normals.size() >= pixels * 4;
    if (planes) countFacingTheMean(stats, out.ids, covered, normals);
    out.objects = uint32_t(stats.size() - 1);
    std::vector<uint8_t> isGround(stats.size(), 0);
    uint64_t subjectPixels = 0, groundPixels = 0;
    for (size_t n = 1; n < stats.size(); ++n) {
        const ObjectStats& s = stats[n];
        const float id = std::bit_cast<float>(s.bits);
        const double share = double(s.pixels) / double(pixels);
        bool ground = (share >= kGroundMinShare && s.edges() >= 2) || share > kGroundLargeShare;
        if (planes && share >= kPlanarMinShare && s.edges() >= 1 &&
            double(s.facingMean) >= kPlanarShare * double(s.pixels))
            ground = true;
        if (named(choice.groundIds, id)) ground = true;
        if (named(choice.subjectIds, id)) ground = false;
        isGround[n] = ground;
        (ground ? groundPixels : subjectPixels) += s.pixels;
    }
    const bool chosen = !choice.groundIds.empty() || !choice.subjectIds.empty();
    if (subjectPixels == 0 && !chosen) std::fill(isGround.begin(), isGround.end(), 0);
    for (size_t i = 0; i < pixels; ++i)
        if (covered[i] && isGround[size_t(out.ids[i])]) out.ground[i] = 1.0f;
    out.groundObjects = uint32_t(std::count(isGround.begin(), isGround.end(), uint8_t(1)));
    for (const auto* names : {&choice.groundIds, &choice.subjectIds})
        for (const std::string& name : *names) {
            const bool found = std::any_of(stats.begin() + 1, stats.end(), [&](const ObjectStats& s) {
                return idName(std::bit_cast<float>(s.bits)) == name;
            });
            if (!found) out.unmatched.push_back(name);
        }
    return out;
}

} // namespace charcoal::exr
