#include "passes/paper_bake.h"

#include "shaders/paper_bake.frag.h"
#include "shaders/shared/paper_params.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace charcoal::passes {
namespace {

using shader::PaperPushConstants;
static_assert(sizeof(PaperPushConstants) == 48);

// The shade in R32F, so the charcoal pass sees the very float it would have computed itself; the height in
// R16F, plenty for a threshold.
constexpr VkFormat kPaperFormats[] = {VK_FORMAT_R32_SFLOAT, VK_FORMAT_R16_SFLOAT};

} // namespace

PaperBakeKey paperBakeKey(const Params& params, VkExtent2D extent, Vec2 offset) {
    return {extent, params.paperScale, params.paperLight, params.paperRelief, params.seed, offset};
}

PaperBake createPaperBake(const core::Device& device, VkExtent2D maxExtent, uint32_t framesInFlight,
                          bool pushDescriptors) {
    PaperBake paper;
    paper.bake = core::createBakedImage(
        device, maxExtent, kPaperFormats, paper_bake_frag_spirv,
        {shader::kPaperBindingCount, sizeof(PaperPushConstants), framesInFlight, pushDescriptors});
    return paper;
}

void destroyPaperBake(const core::Device& device, PaperBake& paper) {
    core::destroyBakedImage(device, paper.bake);
    paper.baked.reset();
}

void updatePaperBake(const core::Device& device, PaperBake& paper, VkCommandBuffer cmd, uint32_t slot,
                     const PaperBakeKey& key, const textures::TextureSet& textures) {
    if (paper.baked == key) return;
    const glm::vec3 light = glm::normalize(glm::vec3(key.light.x, key.light.y, key.light.z));
    PaperPushConstants pc{};
    pc.light = glm::vec4(light, key.relief);
    pc.frame = glm::vec4(key.scale, float(key.extent.width), float(key.extent.height), 0.0f);
    pc.height = glm::vec4(textures.paperHeight.mean, 1.0f / textures.paperHeight.deviation, key.offset.x,
                          key.offset.y);
    const VkDescriptorImageInfo normals{textures.repeatSampler, textures.paperNormals.view,
                                        VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    core::recordBake(device, paper.bake, cmd, key.extent, {&normals, 1}, &pc, slot);
    paper.baked = key;
}

} // namespace charcoal::passes
