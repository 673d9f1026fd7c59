// What the pass writes for a Context's output format and colour space (ContextCreateInfo::outputColorSpace),
// and the checks that refuse a pair, or a per-frame paper white, the output cannot carry. The colour maths
// itself is shaders/shared/output_encoding.h.
#pragma once

#include "charcoal/charcoal.h"

#include <string>

namespace charcoal::passes {

// The kOutput* value of shaders/shared/output_encoding.h for the output (the specialization constant).
// Throws Error naming the colour space and format when the pass does not write that colour space, or the
// format cannot hold it (HDR10 on anything but A2B10G10R10, scRGB on anything but RGBA16F).
uint32_t outputEncoding(VkFormat format, VkColorSpaceKHR colorSpace);

// FrameInfo::paperWhiteNits, and the output layer, against the Context's output. Throws Error by name.
void checkPaperWhite(const FrameInfo& frame, VkFormat format, VkColorSpaceKHR colorSpace);

// "VK_COLOR_SPACE_HDR10_ST2084_EXT"; a value the pass does not write is given as its number.
std::string colorSpaceName(VkColorSpaceKHR colorSpace);

} // namespace charcoal::passes
