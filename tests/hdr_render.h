// The HDR output tests' one drawing (test_hdr_output.cpp, test_hdr10_output.cpp): a small G-buffer of the
// default layout, given texel by texel, drawn into a target of any output format and colour space, and the
// target's texels read back.
#pragma once

#include "charcoal/charcoal.h"
#include "offline/device/headless_device.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace charcoal::testing {

inline constexpr VkExtent2D kHdrExtent{16, 16};

// One texel of the default GBufferLayout: image 0 the normal and coverage, image 1 intensity and UV.
struct HdrTexel {
    float coverage = 0.0f;
    float intensity = 0.0f;
    float u = 0.0f, v = 0.0f;
};

struct HdrTarget {
    VkFormat format = VK_FORMAT_R16G16B16A16_SFLOAT;
    VkColorSpaceKHR colorSpace = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
    size_t bytesPerTexel = 8;
};

// Draws kHdrExtent texels (row by row; the normal faces the viewer) into a fresh target and returns its
// texels, tightly packed. `adjust` may change the frame before it is recorded.
std::vector<uint8_t> drawForHdr(offline::HeadlessDevice& device, const std::vector<HdrTexel>& gbuffer,
                                const HdrTarget& target, const Params& params, float paperWhiteNits,
                                const std::function<void(FrameInfo&)>& adjust = {});

// The red, green and blue of an RGBA16F texel, and the 10-bit codes of an A2B10G10R10 one.
struct Rgb {
    float r, g, b;
};
Rgb halfTexel(const std::vector<uint8_t>& texels, size_t pixel);
struct Codes10 {
    uint32_t r, g, b;
};
Codes10 codes10Texel(const std::vector<uint8_t>& texels, size_t pixel);

} // namespace charcoal::testing
