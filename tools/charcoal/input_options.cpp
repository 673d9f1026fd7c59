#include "tools/charcoal/input_options.h"

#include "tools/charcoal/cli_common.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace charcoal::tools {

namespace {

// The determinant of the n x n matrix at `m` (row stride 4), by Gaussian elimination with partial
// pivoting, in double.
double determinant(const exr::Matrix44& m, int n) {
    double a[4][4] = {};
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c)
            a[r][c] = m[size_t(r * 4 + c)];
    double det = 1;
    for (int c = 0; c < n; ++c) {
        int pivot = c;
        for (int r = c + 1; r < n; ++r)
            if (std::abs(a[r][c]) > std::abs(a[pivot][c])) pivot = r;
        if (a[pivot][c] == 0) return 0;
        if (pivot != c) {
            std::swap(a[pivot], a[c]);
            det = -det;
        }
        det *= a[c][c];
        for (int r = c + 1; r < n; ++r)
            for (int k = c + 1; k < n; ++k)
                a[r][k] -= a[r][c] / a[c][c] * a[c][k];
    }
    return det;
}

exr::Matrix44 parseCamera(const std::string& text) {
    std::vector<float> values = parseNumbers("camera", text, 16); // M00,M01,...,M33, OpenEXR's row vectors
    exr::Matrix44 m{};
    std::copy(values.begin(), values.end(), m.begin());
    // Normals are turned by the upper 3x3 and the whole matrix must invert: a singular one (all zeros, a
    // repeated row) would draw garbage, not fail. The 3x3's rows are scaled to unit size first, so a scale
    // in the transform is not mistaken for singularity; the translation row does not enter it.
    exr::Matrix44 rows = m;
    for (int r = 0; r < 3; ++r) {
        float length = std::hypot(rows[size_t(r * 4)], rows[size_t(r * 4 + 1)], rows[size_t(r * 4 + 2)]);
        for (int c = 0; c < 3 && length > 0; ++c)
            rows[size_t(r * 4 + c)] /= length;
    }
    const double whole = determinant(m, 4);
    if (!(std::abs(determinant(rows, 3)) > 1e-6) || whole == 0 || !std::isfinite(whole))
        throw UsageError("--camera '" + text +
                         "': the matrix is singular (it does not invert), expected a worldToCamera "
                         "transform: 16 numbers row by row, a rotation and translation");
    return m;
}

} // namespace

void applyInputOptions(const InputOptions& options, exr::ProfileRequest& profile, exr::Interpretation& how) {
    if (options.profile != "auto")
        asUsage([&] { return exr::findProfile(exr::builtinProfiles(), options.profile); });
    profile.profile = options.profile;
    profile.layer = options.layer;
    profile.part = options.part;
    for (const std::string& text : options.channels)
        profile.overrides.push_back(asUsage([&] { return exr::parseChannelOverride(text); }));
    how.normalSpace = asUsage([&] { return exr::parseNormalSpace(options.normalSpace); });
    if (!options.camera.empty()) how.worldToCamera = parseCamera(options.camera);
    how.intensity = asUsage([&] { return exr::parseIntensitySource(options.intensity); });
    how.fovDegrees = options.fov;
    for (const std::string& id : options.groundIds)
        how.ground.groundIds.push_back(asUsage([&] { return exr::parseObjectIdName(id); }));
    for (const std::string& id : options.subjectIds) {
        std::string name = asUsage([&] { return exr::parseObjectIdName(id); });
        const auto& ground = how.ground.groundIds;
        if (std::find(ground.begin(), ground.end(), name) != ground.end())
            throw UsageError("object ID '" + id + "' is given to both --ground-ids and --subject-ids");
        how.ground.subjectIds.push_back(std::move(name));
    }
    how.colour.colorspace = options.colorspace;
    how.colour.config = options.ocioConfig;
}

} // namespace charcoal::tools
