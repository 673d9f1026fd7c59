#include "passes/drawing_uniforms.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <numbers>

namespace charcoal::passes {
namespace {

using shader::DrawingUniforms;

// std140 rows of 16 bytes, in this order: the C++ view matches the GLSL block without padding rules.
static_assert(sizeof(DrawingUniforms) == 9 * 16);
static_assert(offsetof(DrawingUniforms, key) == 0 && offsetof(DrawingUniforms, keyPoints) == 16 &&
              offsetof(DrawingUniforms, lines) == 32 && offsetof(DrawingUniforms, lineShape) == 48 &&
              offsetof(DrawingUniforms, marks) == 64 && offsetof(DrawingUniforms, hand) == 80 &&
              offsetof(DrawingUniforms, ground) == 96 && offsetof(DrawingUniforms, page) == 112 &&
              offsetof(DrawingUniforms, geometry) == 128);

// The angle between two normals past which a crease is drawn: a box's edge (90) and a bevelled one's
// facets (45 and less between neighbours 2 px apart) yes, a smooth sphere's neighbours no.
constexpr float kCreaseDegrees = 40.0f;
// The step back, relative to the depth, that makes an occluding contour where the inverse depth also bends:
// a hand's width in front of a wall at arm's length.
constexpr float kContourDepthStep = 0.04f;

float radians(float degrees) {
    return degrees * std::numbers::pi_v<float> / 180.0f;
}

} // namespace

DrawingUniforms packDrawingUniforms(const FrameInfo& frame) {
    const Params& p = frame.params;
    // Sizes are in pixels of a 1080-line image: they scale with the output, as the grain and paper do.
    const float scale = float(frame.extent.height) / 1080.0f;
    DrawingUniforms u{};
    u.key = glm::vec4(std::exp2(p.exposure), 1.0f / p.keyGamma, p.key == KeyMode::Auto ? 1.0f : 0.0f,
                      p.formShadows);
    u.keyPoints = glm::vec4(p.blackPoint, 1.0f / (p.whitePoint - p.blackPoint), p.whitePoint, 0.0f);
    // The line's outer taps reach whole pixels out (lines.glsl), fixed for the frame: a reach that changed
    // with the tone would step them a pixel out and back as the surface moves. The width between whole
    // pixels is how much of that band a line in the darks fills.
    const float width = p.lineWidth * scale;
    const float reach = std::max(2.0f, std::round(width));
    u.lines = glm::vec4(p.lineWeight, reach, std::max(width / reach, 0.25f), p.lineBreaks);
    u.lineShape =
        glm::vec4(p.lineWobble * scale, p.creases, std::cos(radians(kCreaseDegrees)), kContourDepthStep);
    u.marks = glm::vec4(p.marks, p.strokeSpacing * scale, 0.5f * p.strokeLength * scale, p.strokeFollow);
    u.hand = glm::vec4(std::cos(radians(p.strokeAngle)), std::sin(radians(p.strokeAngle)),
                       radians(p.strokeJitter), scale);
    u.ground = glm::vec4(p.groundLift, p.focus, 1.0f / p.focusRange, p.groundTone);
    u.page =
        glm::vec4(p.paperEmboss, p.tooth, p.paperPattern == PaperPattern::Laid ? 1.0f : 0.0f, p.vignette);
    u.geometry =
        glm::vec4(p.contact * shader::kContactDarkness, p.strokePlanes, p.strokeWrap, p.groundShadow);
    return u;
}

DrawingBuffer createDrawingBuffer(const core::Device& device, uint32_t slots) {
    DrawingBuffer b;
    const VkDeviceSize alignment = std::max<VkDeviceSize>(device.limits.minUniformBufferOffsetAlignment, 16);
    b.stride = (sizeof(DrawingUniforms) + alignment - 1) / alignment * alignment;
    b.buffer = core::createBuffer(device, b.stride * slots, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                  core::MemoryUse::Upload);
    return b;
}

void destroyDrawingBuffer(const core::Device& device, DrawingBuffer& b) {
    core::destroyBuffer(device, b.buffer);
    b.stride = 0;
}

VkDescriptorBufferInfo writeDrawingUniforms(const core::Device& device, const DrawingBuffer& b, uint32_t slot,
                                            const DrawingUniforms& uniforms) {
    const VkDeviceSize offset = b.stride * slot;
    std::memcpy(static_cast<char*>(b.buffer.mapped) + offset, &uniforms, sizeof(uniforms));
    core::flushBuffer(device, b.buffer);
    return {b.buffer.buffer, offset, sizeof(uniforms)};
}

} // namespace charcoal::passes
