#include "passes/paper_bake.h"

#include "core/barriers.h"

#include "shaders/paper_bake.frag.h"
#include "shaders/shared/paper_params.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace charcoal::passes {
namespace {

using shader::PaperPushConstants;
static_assert(sizeof(PaperPushConstants) == 32);

constexpr VkFormat kPaperFormat = VK_FORMAT_R32_SFLOAT;

} // namespace

PaperBakeKey paperBakeKey(const Params& params, VkExtent2D extent) {
    return {extent, params.paperScale, params.paperLight, params.paperRelief, params.seed};
}

PaperBake createPaperBake(const core::Device& device, VkExtent2D maxExtent, uint32_t framesInFlight,
                          bool pushDescriptors) {
    PaperBake bake;
    try {
        core::ImageDesc desc;
        desc.extent = maxExtent;
        desc.format = kPaperFormat;
        desc.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
        bake.image = core::createImage(device, desc);
        bake.pass = core::createFullscreenPass(
            device, {shader::kPaperBindingCount, sizeof(PaperPushConstants), framesInFlight, pushDescriptors});
        bake.pipeline = core::createFullscreenPipeline(device, bake.pass, paper_bake_frag_spirv, kPaperFormat);
    } catch (...) {
        destroyPaperBake(device, bake);
        throw;
    }
    return bake;
}

void destroyPaperBake(const core::Device& device, PaperBake& bake) {
    if (bake.pipeline) device.vk.vkDestroyPipeline(device.device, bake.pipeline, device.allocator);
    core::destroyFullscreenPass(device, bake.pass);
    core::destroyImage(device, bake.image);
    bake = {};
}

void updatePaperBake(const core::Device& device, PaperBake& bake, VkCommandBuffer cmd, uint32_t slot,
                     const PaperBakeKey& key, VkImageView paperNormals, VkSampler sampler) {
    if (bake.baked == key) return;
    // Earlier frames may still be reading the image: wait for their fragment reads before writing it.
    const ImageState previous = bake.baked ? imageStates::fragmentShaderSampled : imageStates::discard;
    VkImageMemoryBarrier2 toWrite = core::imageBarrier(bake.image.image, previous, imageStates::colorAttachmentWritten);
    core::pipelineBarrier(device, cmd, {&toWrite, 1});

    const glm::vec3 light = glm::normalize(glm::vec3(key.light.x, key.light.y, key.light.z));
    PaperPushConstants pc{};
    pc.light = glm::vec4(light, key.relief);
    pc.frame = glm::vec4(key.scale, float(key.extent.width), float(key.extent.height), 0.0f);
    const VkDescriptorImageInfo normals{sampler, paperNormals, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    core::recordFullscreenDraw(device, cmd, bake.pass, {bake.pipeline, bake.image.view, key.extent, {&normals, 1}, &pc, slot});

    VkImageMemoryBarrier2 toRead =
        core::imageBarrier(bake.image.image, imageStates::colorAttachmentWritten, imageStates::fragmentShaderSampled);
    core::pipelineBarrier(device, cmd, {&toRead, 1});
    bake.baked = key;
}

} // namespace charcoal::passes
