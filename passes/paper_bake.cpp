#include "passes/paper_bake.h"

#include "charcoal/error.h"

#include "shaders/paper_bake.frag.h"
#include "shaders/shared/paper_params.h"
#include "shaders/shared/r2_sequence.h"
#include "textures/noise_textures.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <string>

namespace charcoal::passes {
namespace {

using shader::PaperPushConstants;
static_assert(sizeof(PaperPushConstants) == 112);

// Both in R32F: the charcoal pass loads them as storage images, and R32F is the one-channel float format
// every device can load from storage (R16F, which held the height before, needs the format's support and
// shaderStorageImageExtendedFormats). The shade so the charcoal pass sees the very float it would have
// computed itself.
constexpr VkFormat kPaperFormats[] = {VK_FORMAT_R32_SFLOAT, VK_FORMAT_R32_SFLOAT};

// The moving page's two octaves (PaperPushConstants::turn, octave0, octave1, blend), worked out here once,
// in double, rather than per pixel: the page is turned by the roll and magnified by the zoom about its fixed
// point, the output's centre slid by the offset. Of log2 zoom = k0 + t, octave j (0 or 1) shows the page
// 2^(j - t) times as large as the unzoomed page, shifted by its own fixed amount (the R2 sequence's point
// k0 + j, shared/r2_sequence.h, in image heights) so the two are independent and an octave keeps its tooth as the blend moves.
void setMovingPage(PaperPushConstants& pc, const PaperBakeKey& key) {
    const PaperMotion& motion = key.motion;
    const double width = key.extent.width, height = key.extent.height;
    const double log2Zoom = std::log2(double(motion.zoom)), k0 = std::floor(log2Zoom), t = log2Zoom - k0;
    const double c = std::cos(double(motion.roll)), s = std::sin(double(motion.roll));
    const double tilesPerPixel = double(key.scale) / height;
    const double fixedX = 0.5 * width + motion.offset.x, fixedY = 0.5 * height + motion.offset.y;
    const auto octave = [&](double j) {
        const double size = std::exp2(j - t) * tilesPerPixel; // the map's tiles per output pixel
        const double a = c * size, b = s * size;
        // A fragment at f shows the page's point centre + shift + 2^(j-t) R (f - fixed), R the turn.
        const double r2X = shader::kR2StepX * (k0 + j), r2Y = shader::kR2StepY * (k0 + j);
        const double shiftX = (r2X - std::floor(r2X)) * height, shiftY = (r2Y - std::floor(r2Y)) * height;
        const double x = (0.5 * width + shiftX) * tilesPerPixel - (a * fixedX + b * fixedY);
        const double y = (0.5 * height + shiftY) * tilesPerPixel - (-b * fixedX + a * fixedY);
        return glm::vec4(float(a), float(b), float(x), float(y));
    };
    pc.octave0 = octave(0.0);
    pc.octave1 = octave(1.0);
    const double lod0 = std::log2(tilesPerPixel * textures::kPaperSize) - t;
    pc.turn = glm::vec4(float(c), float(s), float(lod0), 0.0f);
    const double norm = 1.0 / std::sqrt((1.0 - t) * (1.0 - t) + t * t);
    pc.blend = glm::vec4(float((1.0 - t) * norm), float(t * norm), 0.0f, 0.0f);
}

// A page turned or magnified is drawn by the moving page's pipeline; one only slid, by the plain lookup.
bool movesPage(const PaperMotion& motion) {
    return motion.zoom != 1.0f || motion.roll != 0.0f;
}

VkPipeline createMovingPagePipeline(const core::Device& device, const core::BakedImage& bake) {
    const uint32_t moving = 1;
    const VkSpecializationMapEntry entry{shader::kPaperSpecMovingPage, 0, sizeof(moving)};
    const VkSpecializationInfo specialization{1, &entry, sizeof(moving), &moving};
    return core::createFullscreenPipeline(device, bake.pass, paper_bake_frag_spirv, kPaperFormats,
                                          &specialization);
}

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
        {shader::kPaperBindingCount, sizeof(PaperPushConstants), framesInFlight, pushDescriptors},
        imageStates::fragmentShaderStorageRead);
    return paper;
}

void destroyPaperBake(const core::Device& device, PaperBake& paper) {
    if (paper.movingPage) device.vk.vkDestroyPipeline(device.device, paper.movingPage, device.allocator);
    paper.movingPage = VK_NULL_HANDLE;
    core::destroyBakedImage(device, paper.bake);
    paper.baked.reset();
}

void prepareMovingPage(const core::Device& device, PaperBake& paper) {
    {
        std::lock_guard lock(*paper.movingPageGuard);
        if (paper.movingPage) return;
    }
    VkPipeline made = createMovingPagePipeline(device, paper.bake);
    std::lock_guard lock(*paper.movingPageGuard);
    if (!paper.movingPage) {
        paper.movingPage = made;
        return;
    }
    device.vk.vkDestroyPipeline(device.device, made, device.allocator); // another thread made it first
}

bool isMovingPagePrepared(const PaperBake& paper) {
    std::lock_guard lock(*paper.movingPageGuard);
    return paper.movingPage != VK_NULL_HANDLE;
}

void preparePaperBake(const core::Device& device, PaperBake& paper, const PaperBakeKey& key) {
    if (movesPage(key.motion)) prepareMovingPage(device, paper);
}

void updatePaperBake(const core::Device& device, PaperBake& paper, VkCommandBuffer cmd, uint32_t slot,
                     const PaperBakeKey& key, const textures::TextureSet& textures) {
    if (paper.baked == key) return;
    const glm::vec3 light = glm::normalize(glm::vec3(key.light.x, key.light.y, key.light.z));
    PaperPushConstants pc{};
    pc.light = glm::vec4(light, key.relief);
    pc.frame = glm::vec4(key.scale, float(key.extent.width), float(key.extent.height), 0.0f);
    const PaperMotion& motion = key.motion;
    pc.height = glm::vec4(0.0f, 1.0f / textures.paperHeight.fineDeviation, motion.offset.x, motion.offset.y);
    const bool moving = movesPage(motion);
    VkPipeline movingPage = VK_NULL_HANDLE;
    if (moving) {
        setMovingPage(pc, key);
        preparePaperBake(device, paper, key);
        std::lock_guard lock(*paper.movingPageGuard);
        movingPage = paper.movingPage;
    }
    const VkDescriptorImageInfo normals{textures.repeatSampler, textures.paperNormals.view,
                                        VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    core::recordBake(device, paper.bake, cmd, key.extent, {&normals, 1}, &pc, slot, movingPage);
    paper.baked = key;
}

} // namespace charcoal::passes
