#include "offline/exr/charcoal_profile.h"

#include "charcoal/error.h"
#include "charcoal/version.h"
#include "offline/raster/paper_follow.h"
#include "offline/raster/raster_pass.h"

#include <ImfStandardAttributes.h>
#include <ImfStringAttribute.h>
#include <ImfVecAttribute.h>

namespace charcoal::exr {
namespace {

// Half samples are exact only while the raster G-buffer is half: revisit the default if it ever widens.
static_assert(raster::kNormalCoverageFormat == VK_FORMAT_R16G16B16A16_SFLOAT &&
                  raster::kIntensityUvFormat == VK_FORMAT_R16G16B16A16_SFLOAT,
              "the charcoal profile's half samples assume an RGBA16F raster G-buffer");

// glm and Imath agree on memory order here: glm's m[column][row] of the column-vector matrix is Imath's
// m[row][column] of the row-vector one.
Imath::M44f toImath(const glm::mat4& m) {
    Imath::M44f out;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            out[i][j] = m[i][j];
    return out;
}

} // namespace

Imath::M44f exrWorldToCamera(const raster::Camera& camera) {
    // Our view space is right-handed looking down -z; OpenEXR's camera space looks down +z.
    glm::mat4 flipZ(1.0f);
    flipZ[2][2] = -1.0f;
    return toImath(flipZ * camera.view);
}

Imath::M44f exrWorldToNDC(const raster::Camera& camera) {
    return toImath(raster::worldToNdc(camera)); // OpenEXR's NDC is ours: (0, 0) top-left, (1, 1) bottom-right
}

void writeGBufferExr(const std::filesystem::path& path, const render::HostGBuffer& gbuffer,
                     const raster::Camera& camera, Vec3 light, const GBufferExrOptions& options) {
    Imf::Header header = io::outputHeader(int(gbuffer.width), int(gbuffer.height), options.compression);
    header.insert(kProfileAttribute, Imf::StringAttribute(kProfileVersion));
    header.insert(kVersionAttribute, Imf::StringAttribute(versionString()));
    header.insert(kLightAttribute, Imf::V3fAttribute(Imath::V3f(light.x, light.y, light.z)));
    header.insert(kNormalSpaceAttribute, Imf::StringAttribute("world"));
    Imf::addWorldToCamera(header, exrWorldToCamera(camera));
    Imf::addWorldToNDC(header, exrWorldToNDC(camera));

    const size_t xStride = 4 * sizeof(float), yStride = xStride * gbuffer.width;
    auto channel = [&](const char* name, const std::vector<float>& image, int component) {
        return io::OutputChannel{name,
                                 options.sampleType,
                                 io::SampleType::Float,
                                 reinterpret_cast<const char*>(image.data() + component),
                                 xStride,
                                 yStride};
    };
    std::vector<io::OutputChannel> channels = {
        channel("N.X", gbuffer.normalCoverage, 0),    channel("N.Y", gbuffer.normalCoverage, 1),
        channel("N.Z", gbuffer.normalCoverage, 2),    channel("A", gbuffer.normalCoverage, 3),
        channel("intensity", gbuffer.intensityUv, 0), channel("uv.U", gbuffer.intensityUv, 1),
        channel("uv.V", gbuffer.intensityUv, 2),
    };
    // The view depth, always as float: half's 11 bits would step a receding floor into visible contours.
    if (gbuffer.hasViewDepth) {
        io::OutputChannel z = channel("Z", gbuffer.intensityUv, 3);
        z.fileType = io::SampleType::Float;
        channels.push_back(z);
    }
    io::writeExr(path, header, std::span<const io::OutputChannel>(channels), options.threads);
}

} // namespace charcoal::exr
