#include "offline/exr/surface_position.h"

#include "charcoal/error.h"

#include <ImfMatrixAttribute.h>

#include <cmath>
#include <string>

namespace charcoal::exr {
namespace {

using Matrix = std::array<float, 16>; // row-major, row vectors: p' = p * M

// Inverse of a 4x4 matrix by cofactors; nullopt when singular.
std::optional<Matrix> inverse(const Matrix& m) {
    Imath::M44f a;
    for (int i = 0; i < 16; ++i)
        a[i / 4][i % 4] = m[size_t(i)];
    const float det = a.determinant();
    if (!(std::abs(det) > 1e-30f)) return std::nullopt;
    Imath::M44f inv = a.inverse();
    Matrix out;
    for (int i = 0; i < 16; ++i)
        out[size_t(i)] = inv[i / 4][i % 4];
    return out;
}

// (x, y, z, 1) * M, then divided by w.
std::array<float, 3> transformPoint(const Matrix& m, float x, float y, float z) {
    float out[4];
    for (int c = 0; c < 4; ++c)
        out[c] = x * m[size_t(c)] + y * m[size_t(4 + c)] + z * m[size_t(8 + c)] + m[size_t(12 + c)];
    const float w = std::abs(out[3]) > 1e-30f ? out[3] : 1.0f;
    return {out[0] / w, out[1] / w, out[2] / w};
}

} // namespace

const char* anchorSourceName(AnchorSource source) {
    switch (source) {
    case AnchorSource::Uv:
        return "uv";
    case AnchorSource::Position:
        return "position";
    case AnchorSource::DepthAndCamera:
        return "depth+camera";
    case AnchorSource::DepthAndFov:
        return "depth+fov";
    case AnchorSource::None:
        break;
    }
    return "none";
}

CameraMatrices headerCamera(const io::ExrFile& file, int part) {
    auto matrix = [&](const char* name) -> std::optional<Matrix44> {
        const auto* attribute = file.header(part).findTypedAttribute<Imf::M44fAttribute>(name);
        if (!attribute) return std::nullopt;
        Matrix44 m;
        for (int i = 0; i < 16; ++i) {
            m[size_t(i)] = attribute->value()[i / 4][i % 4];
            // Refused here, where the file is known: a NaN let through surfaced far from it, as "the
            // paper's anchor 0,0,0 is behind the camera" or "gbuffer.worldToView[0] is nan".
            if (!std::isfinite(m[size_t(i)]))
                throw Error("'" + file.path().string() + "': the header's " + name + " attribute holds " +
                            std::to_string(m[size_t(i)]) + " at row " + std::to_string(i / 4) + ", column " +
                            std::to_string(i % 4) +
                            ", where a camera matrix must be finite; repair the file, or give the camera "
                            "with --camera-track");
        }
        return m;
    };
    return {matrix("worldToCamera"), matrix("worldToNDC")};
}

AnchorSource resolveAnchor(const ChannelMapping& mapping, const CameraMatrices& camera) {
    if (mapping.has(Role::Uv)) return AnchorSource::Uv;
    if (mapping.has(Role::Position)) return AnchorSource::Position;
    if (!mapping.has(Role::Depth)) return AnchorSource::None;
    if (camera.worldToCamera && camera.worldToNdc) return AnchorSource::DepthAndCamera;
    return AnchorSource::DepthAndFov;
}

std::vector<float> positionsFromDepth(const std::vector<float>& depth, int width, int height,
                                      const CameraMatrices& camera, float fovDegrees) {
    const std::optional<Matrix44>&worldToCamera = camera.worldToCamera, &worldToNdc = camera.worldToNdc;
    std::vector<float> out(size_t(width) * size_t(height) * 4, 0.0f);
    // With the camera: camera space is OpenEXR's (+z along the view), NDC = camera point * cameraToNDC.
    std::optional<Matrix> cameraToWorld, cameraToNdc;
    if (worldToCamera && worldToNdc) {
        cameraToWorld = inverse(*worldToCamera);
        if (cameraToWorld) {
            Imath::M44f c2w, w2n;
            for (int i = 0; i < 16; ++i)
                c2w[i / 4][i % 4] = (*cameraToWorld)[size_t(i)], w2n[i / 4][i % 4] = (*worldToNdc)[size_t(i)];
            Imath::M44f c2n = c2w * w2n;
            cameraToNdc.emplace();
            for (int i = 0; i < 16; ++i)
                (*cameraToNdc)[size_t(i)] = c2n[i / 4][i % 4];
        }
    }
    const float tanHalf = std::tan(fovDegrees * 3.14159265f / 360.0f);
    const bool portrait = height > width;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const size_t p = size_t(y) * size_t(width) + size_t(x);
            const float z = depth[p];
            if (!std::isfinite(z) || !(z > 0)) continue;
            const float sx = (float(x) + 0.5f) / float(width), sy = (float(y) + 0.5f) / float(height);
            float* pos = &out[p * 4];
            if (cameraToNdc) {
                // The camera-space point (X, Y, z) whose NDC is (sx, sy): two linear equations in X and Y.
                const Matrix& m = *cameraToNdc;
                const float a00 = m[0] - sx * m[3], a01 = m[4] - sx * m[7];
                const float a10 = m[1] - sy * m[3], a11 = m[5] - sy * m[7];
                const float b0 = -(z * (m[8] - sx * m[11]) + (m[12] - sx * m[15]));
                const float b1 = -(z * (m[9] - sy * m[11]) + (m[13] - sy * m[15]));
                const float det = a00 * a11 - a01 * a10;
                if (std::abs(det) < 1e-30f) continue;
                const float cx = (b0 * a11 - b1 * a01) / det, cy = (a00 * b1 - a10 * b0) / det;
                const std::array<float, 3> world = transformPoint(*cameraToWorld, cx, cy, z);
                pos[0] = world[0], pos[1] = world[1], pos[2] = world[2];
            } else {
                // A pinhole camera whose assumed field of view spans the image's larger side (Blender's
                // Auto sensor fit: across a landscape frame, down a portrait one), square pixels.
                pos[0] = (2.0f * sx - 1.0f) * tanHalf * z;
                pos[1] = (1.0f - 2.0f * sy) * tanHalf * z;
                if (portrait)
                    pos[0] = pos[0] * float(width) / float(height);
                else
                    pos[1] = pos[1] * float(height) / float(width);
                pos[2] = -z;
            }
        }
    return out;
}

} // namespace charcoal::exr
