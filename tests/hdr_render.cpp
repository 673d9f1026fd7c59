#include "hdr_render.h"

#include "engine_frame.h"

#include <glm/gtc/packing.hpp>

#include <cstring>

namespace charcoal::testing {
namespace {

// RGBA16F texels, four halves each.
std::vector<uint8_t> halves(const std::vector<HdrTexel>& gbuffer, bool normalImage) {
    std::vector<uint8_t> bytes(gbuffer.size() * 8);
    for (size_t p = 0; p < gbuffer.size(); ++p) {
        const HdrTexel& t = gbuffer[p];
        const float values[4] = {normalImage ? 0.0f : t.intensity, normalImage ? 0.0f : t.u,
                                 normalImage ? 1.0f : t.v, normalImage ? t.coverage : 0.0f};
        for (int c = 0; c < 4; ++c) {
            uint16_t h = glm::packHalf1x16(values[c]);
            std::memcpy(&bytes[p * 8 + c * 2], &h, 2);
        }
    }
    return bytes;
}

} // namespace

std::vector<uint8_t> drawForHdr(offline::HeadlessDevice& device, const std::vector<HdrTexel>& gbuffer,
                                const HdrTarget& target, const Params& params, float paperWhiteNits,
                                const std::function<void(FrameInfo&)>& adjust) {
    EngineImage normals = createEngineImage(device, VK_FORMAT_R16G16B16A16_SFLOAT, kHdrExtent, kInputUsage);
    EngineImage surface = createEngineImage(device, VK_FORMAT_R16G16B16A16_SFLOAT, kHdrExtent, kInputUsage);
    uploadTexels(device, normals, halves(gbuffer, true));
    uploadTexels(device, surface, halves(gbuffer, false));
    EngineImage output = createEngineImage(device, target.format, kHdrExtent, kOutputUsage);
    {
        ContextCreateInfo info = contextInfoFor(device, kHdrExtent, target.format);
        info.outputColorSpace = target.colorSpace;
        info.params = params;
        Context context(info);
        offline::submitAndWait(device, [&](VkCommandBuffer cmd) {
            FrameInfo f;
            f.commandBuffer = cmd;
            f.gbuffer.images[0] = asInput(normals, imageStates::copyDestination);
            f.gbuffer.images[1] = asInput(surface, imageStates::copyDestination);
            f.output = asReadbackOutput(output);
            f.extent = kHdrExtent;
            f.params = params;
            f.paperWhiteNits = paperWhiteNits;
            if (adjust) adjust(f);
            context.record(f);
        });
    }
    std::vector<uint8_t> texels = readTexels(device, output, target.bytesPerTexel);
    destroyEngineImage(device, normals);
    destroyEngineImage(device, surface);
    destroyEngineImage(device, output);
    return texels;
}

Rgb halfTexel(const std::vector<uint8_t>& texels, size_t pixel) {
    uint16_t h[3];
    std::memcpy(h, &texels[pixel * 8], sizeof(h));
    return {glm::unpackHalf1x16(h[0]), glm::unpackHalf1x16(h[1]), glm::unpackHalf1x16(h[2])};
}

Codes10 codes10Texel(const std::vector<uint8_t>& texels, size_t pixel) {
    uint32_t packed;
    std::memcpy(&packed, &texels[pixel * 4], 4);
    return {packed & 0x3ffu, (packed >> 10) & 0x3ffu, (packed >> 20) & 0x3ffu}; // A2B10G10R10: R lowest
}

} // namespace charcoal::testing
