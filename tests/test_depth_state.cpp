// The depth image's state: GBufferInput::depth defaults to the state a depth pass leaves it in, so an
// engine that sets only its handles, format and usage draws validation-clean; an InputImage built with the
// colour default, or a colour image declared in a depth layout, is refused with the state to set.
#include "engine_frame.h"
#include "error_message.h"
#include "gpu_test.h"

#include "core/barriers.h"

#include <cstring>
#include <string>
#include <vector>

namespace charcoal::testing {
namespace {

constexpr uint32_t kSize = 16;
constexpr VkExtent2D kExtent{kSize, kSize};
constexpr VkImageUsageFlags kDepthUsage = kInputUsage | VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;

// A normal image facing the viewer, and a D32 depth buffer whose left half is covered (0.5) and whose
// right half is the cleared background (1, standard Z).
class DepthScene {
public:
    explicit DepthScene(offline::HeadlessDevice& device) : device_(device) {
        std::vector<uint8_t> normals(kSize * kSize * 16);
        std::vector<uint8_t> depths(kSize * kSize * 4);
        for (uint32_t p = 0; p < kSize * kSize; ++p) {
            const float n[4] = {0.0f, 0.0f, 1.0f, 0.0f};
            std::memcpy(&normals[p * 16], n, 16);
            float z = p % kSize < kSize / 2 ? 0.5f : 1.0f;
            std::memcpy(&depths[p * 4], &z, 4);
        }
        normal_ = createEngineImage(device, VK_FORMAT_R32G32B32A32_SFLOAT, kExtent, kInputUsage);
        depth_ = createEngineImage(device, VK_FORMAT_D32_SFLOAT, kExtent, kDepthUsage);
        output_ = createEngineImage(device, VK_FORMAT_R8G8B8A8_UNORM, kExtent, kOutputUsage);
        uploadTexels(device, normal_, normals);
        uploadTexels(device, depth_, depths);
    }
    ~DepthScene() {
        destroyEngineImage(device_, normal_), destroyEngineImage(device_, depth_);
        destroyEngineImage(device_, output_);
    }

    // The engine's description: the depth image's handles, format and usage, and nothing else about it.
    FrameInfo frame(VkCommandBuffer cmd) const {
        FrameInfo f;
        f.commandBuffer = cmd;
        f.gbuffer.imageCount = 1;
        f.gbuffer.images[0] = asInput(normal_, imageStates::copyDestination);
        f.gbuffer.hasIntensity = false;
        f.gbuffer.uv = {0, 0};
        f.gbuffer.coverageSource = CoverageSource::Depth;
        f.gbuffer.depth.image = depth_.image.image;
        f.gbuffer.depth.view = depth_.image.view;
        f.gbuffer.depth.format = depth_.image.format;
        f.gbuffer.depth.usage = depth_.usage;
        f.output = asReadbackOutput(output_);
        f.extent = kExtent;
        f.params.light = {0.0f, 0.0f, -1.0f}; // lit from behind, no ambient: the covered half is dark
        f.params.ambient = 0.0f;
        return f;
    }

    // Where a depth pre-pass would leave the depth buffer: the state GBufferInput::depth defaults to.
    void asADepthPassLeavesIt(VkCommandBuffer cmd) const {
        VkImageMemoryBarrier2 b =
            core::imageBarrier(depth_.image.image, imageStates::copyDestination,
                               imageStates::depthAttachmentWritten, VK_IMAGE_ASPECT_DEPTH_BIT);
        core::pipelineBarrier(device_.device, cmd, {&b, 1});
    }

    std::vector<uint8_t> read() { return readTexels(device_, output_, 4); }
    const EngineImage& depth() const { return depth_; }

private:
    offline::HeadlessDevice& device_;
    EngineImage normal_, depth_, output_;
};

class DepthState : public GpuTest {};

TEST_F(DepthState, ADepthImageLeftAtItsDefaultStateDrawsCleanly) {
    EXPECT_EQ(GBufferInput{}.depth.before.layout, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
    DepthScene scene(device());
    Context context(contextInfoFor(device(), kExtent, VK_FORMAT_R8G8B8A8_UNORM));
    offline::submitAndWait(device(), [&](VkCommandBuffer cmd) {
        scene.asADepthPassLeavesIt(cmd);
        context.record(scene.frame(cmd));
    });
    // The depth was read: the covered left half is drawn, the right half is bare paper.
    std::vector<uint8_t> rgba = scene.read();
    double left = 0, right = 0;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x)
            (x < kSize / 2 ? left : right) += rgba[(y * kSize + x) * 4];
    EXPECT_LT(left, right * 0.5) << "the covered half should be darker than the paper";
}

TEST_F(DepthState, AColourStateOnTheDepthImageIsRefusedWithTheStateToSet) {
    DepthScene scene(device());
    Context context(contextInfoFor(device(), kExtent, VK_FORMAT_R8G8B8A8_UNORM));
    std::string depthMessage, colourMessage;
    offline::submitAndWait(device(), [&](VkCommandBuffer cmd) {
        FrameInfo f = scene.frame(cmd);
        // The usual helper that builds every InputImage the same way: the colour default comes along.
        f.gbuffer.depth = asInput(scene.depth(), InputImage{}.before);
        depthMessage = errorOf([&] { context.record(f); });
        f = scene.frame(cmd);
        f.gbuffer.images[0].before = imageStates::depthAttachmentWritten;
        colourMessage = errorOf([&] { context.record(f); });
    });
    EXPECT_NE(depthMessage.find("gbuffer.depth.before has layout VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL "
                                "(InputImage's colour default), which no depth image can be in, and this one "
                                "has format VK_FORMAT_D32_SFLOAT: set gbuffer.depth.before = "
                                "charcoal::imageStates::depthAttachmentWritten"),
              std::string::npos)
        << depthMessage;
    EXPECT_NE(
        colourMessage.find("gbuffer.images[0].before has layout VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, "
                           "a depth layout, but the image has colour format "
                           "VK_FORMAT_R32G32B32A32_SFLOAT: set gbuffer.images[0].before = "
                           "charcoal::imageStates::colorAttachmentWritten"),
        std::string::npos)
        << colourMessage;
}

} // namespace
} // namespace charcoal::testing
