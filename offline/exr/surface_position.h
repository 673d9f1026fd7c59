// offline/exr/surface_position.h — where the coherent grain is anchored when a file has no UV pass: its
// position pass, else positions reconstructed from its depth (docs/gbuffer.md, "EXR files").
//
//   uv           the UV pass: the grain follows the artist's mapping (nothing to reconstruct)
//   position     a position pass (Blender's Position, Arnold's and Nuke's P): world space as rendered
//   depth+camera depth with the file's worldToCamera and worldToNDC (OpenEXR's standard attributes): the
//                camera-space point on each pixel's ray at that depth, in world space
//   depth+fov    depth and an assumed pinhole camera of a horizontal field of view (Blender 3.4 writes no
//                camera matrix): view-space positions, so the grain follows the camera; said in a warning
#pragma once

#include "offline/exr/channel_profiles.h"
#include "offline/io/exr_channels.h"

#include <array>
#include <optional>
#include <vector>

namespace charcoal::exr {

enum class AnchorSource { None, Uv, Position, DepthAndCamera, DepthAndFov };

const char* anchorSourceName(AnchorSource source); // "uv", "position", "depth+camera", "depth+fov"

// A 4x4 matrix as OpenEXR stores it: row-major, row vectors (p' = p * M).
using Matrix44 = std::array<float, 16>;

// The camera matrices of OpenEXR's standard attributes, each when known: a file's header, or a camera
// track's frame (camera_track.h), which wins.
struct CameraMatrices {
    std::optional<Matrix44> worldToCamera; // camera space +x right, +y up, +z the view direction
    std::optional<Matrix44> worldToNdc;    // (0, 0) the display window's top-left, (1, 1) its bottom-right
};

// The header's worldToCamera and worldToNDC attributes of part `part`, when present. Throws
// charcoal::Error naming the file, the attribute and the element when one holds a NaN or an infinity.
CameraMatrices headerCamera(const io::ExrFile& file, int part);

// The first the file can give: uv, position, depth with both camera matrices, depth alone.
AnchorSource resolveAnchor(const ChannelMapping& mapping, const CameraMatrices& camera);

// Blender's default camera: a 50 mm lens on a 36 mm sensor, 39.6 degrees across.
inline constexpr float kBlenderDefaultFovDegrees = 39.5978f;

// Positions (xyz, w 0; 4 floats a pixel) from per-pixel depths (row-major, display window), for
// DepthAndCamera with both of `camera`'s matrices, or DepthAndFov (either missing) with the field of view
// across the image's larger side (Blender's Auto sensor fit). NDC follows OpenEXR: (0, 0) is the display window's top-left corner, (1, 1) its
// bottom-right, at pixel centres. Pixels whose depth is not a finite positive number get 0.
std::vector<float> positionsFromDepth(const std::vector<float>& depth, int width, int height,
                                      const CameraMatrices& camera, float fovDegrees);

} // namespace charcoal::exr
