// A frame's Params as the drawing's uniform buffer (shaders/shared/drawing_params.h): the coherent model's
// layers, in the units the shaders take them (output pixels, radians, reciprocals), and the buffer that
// holds one copy per frame slot.
#pragma once

#include "charcoal/charcoal.h"
#include "core/resources.h"

#include "shaders/shared/drawing_params.h"

namespace charcoal::passes {

shader::DrawingUniforms packDrawingUniforms(const FrameInfo& frame);

// One DrawingUniforms per frame slot, host-visible and persistently mapped: record() writes its slot,
// which no submitted work still reads (the slot rule of charcoal.h), and the submission makes it visible.
struct DrawingBuffer {
    core::Buffer buffer;
    VkDeviceSize stride = 0; // sizeof(DrawingUniforms) rounded up to minUniformBufferOffsetAlignment
};

DrawingBuffer createDrawingBuffer(const core::Device& device, uint32_t slots);
void destroyDrawingBuffer(const core::Device& device, DrawingBuffer& buffer);
// Writes the slot's copy and returns its descriptor.
VkDescriptorBufferInfo writeDrawingUniforms(const core::Device& device, const DrawingBuffer& buffer,
                                            uint32_t slot, const shader::DrawingUniforms& uniforms);

} // namespace charcoal::passes
