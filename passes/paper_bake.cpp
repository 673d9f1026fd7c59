#include "passes/paper_bake.h"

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
    PaperBake paper;
    paper.bake = core::createBakedImage(
        device, maxExtent, kPaperFormat, paper_bake_frag_spirv,
        {shader::kPaperBindingCount, sizeof(PaperPushConstants), framesInFlight, pushDescriptors});
    return paper;
}

void destroyPaperBake(const core::Device& device, PaperBake& paper) {
    core::destroyBakedImage(device, paper.bake);
    paper.baked.reset();
}

void updatePaperBake(const core::Device& device, PaperBake& paper, VkCommandBuffer cmd, uint32_t slot,
                     const PaperBakeKey& key, VkImageView paperNormals, VkSampler sampler) {
    if (paper.baked == key) return;
    const glm::vec3 light = glm::normalize(glm::vec3(key.light.x, key.light.y, key.light.z));
    PaperPushConstants pc{};
    pc.light = glm::vec4(light, key.relief);
    pc.frame = glm::vec4(key.scale, float(key.extent.width), float(key.extent.height), 0.0f);
    const VkDescriptorImageInfo normals{sampler, paperNormals, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    core::recordBake(device, paper.bake, cmd, key.extent, {&normals, 1}, &pc, slot);
    paper.baked = key;
}

} // namespace charcoal::passes
