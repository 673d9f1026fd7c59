// Which formats the pass accepts in each role, and the checks record() runs on a frame's images before it
// records anything. The tables here are the ones docs/integration.md prints.
#pragma once

#include "charcoal/charcoal.h"

#include <span>
#include <string>

namespace charcoal::passes {

enum class FormatKind { Float, Snorm, Unorm, Srgb, Depth, Unsupported };

struct FormatInfo {
    FormatKind kind = FormatKind::Unsupported;
    uint32_t channels = 0;
};

FormatInfo describeFormat(VkFormat format);
const char* formatName(VkFormat format);

// Output formats (what the pass writes into each: passes/output_encoding.h).
std::span<const VkFormat> outputFormats();

// Throws charcoal::Error naming the field (`owner`.normalEncoding, say "ContextCreateInfo::layouts[1]")
// when the layout could not describe any G-buffer: an enum out of its range, or a reference past four
// images of four channels.
void checkLayout(const GBufferLayout& layout, const std::string& owner);
// Throws charcoal::Error naming the image ("gbuffer.images[1]", "output") and what is wrong with it.
void checkGBuffer(const GBufferInput& gbuffer);
// FrameInfo::inputOffset and outputOffset: non-negative, below 65536, and with the extent inside every image
// that declares its extent.
void checkRectangles(const FrameInfo& frame);
void checkOutput(const OutputImage& output, VkFormat contextFormat);

// The aspects a barrier on an image of this format must name (depth, or depth and stencil).
VkImageAspectFlags barrierAspects(VkFormat format);

} // namespace charcoal::passes
