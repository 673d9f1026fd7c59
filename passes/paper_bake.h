// The paper term of the charcoal pass, baked: the screen-space paper bump depends only on the pixel and the
// paper parameters, so shaders/paper_bake.frag computes it into one R32F texel per output pixel, with the
// page's height beside it, and the charcoal pass loads those texels (storage images) instead of filtering
// the paper normal map every frame. Rebaked inside record()'s command buffer when the extent or a paper
// parameter changes. R32F so the charcoal pass sees the very float it would have computed itself.
#pragma once

#include "charcoal/charcoal.h"
#include "charcoal/params.h"
#include "core/baked_image.h"
#include "textures/texture_set.h"

#include <memory>
#include <mutex>
#include <optional>

namespace charcoal::passes {

// What the baked image depends on.
struct PaperBakeKey {
    VkExtent2D extent{0, 0};
    float scale = 0;
    Vec3 light{0, 0, 0};
    float relief = 0;
    uint32_t seed = 0; // of the paper normal map
    PaperPattern pattern = PaperPattern::Wove;
    PaperMotion motion;

    friend bool operator==(const PaperBakeKey& a, const PaperBakeKey& b) {
        return a.extent.width == b.extent.width && a.extent.height == b.extent.height && a.scale == b.scale &&
               a.light == b.light && a.relief == b.relief && a.seed == b.seed && a.pattern == b.pattern &&
               a.motion == b.motion;
    }
};

// Throws charcoal::Error naming the field of FrameInfo::paperMotion that is not finite or out of its range.
void checkPaperMotion(const PaperMotion& motion);

PaperBakeKey paperBakeKey(const Params& params, VkExtent2D extent, const PaperMotion& motion = {});

struct PaperBake {
    // The shade and the height (R32_SFLOAT, read as storage images), maxExtent; its pipeline is the plain
    // lookup's (a page neither turned nor magnified).
    core::BakedImage bake;
    // The turned or magnified page's, made by Context::prepare or at its first bake, whichever comes
    // first; read and set under `movingPageGuard`, since prepare() may run beside record().
    VkPipeline movingPage = VK_NULL_HANDLE;
    std::unique_ptr<std::mutex> movingPageGuard = std::make_unique<std::mutex>();
    std::optional<PaperBakeKey> baked; // what the image holds; empty before the first bake
};

PaperBake createPaperBake(const core::Device& device, VkExtent2D maxExtent, uint32_t framesInFlight,
                          bool pushDescriptors);
void destroyPaperBake(const core::Device& device, PaperBake& bake);

// Creates the moving page's pipeline if it does not exist yet; thread-safe, and compiles outside the
// guard, so a record() on another thread never waits for it. Throws Error when Vulkan fails.
void prepareMovingPage(const core::Device& device, PaperBake& bake);
// Whether prepareMovingPage has made the moving page's pipeline.
bool isMovingPagePrepared(const PaperBake& bake);
// Creates what a bake of `key` needs that does not exist yet (the moving page's pipeline, at the first page
// turned or magnified), so record() can fail before it records anything. Throws Error when Vulkan fails.
void preparePaperBake(const core::Device& device, PaperBake& bake, const PaperBakeKey& key);

// Records the bake when `key` is not what the images hold (reading the textures' paper normal map and its
// height statistics, in slot `slot`'s descriptors), after a barrier that waits for earlier frames' reads of
// the images; records nothing otherwise. The images are left in the fragment-sampled state.
void updatePaperBake(const core::Device& device, PaperBake& bake, VkCommandBuffer cmd, uint32_t slot,
                     const PaperBakeKey& key, const textures::TextureSet& textures);

} // namespace charcoal::passes
