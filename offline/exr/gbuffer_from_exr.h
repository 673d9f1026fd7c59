// offline/exr/gbuffer_from_exr.h — turning an EXR file's channels into the charcoal pass's G-buffer.
//
// What each role means (docs/gbuffer.md, "EXR files"):
//   normal     world space, or camera space (NormalSpace::View) with the file's worldToCamera attribute, or
//              --camera when given (it wins, so a wrong attribute can be fixed), handed to the pass as
//              worldToView: the pass turns the light into camera space, as it does for an engine.
//              A zero normal marks background (Blender writes zero normals where no surface was hit).
//   coverage   alpha; without alpha, depth: covered where it is finite, > 0 and below 1e10 (Blender fills
//              uncovered depth with 1e10 or more, Nuke's 1/z depth is 0 there, Arnold's is infinite).
//   intensity  from the intensity channel; else the beauty's Rec. 709 luminance 0.2126 R + 0.7152 G +
//              0.0722 B, divided by alpha (beauty is premultiplied); else none, and the
//              pass computes Lambert from the normals and the light, as for an engine. "lighting" divides the beauty's
//              luminance by the albedo's, leaving the light and shadow without the surface colour.
//              Intensities are passed on scene-linear, unclamped: the pass's key (Params::exposure, key,
//              whitePoint...) brings them into the drawable range, and the classic grain clamps them to
//              [0, 1] as the article does, so our own files reproduce `charcoal render` bit for bit.
//   depth      camera-space z, the view depth the lines find occluding contours in (intensityUv's w)
//   id         object IDs, renumbered, and the ground mask made from them (figure_ground.h)
// NaN or infinity in any channel used (but depth, where infinity means "no surface") makes that pixel
// background; the pixels are counted so the caller can warn once per frame.
#pragma once

#include "charcoal/charcoal.h"
#include "offline/exr/channel_profiles.h"
#include "offline/exr/colour_space.h"
#include "offline/exr/figure_ground.h"
#include "offline/exr/surface_position.h"
#include "offline/io/buffer_pool.h"
#include "offline/render/offline_renderer.h"

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace charcoal::exr {

enum class IntensitySource { Auto, Channel, Beauty, Lighting, Lambert };

const char* intensitySourceName(IntensitySource source); // "auto", "channel", "beauty", "lighting", "lambert"
// Throws charcoal::Error listing the names when `name` is none of them.
IntensitySource parseIntensitySource(const std::string& name);
NormalSpace parseNormalSpace(const std::string& name); // "world", or "camera" (View); throws charcoal::Error

struct Interpretation {
    NormalSpace normalSpace = NormalSpace::World;
    std::optional<Matrix44> worldToCamera; // --camera: used instead of the file's attribute
    // The frame's camera as the caller resolved it (a --camera-track's frame, camera_track.h, or the
    // file's own attributes): used instead of reading the header, for camera-space normals (after
    // --camera) and positions from depth. Unset: the header's.
    std::optional<CameraMatrices> camera;
    IntensitySource intensity = IntensitySource::Auto;
    // Direction towards the light for Lambert. Unset: the file's charcoal.light attribute, else Params{}.
    std::optional<Vec3> light;
    // The horizontal field of view assumed to reconstruct positions from depth when a file has neither UV,
    // position nor camera matrices (surface_position.h): Blender's default camera.
    float fovDegrees = kBlenderDefaultFovDegrees;
    // The beauty's colour space and the OpenColorIO config to convert it with (colour_space.h).
    ColourRequest colour;
    // Objects named ground or subject over figure_ground.h's rule (--ground-ids, --subject-ids).
    GroundChoice ground;
};

// The intensity source `requested` resolves to for this mapping (Auto: channel, beauty, Lambert in that
// order of availability), and the roles it and the pass require.
IntensitySource resolveIntensity(const ChannelMapping& mapping, IntensitySource requested);
std::vector<Role> requiredRoles(const ChannelMapping& mapping, const Interpretation& how);

struct DecodedExr {
    render::HostGBuffer
        gbuffer; // without intensity (hasIntensity false) when it is Lambert: the pass lights it
    uint64_t nonFinitePixels = 0; // pixels made background because a used channel was NaN or infinite
    // When no part's data window meets the display window, so the frame is blank paper: the windows, as
    // "data window (x0, y0)-(x1, y1), display window (...)", for the caller's warning; else empty.
    std::string dataOutsideDisplay;
    uint32_t objects = 0, groundObjects = 0; // the frame's object IDs, and how many of them are ground
    bool hasObjectIds = false;             // the file has an object ID pass (Role::ObjectId) and it was read
    std::vector<std::string> unmatchedIds; // Interpretation::ground names no object in the frame has
    IntensitySource intensity = IntensitySource::Lambert; // the source used
    AnchorSource anchor = AnchorSource::Uv;               // what the grain is anchored on
    bool emptyUv = false;        // the UV pass held one value over the surface, so the anchor is another
    Vec3 light = Params{}.light; // the light used for Lambert, and the one the pass should get
};

// Reads and converts one file, taking its buffers from `pool` when given (and handing the scratch ones back).
// Throws charcoal::Error naming the file when a required role is missing, camera-space normals have no
// worldToCamera (attribute or --camera), or the pixel data cannot be read.
DecodedExr decodeGBuffer(const io::ExrFile& file, const ChannelMapping& mapping, const Interpretation& how,
                         io::BufferPool* pool = nullptr);

// The charcoal.light attribute of part 0, when present.
std::optional<Vec3> fileLight(const io::ExrFile& file);

} // namespace charcoal::exr
