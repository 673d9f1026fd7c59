// offline/exr/charcoal_profile.h — our own G-buffer EXR files, what `charcoal gbuffer` writes and
// `charcoal composite` reads back (docs/gbuffer.md, "EXR files").
//
// Channels: N.X N.Y N.Z (unit world-space normal, 0 on background), A (coverage), intensity (Lambert
// saturate(dot(N, L)) with the light below), uv.U uv.V (surface UV). Half samples by default: the raster
// G-buffer is RGBA16F, so half stores it exactly at half the size and decode time of float; float is there
// for producers with more precision. Header attributes: charcoal.gbuffer (profile version, "1"),
// charcoal.version (the software), charcoal.light (v3f, world-space direction towards the light the intensity
// was computed with), charcoal.normalSpace ("world"), and the standard worldToCamera and worldToNDC of the
// camera that rendered it (OpenEXR conventions: camera space left-handed with +z the view direction; NDC
// (0,0) top-left to (1,1) bottom-right of the display window).
#pragma once

#include "charcoal/params.h"
#include "charcoal/version.h"
#include "offline/io/exr_writer.h"
#include "offline/raster/camera.h"
#include "offline/render/offline_renderer.h"

#include <ImathMatrix.h>

#include <filesystem>

namespace charcoal::exr {

inline constexpr const char* kProfileAttribute = "charcoal.gbuffer";
inline constexpr const char* kProfileVersion = "1";
inline constexpr const char* kVersionAttribute = "charcoal.version";
inline constexpr const char* kLightAttribute = "charcoal.light";
inline constexpr const char* kNormalSpaceAttribute = "charcoal.normalSpace";

struct GBufferExrOptions {
    io::SampleType sampleType = io::SampleType::Half; // Half or Float
    Imf::Compression compression = Imf::ZIP_COMPRESSION;
    int threads = 0; // OpenEXR encoding threads
};

// The camera's worldToCamera and worldToNDC in OpenEXR's conventions (row vectors, p' = p * M).
Imath::M44f exrWorldToCamera(const raster::Camera& camera);
Imath::M44f exrWorldToNDC(const raster::Camera& camera);

// Writes exactly `path` (wrap in writeAtomically). Throws charcoal::Error naming the file on failure.
void writeGBufferExr(const std::filesystem::path& path, const render::HostGBuffer& gbuffer,
                     const raster::Camera& camera, Vec3 light, const GBufferExrOptions& options);

} // namespace charcoal::exr
