#include "passes/input_formats.h"

#include "passes/charcoal_descriptors.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace charcoal::passes {

namespace {

constexpr std::array<VkFormat, 6> kOutputFormats = {
    VK_FORMAT_R8G8B8A8_UNORM,           VK_FORMAT_R8G8B8A8_SRGB,
    VK_FORMAT_B8G8R8A8_UNORM,           VK_FORMAT_B8G8R8A8_SRGB,
    VK_FORMAT_A2B10G10R10_UNORM_PACK32, VK_FORMAT_R16G16B16A16_SFLOAT,
};

std::string imageName(uint32_t index) {
    return "gbuffer.images[" + std::to_string(index) + "]";
}

const char* layoutName(VkImageLayout layout) {
    switch (layout) {
    case VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL:
        return "VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL";
    case VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL:
        return "VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL";
    case VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL:
        return "VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL";
    case VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL:
        return "VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL";
    case VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL:
        return "VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL";
    case VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL:
        return "VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL";
    case VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL:
        return "VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL";
    case VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL:
        return "VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL";
    default:
        return "a layout";
    }
}

// A state the pass transitions an image from or to must be one its usage allows: better refused here by
// name than reported later by the validation layers, or not at all without them.
void requireLayoutUsage(const std::string& name, const ImageState& state, VkImageUsageFlags usage) {
    VkImageUsageFlags needed = 0;
    const char* neededName = "";
    switch (state.layout) {
    case VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL:
        needed = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_INPUT_ATTACHMENT_BIT;
        neededName = "VK_IMAGE_USAGE_SAMPLED_BIT";
        break;
    case VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL:
        needed = VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
        neededName = "VK_IMAGE_USAGE_TRANSFER_SRC_BIT";
        break;
    case VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL:
        needed = VK_IMAGE_USAGE_TRANSFER_DST_BIT;
        neededName = "VK_IMAGE_USAGE_TRANSFER_DST_BIT";
        break;
    case VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL:
        needed = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
        neededName = "VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT";
        break;
    case VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL:
    case VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL:
        needed = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
        neededName = "VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT";
        break;
    default:
        return;
    }
    if (!(usage & needed))
        throw Error(name + " has layout " + layoutName(state.layout) + ", which needs " + neededName +
                    " in the image's usage");
}

bool isDepthLayout(VkImageLayout layout) {
    return layout == VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL ||
           layout == VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL ||
           layout == VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL ||
           layout == VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL;
}

// A depth image in a colour layout (or a colour image in a depth one) is usually InputImage's default left
// in place: the message gives the state to set, which the usage check below could only hint at.
void requireAspectLayout(const std::string& name, const ImageState& state, VkFormat format, bool depth) {
    if (depth && state.layout == VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL)
        throw Error(name +
                    " has layout VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL (InputImage's colour default), "
                    "which no depth image can be in, and this one has format " +
                    formatName(format) + ": set " + name +
                    " = charcoal::imageStates::depthAttachmentWritten if a depth pass just "
                    "wrote it, or the state your renderer leaves it in");
    if (!depth && isDepthLayout(state.layout))
        throw Error(name + " has layout " + layoutName(state.layout) +
                    ", a depth layout, but the image has "
                    "colour format " +
                    formatName(format) + ": set " + name +
                    " = charcoal::imageStates::colorAttachmentWritten if a G-buffer pass just wrote it, or "
                    "the state your renderer leaves it in");
}

void requireHandles(const std::string& name, const InputImage& image, bool depth = false) {
    if (!image.image || !image.view) throw Error(name + " needs both an image and a view");
    if (!(image.usage & VK_IMAGE_USAGE_SAMPLED_BIT))
        throw Error(name + " (" + formatName(image.format) +
                    ") lacks VK_IMAGE_USAGE_SAMPLED_BIT in its usage");
    requireAspectLayout(name + ".before", image.before, image.format, depth);
    requireAspectLayout(name + ".after", image.after, image.format, depth);
    requireLayoutUsage(name + ".before", image.before, image.usage);
    requireLayoutUsage(name + ".after", image.after, image.usage);
}

// A value of `count` channels at `ref` must lie inside a declared image that has that many channels.
void requireChannels(const GBufferInput& g, const char* role, ChannelRef ref, uint32_t count) {
    if (ref.image >= g.imageCount)
        throw Error(std::string("gbuffer.") + role + " refers to image " + std::to_string(ref.image) +
                    " but only " + std::to_string(g.imageCount) + " images are given");
    FormatInfo info = describeFormat(g.images[ref.image].format);
    // Written so a huge channel number cannot wrap around the sum and pass.
    if (ref.channel >= info.channels || count > info.channels - ref.channel)
        throw Error(std::string("gbuffer.") + role + " needs " + std::to_string(count) +
                    " channel(s) from channel " + std::to_string(ref.channel) + " of " +
                    imageName(ref.image) + ", whose format " + formatName(g.images[ref.image].format) +
                    " has " + std::to_string(info.channels));
}

// A value that is not in [0, 1] (a position, a view depth) needs a float format: `formats` names them,
// `why` says what the value is.
void requireFloatFormat(const GBufferInput& g, const char* role, ChannelRef ref, const char* formats,
                        const char* why) {
    if (describeFormat(g.images[ref.image].format).kind != FormatKind::Float)
        throw Error(std::string("gbuffer.") + role + " is in " + imageName(ref.image) + " of format " +
                    formatName(g.images[ref.image].format) + ", expected a float format (" + formats +
                    "): " + why);
}

// An enum of `owner` (say "gbuffer") within its values (0 to `last`).
template <typename Enum>
void requireEnum(const std::string& owner, const char* field, Enum value, Enum last, const char* expected) {
    if (uint32_t(value) > uint32_t(last))
        throw Error(owner + "." + field + " is " + std::to_string(uint32_t(value)) + ": expected " +
                    expected);
}

// A reference that can name `count` channels of some G-buffer image: whichever images a frame brings.
void requireReference(const std::string& owner, const char* role, ChannelRef ref, uint32_t count) {
    if (ref.image >= kMaxGBufferImages)
        throw Error(owner + "." + role + " refers to image " + std::to_string(ref.image) +
                    ": expected 0 to " + std::to_string(kMaxGBufferImages - 1));
    if (ref.channel >= 4 || count > 4 - ref.channel)
        throw Error(owner + "." + role + " needs " + std::to_string(count) + " channel(s) from channel " +
                    std::to_string(ref.channel) + ": an image has at most 4 (channels 0 to 3)");
}

// View-space normals are lit by the light turned with worldToView: it must be finite and turn a direction
// into a direction (a rigid map's 3x3 part is a rotation; anything singular would send a NaN light).
void checkWorldToView(const float (&m)[16]) {
    for (int i = 0; i < 16; ++i)
        if (!std::isfinite(m[i]))
            throw Error("gbuffer.worldToView[" + std::to_string(i) + "] is " + std::to_string(m[i]) +
                        ": the matrix must be finite");
    // Column-major: the 3x3 part's columns are m[0..2], m[4..6], m[8..10].
    const double det = double(m[0]) * (double(m[5]) * m[10] - double(m[9]) * m[6]) -
                       double(m[4]) * (double(m[1]) * m[10] - double(m[9]) * m[2]) +
                       double(m[8]) * (double(m[1]) * m[6] - double(m[5]) * m[2]);
    if (!(std::abs(det) > 1e-6))
        throw Error("gbuffer.worldToView's rotation part has determinant " + std::to_string(det) +
                    ": expected the world-to-view transform (rigid, determinant 1) of the camera that drew "
                    "the view-space normals");
}

bool signedEncoding(NormalEncoding e) {
    return e == NormalEncoding::SignedXyz || e == NormalEncoding::SignedOctahedral;
}

} // namespace

FormatInfo describeFormat(VkFormat format) {
    switch (format) {
    case VK_FORMAT_R16G16B16A16_SFLOAT:
    case VK_FORMAT_R32G32B32A32_SFLOAT:
        return {FormatKind::Float, 4};
    case VK_FORMAT_R16G16_SFLOAT:
    case VK_FORMAT_R32G32_SFLOAT:
        return {FormatKind::Float, 2};
    case VK_FORMAT_R16_SFLOAT:
    case VK_FORMAT_R32_SFLOAT:
        return {FormatKind::Float, 1};
    case VK_FORMAT_R16G16B16A16_SNORM:
    case VK_FORMAT_R8G8B8A8_SNORM:
        return {FormatKind::Snorm, 4};
    case VK_FORMAT_R16G16_SNORM:
    case VK_FORMAT_R8G8_SNORM:
        return {FormatKind::Snorm, 2};
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_B8G8R8A8_UNORM:
    case VK_FORMAT_A2B10G10R10_UNORM_PACK32:
    case VK_FORMAT_R16G16B16A16_UNORM:
        return {FormatKind::Unorm, 4};
    case VK_FORMAT_R8G8_UNORM:
    case VK_FORMAT_R16G16_UNORM:
        return {FormatKind::Unorm, 2};
    case VK_FORMAT_R8_UNORM:
    case VK_FORMAT_R16_UNORM:
        return {FormatKind::Unorm, 1};
    case VK_FORMAT_R8G8B8A8_SRGB:
    case VK_FORMAT_B8G8R8A8_SRGB:
        return {FormatKind::Srgb, 4};
    case VK_FORMAT_D32_SFLOAT:
    case VK_FORMAT_D16_UNORM:
    case VK_FORMAT_D24_UNORM_S8_UINT:
    case VK_FORMAT_D32_SFLOAT_S8_UINT:
        return {FormatKind::Depth, 1};
    default:
        return {FormatKind::Unsupported, 0};
    }
}

const char* formatName(VkFormat format) {
    switch (format) {
#define CHARCOAL_FORMAT(name)                                                                                \
    case VK_FORMAT_##name:                                                                                   \
        return "VK_FORMAT_" #name;
        CHARCOAL_FORMAT(UNDEFINED)
        CHARCOAL_FORMAT(R16G16B16A16_SFLOAT)
        CHARCOAL_FORMAT(R32G32B32A32_SFLOAT)
        CHARCOAL_FORMAT(R16G16_SFLOAT)
        CHARCOAL_FORMAT(R32G32_SFLOAT)
        CHARCOAL_FORMAT(R16_SFLOAT)
        CHARCOAL_FORMAT(R32_SFLOAT)
        CHARCOAL_FORMAT(R16G16B16A16_SNORM)
        CHARCOAL_FORMAT(R8G8B8A8_SNORM)
        CHARCOAL_FORMAT(R16G16_SNORM)
        CHARCOAL_FORMAT(R8G8_SNORM)
        CHARCOAL_FORMAT(R8G8B8A8_UNORM)
        CHARCOAL_FORMAT(B8G8R8A8_UNORM)
        CHARCOAL_FORMAT(A2B10G10R10_UNORM_PACK32)
        CHARCOAL_FORMAT(R16G16B16A16_UNORM)
        CHARCOAL_FORMAT(R8G8_UNORM)
        CHARCOAL_FORMAT(R16G16_UNORM)
        CHARCOAL_FORMAT(R8_UNORM)
        CHARCOAL_FORMAT(R16_UNORM)
        CHARCOAL_FORMAT(R8G8B8A8_SRGB)
        CHARCOAL_FORMAT(B8G8R8A8_SRGB)
        CHARCOAL_FORMAT(D32_SFLOAT)
        CHARCOAL_FORMAT(D16_UNORM)
        CHARCOAL_FORMAT(D24_UNORM_S8_UINT)
        CHARCOAL_FORMAT(D32_SFLOAT_S8_UINT)
        CHARCOAL_FORMAT(R8G8B8_UNORM)
        CHARCOAL_FORMAT(R32G32B32_SFLOAT)
#undef CHARCOAL_FORMAT
    default:
        return "a VkFormat charcoal does not know";
    }
}

std::span<const VkFormat> outputFormats() {
    return kOutputFormats;
}

bool octahedral(NormalEncoding encoding) {
    return encoding == NormalEncoding::SignedOctahedral || encoding == NormalEncoding::UnormOctahedral;
}

void checkLayout(const GBufferLayout& layout, const std::string& owner) {
    // The enums first: an out-of-range value would reach the shader as a specialization constant none of
    // its branches expects (the layout is plain data, so a C caller can hand over anything).
    requireEnum(owner, "normalEncoding", layout.normalEncoding, NormalEncoding::UnormOctahedral,
                "a NormalEncoding, 0 to 3");
    requireEnum(owner, "coverageSource", layout.coverageSource, CoverageSource::DepthReversed,
                "a CoverageSource, 0 to 2");
    requireEnum(owner, "anchor", layout.anchor, GrainAnchor::Position,
                "a GrainAnchor, 0 (UV) or 1 (position)");
    // Then the references the pipeline reads, which are specialization constants too.
    requireReference(owner, "normal", layout.normal, octahedral(layout.normalEncoding) ? 2 : 3);
    if (layout.hasIntensity) requireReference(owner, "intensity", layout.intensity, 1);
    if (layout.anchor == GrainAnchor::Uv)
        requireReference(owner, "uv", layout.uv, 2);
    else
        requireReference(owner, "position", layout.position, 3);
    if (layout.coverageSource == CoverageSource::Channel)
        requireReference(owner, "coverage", layout.coverage, 1);
    if (layout.hasViewDepth) requireReference(owner, "viewDepth", layout.viewDepth, 1);
    if (layout.hasObjectId) requireReference(owner, "objectId", layout.objectId, 1);
    if (layout.hasGround) requireReference(owner, "ground", layout.ground, 1);
}

void checkGBuffer(const GBufferInput& g) {
    checkLayout(g, "gbuffer");
    requireEnum("gbuffer", "normalSpace", g.normalSpace, NormalSpace::View,
                "a NormalSpace, 0 (world) or 1 (view)");
    if (g.normalSpace == NormalSpace::View) checkWorldToView(g.worldToView);
    if (g.imageCount < 1 || g.imageCount > kMaxGBufferImages)
        throw Error("gbuffer.imageCount is " + std::to_string(g.imageCount) + ": expected 1 to " +
                    std::to_string(kMaxGBufferImages));
    for (uint32_t i = 0; i < g.imageCount; ++i) {
        requireHandles(imageName(i), g.images[i]);
        FormatKind kind = describeFormat(g.images[i].format).kind;
        if (kind == FormatKind::Unsupported || kind == FormatKind::Depth || kind == FormatKind::Srgb)
            throw Error(imageName(i) + " has format " + formatName(g.images[i].format) +
                        ", which is not a G-buffer colour format (see docs/integration.md for the table)");
    }
    requireChannels(g, "normal", g.normal, octahedral(g.normalEncoding) ? 2 : 3);
    FormatKind normalKind = describeFormat(g.images[g.normal.image].format).kind;
    bool signedStorage = normalKind == FormatKind::Float || normalKind == FormatKind::Snorm;
    if (signedEncoding(g.normalEncoding) != signedStorage)
        throw Error(std::string("gbuffer.normal is declared ") +
                    (signedEncoding(g.normalEncoding) ? "signed" : "unorm") + " but " +
                    imageName(g.normal.image) + " has format " + formatName(g.images[g.normal.image].format) +
                    ", which stores " + (signedStorage ? "signed" : "unsigned") +
                    " values: use the matching NormalEncoding");
    if (g.hasIntensity) requireChannels(g, "intensity", g.intensity, 1);
    if (g.anchor == GrainAnchor::Uv) {
        requireChannels(g, "uv", g.uv, 2);
    } else {
        requireChannels(g, "position", g.position, 3);
        requireFloatFormat(g, "position", g.position, "R16G16B16A16_SFLOAT, R32G32B32A32_SFLOAT",
                           "positions are not in [0, 1]");
    }
    if (g.hasViewDepth) {
        requireChannels(g, "viewDepth", g.viewDepth, 1);
        requireFloatFormat(g, "viewDepth", g.viewDepth, "R16_SFLOAT, R32_SFLOAT, or one with more channels",
                           "depths are not in [0, 1]");
    }
    if (g.hasObjectId) requireChannels(g, "objectId", g.objectId, 1);
    if (g.hasGround) requireChannels(g, "ground", g.ground, 1);
    if (g.coverageSource == CoverageSource::Channel) {
        requireChannels(g, "coverage", g.coverage, 1);
    } else {
        // The format before the states: the layout advice depends on the image really being a depth image.
        if (!g.depth.image || !g.depth.view) throw Error("gbuffer.depth needs both an image and a view");
        if (describeFormat(g.depth.format).kind != FormatKind::Depth)
            throw Error(
                std::string("gbuffer.depth has format ") + formatName(g.depth.format) +
                ", expected VK_FORMAT_D32_SFLOAT, D24_UNORM_S8_UINT, D32_SFLOAT_S8_UINT or D16_UNORM");
        requireHandles("gbuffer.depth", g.depth, true);
    }
}

namespace {

std::string offsetText(VkOffset2D o) {
    return std::to_string(o.x) + "," + std::to_string(o.y);
}

void requireInside(const std::string& offsetName, VkOffset2D offset, VkExtent2D extent,
                   const std::string& imageName, VkExtent2D imageExtent) {
    if (imageExtent.width == 0 && imageExtent.height == 0) return; // not declared
    if (uint64_t(offset.x) + extent.width > imageExtent.width ||
        uint64_t(offset.y) + extent.height > imageExtent.height)
        throw Error(offsetName + " " + offsetText(offset) + " + FrameInfo::extent " +
                    std::to_string(extent.width) + "x" + std::to_string(extent.height) + " exceeds " +
                    imageName + "'s extent " + std::to_string(imageExtent.width) + "x" +
                    std::to_string(imageExtent.height) +
                    ": the rectangle must lie inside every image it reads or writes");
}

void requireOffset(const std::string& name, VkOffset2D offset) {
    if (offset.x < 0 || offset.y < 0 || offset.x > 0xffff || offset.y > 0xffff)
        throw Error(name + " is " + offsetText(offset) + ": expected 0 to 65535 on each axis");
}

} // namespace

void checkRectangles(const FrameInfo& frame) {
    requireOffset("FrameInfo::inputOffset", frame.inputOffset);
    requireOffset("FrameInfo::outputOffset", frame.outputOffset);
    const GBufferInput& g = frame.gbuffer;
    for (uint32_t i = 0; i < g.imageCount; ++i)
        requireInside("FrameInfo::inputOffset", frame.inputOffset, frame.extent, imageName(i),
                      g.images[i].extent);
    if (usesDepth(g))
        requireInside("FrameInfo::inputOffset", frame.inputOffset, frame.extent, "gbuffer.depth",
                      g.depth.extent);
    requireInside("FrameInfo::outputOffset", frame.outputOffset, frame.extent, "output", frame.output.extent);
}

void checkOutput(const OutputImage& output, VkFormat contextFormat) {
    if (!output.image || !output.view) throw Error("output needs both an image and a view");
    // The pipeline was built for one attachment format; a view of another (a UNORM swapchain given to an
    // SRGB Context, say) would be undefined behaviour, not merely a wrong colour.
    if (output.format != contextFormat)
        throw Error(std::string("output has format ") + formatName(output.format) +
                    ", but the Context was created with outputFormat " + formatName(contextFormat) +
                    ": create one Context per output format");
    if (!(output.usage & VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT))
        throw Error(
            "output lacks VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT in its usage: the pass renders into it");
    requireLayoutUsage("output.before", output.before, output.usage);
    requireLayoutUsage("output.after", output.after, output.usage);
}

VkImageAspectFlags barrierAspects(VkFormat format) {
    switch (format) {
    case VK_FORMAT_D24_UNORM_S8_UINT:
    case VK_FORMAT_D32_SFLOAT_S8_UINT:
        return VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;
    case VK_FORMAT_D32_SFLOAT:
    case VK_FORMAT_D16_UNORM:
        return VK_IMAGE_ASPECT_DEPTH_BIT;
    default:
        return VK_IMAGE_ASPECT_COLOR_BIT;
    }
}

} // namespace charcoal::passes
