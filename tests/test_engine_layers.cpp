// A two-layer G-buffer (an array image per role, one layer per view, as a stereo renderer keeps it): each
// view reads its layer through a 2D view of it, with InputImage::layer naming the layer so the pass's
// barriers cover that layer alone; each view is bit-identical to its scene drawn alone. Library barriers,
// under synchronization validation: a barrier on the wrong layer would leave the other in the wrong layout.
#include "engine_frame.h"
#include "gpu_test.h"
#include "reference_charcoal.h"

#include "core/barriers.h"
#include "core/resources.h"
#include "core/vk_check.h"

#include <cstring>
#include <vector>

namespace charcoal::testing {
namespace {

constexpr uint32_t kSize = 32;
constexpr VkExtent2D kExtent{kSize, kSize};
constexpr uint32_t kLayers = 2;
constexpr VkFormat kFormat = VK_FORMAT_R32G32B32A32_SFLOAT;

// One role's array image: two layers, a 2D view of each, layer l filled with texels[l].
class LayeredImage {
public:
    LayeredImage(offline::HeadlessDevice& device, const std::vector<float> (&texels)[kLayers])
        : device_(device) {
        const core::Device& d = device.device;
        VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
        info.imageType = VK_IMAGE_TYPE_2D;
        info.format = kFormat;
        info.extent = {kSize, kSize, 1};
        info.mipLevels = 1;
        info.arrayLayers = kLayers;
        info.samples = VK_SAMPLE_COUNT_1_BIT;
        info.usage = kInputUsage;
        CHARCOAL_VK_CHECK(d.vk.vkCreateImage(d.device, &info, nullptr, &image_));
        VkMemoryRequirements needs;
        d.vk.vkGetImageMemoryRequirements(d.device, image_, &needs);
        VkMemoryAllocateInfo allocation{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
        allocation.allocationSize = needs.size;
        allocation.memoryTypeIndex =
            core::findMemoryType(d, needs.memoryTypeBits, core::MemoryUse::DeviceLocal);
        CHARCOAL_VK_CHECK(d.vk.vkAllocateMemory(d.device, &allocation, nullptr, &memory_));
        CHARCOAL_VK_CHECK(d.vk.vkBindImageMemory(d.device, image_, memory_, 0));
        for (uint32_t l = 0; l < kLayers; ++l) {
            VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
            view.image = image_;
            view.viewType = VK_IMAGE_VIEW_TYPE_2D;
            view.format = kFormat;
            view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, l, 1};
            CHARCOAL_VK_CHECK(d.vk.vkCreateImageView(d.device, &view, nullptr, &views_[l]));
        }
        // Both layers from one staging buffer; the image ends in copyDestination, every layer.
        const size_t layerBytes = size_t(kSize) * kSize * 16;
        core::Buffer staging = core::createBuffer(d, layerBytes * kLayers, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                                  core::MemoryUse::Upload);
        for (uint32_t l = 0; l < kLayers; ++l)
            std::memcpy(static_cast<uint8_t*>(staging.mapped) + l * layerBytes, texels[l].data(), layerBytes);
        core::flushBuffer(d, staging);
        offline::submitAndWait(device, [&](VkCommandBuffer cmd) {
            VkImageMemoryBarrier2 toCopy =
                core::imageBarrier(image_, imageStates::discard, imageStates::copyDestination);
            toCopy.subresourceRange.layerCount = kLayers;
            core::pipelineBarrier(d, cmd, {&toCopy, 1});
            VkBufferImageCopy regions[kLayers]{};
            for (uint32_t l = 0; l < kLayers; ++l) {
                regions[l].bufferOffset = l * layerBytes;
                regions[l].imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, l, 1};
                regions[l].imageExtent = {kSize, kSize, 1};
            }
            d.vk.vkCmdCopyBufferToImage(cmd, staging.buffer, image_, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                        kLayers, regions);
        });
        core::destroyBuffer(d, staging);
    }
    ~LayeredImage() {
        const core::Device& d = device_.device;
        for (VkImageView view : views_)
            d.vk.vkDestroyImageView(d.device, view, nullptr);
        d.vk.vkDestroyImage(d.device, image_, nullptr);
        d.vk.vkFreeMemory(d.device, memory_, nullptr);
    }

    InputImage layer(uint32_t l, const ImageState& before) const {
        InputImage input;
        input.image = image_;
        input.view = views_[l];
        input.format = kFormat;
        input.usage = kInputUsage;
        input.before = before;
        input.after = imageStates::fragmentShaderSampled;
        input.extent = kExtent;
        input.layer = l;
        return input;
    }

private:
    offline::HeadlessDevice& device_;
    VkImage image_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    VkImageView views_[kLayers]{};
};

std::vector<uint8_t> bytesOf(const std::vector<float>& texels) {
    std::vector<uint8_t> bytes(texels.size() * sizeof(float));
    std::memcpy(bytes.data(), texels.data(), bytes.size());
    return bytes;
}

FrameInfo frameInto(VkCommandBuffer cmd, const EngineImage& output) {
    FrameInfo f;
    f.commandBuffer = cmd;
    f.output = asReadbackOutput(output);
    f.extent = kExtent;
    return f;
}

class EngineLayers : public GpuTest {};

TEST_F(EngineLayers, TwoLayersOfOneGBufferDrawWhatEachDrawsAlone) {
    const render::HostGBuffer scenes[kLayers] = {syntheticGBuffer(kSize, Params{}, true, 5),
                                                 syntheticGBuffer(kSize, Params{}, true, 7)};
    // Each scene alone: single-layer images of its own, a Context of its own.
    std::vector<uint8_t> expected[kLayers];
    for (uint32_t l = 0; l < kLayers; ++l) {
        EngineImage g[2] = {createEngineImage(device(), kFormat, kExtent, kInputUsage),
                            createEngineImage(device(), kFormat, kExtent, kInputUsage)};
        uploadTexels(device(), g[0], bytesOf(scenes[l].normalCoverage));
        uploadTexels(device(), g[1], bytesOf(scenes[l].intensityUv));
        EngineImage output = createEngineImage(device(), VK_FORMAT_R8G8B8A8_UNORM, kExtent, kOutputUsage);
        {
            Context context(contextInfoFor(device(), kExtent, VK_FORMAT_R8G8B8A8_UNORM));
            offline::submitAndWait(device(), [&](VkCommandBuffer cmd) {
                FrameInfo f = frameInto(cmd, output);
                f.gbuffer.images[0] = asInput(g[0], imageStates::copyDestination);
                f.gbuffer.images[1] = asInput(g[1], imageStates::copyDestination);
                context.record(f);
            });
        }
        expected[l] = readTexels(device(), output, 4);
        destroyEngineImage(device(), output);
        destroyEngineImage(device(), g[0]), destroyEngineImage(device(), g[1]);
    }
    ASSERT_NE(expected[0], expected[1]) << "the two scenes must differ for the test to mean anything";

    const std::vector<float> normals[kLayers] = {scenes[0].normalCoverage, scenes[1].normalCoverage};
    const std::vector<float> surfaces[kLayers] = {scenes[0].intensityUv, scenes[1].intensityUv};
    LayeredImage normalCoverage(device(), normals), intensityUv(device(), surfaces);
    EngineImage outputs[kLayers] = {
        createEngineImage(device(), VK_FORMAT_R8G8B8A8_UNORM, kExtent, kOutputUsage),
        createEngineImage(device(), VK_FORMAT_R8G8B8A8_UNORM, kExtent, kOutputUsage)};
    ContextCreateInfo info = contextInfoFor(device(), kExtent, VK_FORMAT_R8G8B8A8_UNORM);
    info.viewsPerFrame = kLayers;
    {
        Context context(info);
        // One command buffer: view 1's barrier must leave layer 0, which view 0 has just sampled, alone.
        offline::submitAndWait(device(), [&](VkCommandBuffer cmd) {
            for (uint32_t l = 0; l < kLayers; ++l) {
                FrameInfo f = frameInto(cmd, outputs[l]);
                f.gbuffer.images[0] = normalCoverage.layer(l, imageStates::copyDestination);
                f.gbuffer.images[1] = intensityUv.layer(l, imageStates::copyDestination);
                f.view = l;
                context.record(f);
            }
        });
    }
    for (uint32_t l = 0; l < kLayers; ++l) {
        EXPECT_EQ(readTexels(device(), outputs[l], 4), expected[l]) << "layer " << l;
        destroyEngineImage(device(), outputs[l]);
    }
}

} // namespace
} // namespace charcoal::testing
