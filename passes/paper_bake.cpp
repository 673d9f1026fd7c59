#include "passes/paper_bake.h"

#include "charcoal/error.h"

#include "shaders/paper_bake.frag.h"
#include "shaders/shared/paper_params.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <string>

namespace charcoal::passes {
namespace {

using shader::PaperPushConstants;
static_assert(sizeof(PaperPushConstants) == 64);

// The shade in R32F, so the charcoal pass sees the very float it would have computed itself; the height in
// R16F, plenty for a threshold.
constexpr VkFormat kPaperFormats[] = {VK_FORMAT_R32_SFLOAT, VK_FORMAT_R16_SFLOAT};

} // namespace

void checkPaperMotion(const PaperMotion& motion) {
    for (float v : {motion.offset.x, motion.offset.y})
        if (!(std::abs(v) <= kMaxPaperOffset))
            throw Error("FrameInfo::paperMotion.offset is (" + std::to_string(motion.offset.x) + ", " +
                        std::to_string(motion.offset.y) + "): each must be finite, within +-" +
                        std::to_string(int(kMaxPaperOffset)) + " pixels");
    if (!(motion.zoom >= 1.0f / kMaxPaperZoom && motion.zoom <= kMaxPaperZoom))
        throw Error("FrameInfo::paperMotion.zoom is " + std::to_string(motion.zoom) +
                    ": expected a magnification within 2^-20..2^20 (1: the page as it is)");
    if (!(std::abs(motion.roll) <= kMaxPaperRoll))
        throw Error("FrameInfo::paperMotion.roll is " + std::to_string(motion.roll) +
                    ": expected a finite angle in radians within +-" + std::to_string(int(kMaxPaperRoll)));
}

PaperBakeKey paperBakeKey(const Params& params, VkExtent2D extent, const PaperMotion& motion) {
    return {
        extent, params.paperScale, params.paperLight, params.paperRelief, params.seed, params.paperPattern,
        motion};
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
    const PaperMotion& motion = key.motion;
    pc.height = glm::vec4(textures.paperHeight.mean, 1.0f / textures.paperHeight.deviation, motion.offset.x,
                          motion.offset.y);
    // Computed here, once, so every driver turns the page by the same cosine and sine.
    const bool plain = motion.zoom == 1.0f && motion.roll == 0.0f;
    pc.motion =
        glm::vec4(std::log2(motion.zoom), std::cos(motion.roll), std::sin(motion.roll), plain ? 1.0f : 0.0f);
    const VkDescriptorImageInfo normals{textures.repeatSampler, textures.paperNormals.view,
                                        VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    core::recordBake(device, paper.bake, cmd, key.extent, {&normals, 1}, &pc, slot);
    paper.baked = key;
}

} // namespace charcoal::passes
