#include "passes/output_encoding.h"

#include "passes/input_formats.h"

#include "shaders/shared/output_encoding.h"

#include <string>

namespace charcoal::passes {
namespace {

constexpr const char* kColorSpacesWritten =
    "the pass writes VK_COLOR_SPACE_SRGB_NONLINEAR_KHR (SDR), VK_COLOR_SPACE_EXTENDED_SRGB_LINEAR_EXT "
    "(scRGB, on R16G16B16A16_SFLOAT) and VK_COLOR_SPACE_HDR10_ST2084_EXT (HDR10, on "
    "A2B10G10R10_UNORM_PACK32)";

// The one format each HDR colour space is written to, and why no other will do.
void requireFormat(VkColorSpaceKHR colorSpace, VkFormat format, VkFormat expected, const char* why) {
    if (format == expected) return;
    throw Error("ContextCreateInfo::outputColorSpace " + colorSpaceName(colorSpace) + " needs outputFormat " +
                formatName(expected) + " (" + why + "), but outputFormat is " + formatName(format));
}

} // namespace

std::string colorSpaceName(VkColorSpaceKHR colorSpace) {
    switch (colorSpace) {
    case VK_COLOR_SPACE_SRGB_NONLINEAR_KHR:
        return "VK_COLOR_SPACE_SRGB_NONLINEAR_KHR";
    case VK_COLOR_SPACE_EXTENDED_SRGB_LINEAR_EXT:
        return "VK_COLOR_SPACE_EXTENDED_SRGB_LINEAR_EXT";
    case VK_COLOR_SPACE_HDR10_ST2084_EXT:
        return "VK_COLOR_SPACE_HDR10_ST2084_EXT";
    default:
        return "VkColorSpaceKHR " + std::to_string(int64_t(colorSpace));
    }
}

uint32_t outputEncoding(VkFormat format, VkColorSpaceKHR colorSpace) {
    switch (colorSpace) {
    case VK_COLOR_SPACE_SRGB_NONLINEAR_KHR: {
        // An SRGB format's hardware encode, or a float target, takes linear values; UNORM the sRGB code.
        FormatKind kind = describeFormat(format).kind;
        return kind == FormatKind::Srgb || kind == FormatKind::Float ? shader::kOutputLinear
                                                                     : shader::kOutputDisplayReferred;
    }
    case VK_COLOR_SPACE_EXTENDED_SRGB_LINEAR_EXT:
        requireFormat(colorSpace, format, VK_FORMAT_R16G16B16A16_SFLOAT,
                      "scRGB values go above 1 and below 0, which only a float format holds");
        return shader::kOutputLinear;
    case VK_COLOR_SPACE_HDR10_ST2084_EXT:
        requireFormat(colorSpace, format, VK_FORMAT_A2B10G10R10_UNORM_PACK32,
                      "HDR10 is 10-bit PQ code values; fewer bits band visibly");
        return shader::kOutputPq;
    default:
        throw Error("ContextCreateInfo::outputColorSpace is " + colorSpaceName(colorSpace) + ": " +
                    kColorSpacesWritten);
    }
}

void checkPaperWhite(const FrameInfo& frame, VkFormat format, VkColorSpaceKHR colorSpace) {
    const bool hdr10 = colorSpace == VK_COLOR_SPACE_HDR10_ST2084_EXT;
    if (frame.paperWhiteNits != 0.0f && !(frame.paperWhiteNits > 0.0f && frame.paperWhiteNits <= 10000.0f))
        throw Error("FrameInfo::paperWhiteNits is " + std::to_string(frame.paperWhiteNits) +
                    ": expected 0 (SDR) or a luminance in (0, 10000] nits");
    if (hdr10 && frame.paperWhiteNits == 0.0f)
        throw Error("FrameInfo::paperWhiteNits is 0 but the Context's outputColorSpace is "
                    "VK_COLOR_SPACE_HDR10_ST2084_EXT: PQ encodes absolute luminance, so give bare paper's in "
                    "nits (203 is the ITU-R BT.2408 reference white; the display's paper-white setting)");
    if (hdr10 && frame.params.layer != OutputLayer::Drawing)
        throw Error("FrameInfo::params.layer is an ink layer but the Context's outputColorSpace is "
                    "VK_COLOR_SPACE_HDR10_ST2084_EXT: the ink layer's alpha composites display-referred or "
                    "linear values, and no alpha is right over PQ code values; draw the ink layer into an "
                    "SDR or scRGB target and encode the composite");
    if (frame.paperWhiteNits != 0.0f && !hdr10 && format != VK_FORMAT_R16G16B16A16_SFLOAT)
        throw Error(std::string("FrameInfo::paperWhiteNits is set but the Context's outputFormat is ") +
                    formatName(format) +
                    ": a paper white in nits needs an R16G16B16A16_SFLOAT (scRGB) target, or "
                    "A2B10G10R10_UNORM_PACK32 with ContextCreateInfo::outputColorSpace "
                    "VK_COLOR_SPACE_HDR10_ST2084_EXT (HDR10, PQ); leave it 0 for SDR");
}

} // namespace charcoal::passes
