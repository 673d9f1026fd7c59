// A G-buffer written by a compute shader, as an engine's deferred path writes one, declared to the pass as
// imageStates::computeStorageWritten and drawn in the same command buffer: the pass's barrier orders its
// reads after the dispatch's writes (synchronization validation says so if not), sampled or read as
// storage images (ContextCreateInfo::gbufferStorageFormat: then it stays in GENERAL), the same picture.
#include "core/barriers.h"
#include "core/vk_check.h"
#include "engine_frame.h"
#include "gpu_test.h"

#include "shaders/gradient_gbuffer.comp.h" // tests/shaders/gradient_gbuffer.comp

#include <vector>

namespace charcoal::testing {
namespace {

constexpr VkExtent2D kExtent{64, 48};

// The compute pipeline that writes the gradient into one storage image, through the device's own entry
// points (the library's table has no compute).
class GradientCompute {
public:
    explicit GradientCompute(offline::HeadlessDevice& device) : d_(device.device) {
        load(create_, "vkCreateComputePipelines");
        load(dispatch_, "vkCmdDispatch");
        load(bindPipeline_, "vkCmdBindPipeline");
        load(bindSets_, "vkCmdBindDescriptorSets");
        const core::DeviceFunctions& vk = d_.vk;
        VkDescriptorSetLayoutBinding binding{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1,
                                             VK_SHADER_STAGE_COMPUTE_BIT};
        VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
        setInfo.bindingCount = 1;
        setInfo.pBindings = &binding;
        CHARCOAL_VK_CHECK(vk.vkCreateDescriptorSetLayout(d_.device, &setInfo, nullptr, &setLayout_));
        VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
        layoutInfo.setLayoutCount = 1;
        layoutInfo.pSetLayouts = &setLayout_;
        CHARCOAL_VK_CHECK(vk.vkCreatePipelineLayout(d_.device, &layoutInfo, nullptr, &layout_));
        VkShaderModuleCreateInfo moduleInfo{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
        moduleInfo.codeSize = sizeof(gradient_gbuffer_comp_spirv);
        moduleInfo.pCode = gradient_gbuffer_comp_spirv;
        VkShaderModule module = VK_NULL_HANDLE;
        CHARCOAL_VK_CHECK(vk.vkCreateShaderModule(d_.device, &moduleInfo, nullptr, &module));
        VkComputePipelineCreateInfo pipelineInfo{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
        pipelineInfo.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
        pipelineInfo.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
        pipelineInfo.stage.module = module;
        pipelineInfo.stage.pName = "main";
        pipelineInfo.layout = layout_;
        const VkResult made = create_(d_.device, VK_NULL_HANDLE, 1, &pipelineInfo, nullptr, &pipeline_);
        vk.vkDestroyShaderModule(d_.device, module, nullptr);
        CHARCOAL_VK_CHECK(made);
        VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1};
        VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
        poolInfo.maxSets = 1;
        poolInfo.poolSizeCount = 1;
        poolInfo.pPoolSizes = &size;
        CHARCOAL_VK_CHECK(vk.vkCreateDescriptorPool(d_.device, &poolInfo, nullptr, &pool_));
        VkDescriptorSetAllocateInfo allocate{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
        allocate.descriptorPool = pool_;
        allocate.descriptorSetCount = 1;
        allocate.pSetLayouts = &setLayout_;
        CHARCOAL_VK_CHECK(vk.vkAllocateDescriptorSets(d_.device, &allocate, &set_));
    }
    ~GradientCompute() {
        const core::DeviceFunctions& vk = d_.vk;
        vk.vkDestroyDescriptorPool(d_.device, pool_, nullptr);
        vk.vkDestroyPipeline(d_.device, pipeline_, nullptr);
        vk.vkDestroyPipelineLayout(d_.device, layout_, nullptr);
        vk.vkDestroyDescriptorSetLayout(d_.device, setLayout_, nullptr);
    }
    GradientCompute(const GradientCompute&) = delete;
    GradientCompute& operator=(const GradientCompute&) = delete;

    // Moves the image (its contents discarded) into GENERAL for the shader and writes the gradient into it:
    // it is then in imageStates::computeStorageWritten.
    void record(VkCommandBuffer cmd, const EngineImage& image) {
        VkDescriptorImageInfo info{VK_NULL_HANDLE, image.image.view, VK_IMAGE_LAYOUT_GENERAL};
        VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        write.dstSet = set_;
        write.descriptorCount = 1;
        write.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
        write.pImageInfo = &info;
        d_.vk.vkUpdateDescriptorSets(d_.device, 1, &write, 0, nullptr);
        VkImageMemoryBarrier2 toGeneral =
            core::imageBarrier(image.image.image, imageStates::discard, imageStates::computeStorageWritten);
        core::pipelineBarrier(d_, cmd, {&toGeneral, 1});
        bindPipeline_(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
        bindSets_(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, 1, &set_, 0, nullptr);
        dispatch_(cmd, (kExtent.width + 7) / 8, (kExtent.height + 7) / 8, 1);
    }

private:
    template <typename Function> void load(Function& function, const char* name) {
        function = reinterpret_cast<Function>(d_.vki.vkGetDeviceProcAddr(d_.device, name));
        ASSERT_NE(function, nullptr) << name;
    }

    const core::Device& d_;
    PFN_vkCreateComputePipelines create_ = nullptr;
    PFN_vkCmdDispatch dispatch_ = nullptr;
    PFN_vkCmdBindPipeline bindPipeline_ = nullptr;
    PFN_vkCmdBindDescriptorSets bindSets_ = nullptr;
    VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
    VkDescriptorPool pool_ = VK_NULL_HANDLE;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
};

class EngineComputeGBuffer : public GpuTest {
protected:
    // The gradient written by the compute shader and drawn by `context` in the same command buffer.
    std::vector<uint8_t> draw(Context& context, uint32_t frameIndex) {
        constexpr VkImageUsageFlags kUsage =
            VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
        EngineImage gbuffer = createEngineImage(device(), VK_FORMAT_R16G16B16A16_SFLOAT, kExtent, kUsage);
        EngineImage output = createEngineImage(device(), VK_FORMAT_R8G8B8A8_UNORM, kExtent, kOutputUsage);
        GradientCompute compute(device());
        offline::submitAndWait(device(), [&](VkCommandBuffer cmd) {
            compute.record(cmd, gbuffer);
            FrameInfo frame =
                singleImageFrame(cmd, gbuffer, imageStates::computeStorageWritten, output, kExtent);
            frame.frameIndex = frameIndex;
            context.record(frame);
        });
        std::vector<uint8_t> pixels = readTexels(device(), output, 4);
        destroyEngineImage(device(), gbuffer);
        destroyEngineImage(device(), output);
        return pixels;
    }
};

TEST_F(EngineComputeGBuffer, AComputeWrittenGBufferDrawsSampledOrAsStorageImages) {
    ContextCreateInfo info = contextInfoFor(device(), kExtent, VK_FORMAT_R8G8B8A8_UNORM);
    Context sampled(info);
    info.gbufferStorageFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
    Context storage(info);
    const std::vector<uint8_t> drawn = draw(sampled, 0);
    EXPECT_EQ(draw(storage, 0), drawn) << "the storage reads drew another picture";
    // Not blank: the gradient's intensity from 0.15 to 0.85 across the frame draws tone, not bare paper.
    size_t inked = 0;
    for (size_t p = 0; p < drawn.size(); p += 4)
        if (drawn[p] < 200) ++inked;
    EXPECT_GT(inked, drawn.size() / 4 / 10) << "the compute-written G-buffer drew (almost) bare paper";
}

} // namespace
} // namespace charcoal::testing
