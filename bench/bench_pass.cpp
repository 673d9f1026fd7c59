// charcoal_bench_pass: the charcoal pass's cost at a given size, side by side with a trivial fullscreen
// pass that reads the same G-buffer and writes the same output, measured in the same run.
//
//   charcoal_bench_pass [WIDTHxHEIGHT] [ITERATIONS]      defaults: 1920x1080, 30
//
// Both passes read the raster pass's G-buffer of the Stanford bunny and are recorded with the same
// barriers; each iteration is one submitted command buffer, timed from submit to fence. Iterations
// alternate between the two passes so drift in machine load affects both alike. Prints medians and the ratio.
#include "charcoal/charcoal.h"
#include "core/barriers.h"
#include "core/pipeline.h"
#include "core/vk_check.h"
#include "offline/device/headless_device.h"
#include "offline/raster/camera.h"
#include "offline/raster/mesh.h"
#include "offline/raster/raster_pass.h"

#include "shaders/fullscreen.vert.h"
#include "shaders/trivial_pass.frag.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

using namespace charcoal;

namespace {

// The floor: one pipeline, one descriptor set of the two G-buffer images, the same barriers as the pass.
struct TrivialPass {
    VkSampler sampler = VK_NULL_HANDLE;
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    VkDescriptorSet set = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkPipeline pipeline = VK_NULL_HANDLE;
};

TrivialPass createTrivialPass(const core::Device& d, const raster::GBuffer& g, VkFormat outputFormat) {
    TrivialPass t;
    VkSamplerCreateInfo samplerInfo{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    CHARCOAL_VK_CHECK(d.vk.vkCreateSampler(d.device, &samplerInfo, nullptr, &t.sampler));
    VkDescriptorSetLayoutBinding bindings[2]{};
    for (uint32_t i = 0; i < 2; ++i)
        bindings[i] = {i, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT,
                       nullptr};
    VkDescriptorSetLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    layoutInfo.bindingCount = 2;
    layoutInfo.pBindings = bindings;
    CHARCOAL_VK_CHECK(d.vk.vkCreateDescriptorSetLayout(d.device, &layoutInfo, nullptr, &t.setLayout));
    VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 2};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = 1;
    poolInfo.poolSizeCount = 1;
    poolInfo.pPoolSizes = &size;
    CHARCOAL_VK_CHECK(d.vk.vkCreateDescriptorPool(d.device, &poolInfo, nullptr, &t.pool));
    VkDescriptorSetAllocateInfo allocInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    allocInfo.descriptorPool = t.pool;
    allocInfo.descriptorSetCount = 1;
    allocInfo.pSetLayouts = &t.setLayout;
    CHARCOAL_VK_CHECK(d.vk.vkAllocateDescriptorSets(d.device, &allocInfo, &t.set));
    VkDescriptorImageInfo images[2] = {
        {t.sampler, g.normalCoverage.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL},
        {t.sampler, g.intensityUv.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL}};
    VkWriteDescriptorSet writes[2]{};
    for (uint32_t i = 0; i < 2; ++i) {
        writes[i].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
        writes[i].dstSet = t.set;
        writes[i].dstBinding = i;
        writes[i].descriptorCount = 1;
        writes[i].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        writes[i].pImageInfo = &images[i];
    }
    d.vk.vkUpdateDescriptorSets(d.device, 2, writes, 0, nullptr);
    VkPipelineLayoutCreateInfo pipelineLayoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    pipelineLayoutInfo.setLayoutCount = 1;
    pipelineLayoutInfo.pSetLayouts = &t.setLayout;
    CHARCOAL_VK_CHECK(d.vk.vkCreatePipelineLayout(d.device, &pipelineLayoutInfo, nullptr, &t.layout));
    core::GraphicsPipelineDesc desc;
    desc.vertexSpirv = fullscreen_vert_spirv;
    desc.fragmentSpirv = trivial_pass_frag_spirv;
    desc.layout = t.layout;
    desc.colorFormats = {outputFormat};
    t.pipeline = core::createGraphicsPipeline(d, desc);
    return t;
}

void destroyTrivialPass(const core::Device& d, TrivialPass& t) {
    d.vk.vkDestroyPipeline(d.device, t.pipeline, nullptr);
    d.vk.vkDestroyPipelineLayout(d.device, t.layout, nullptr);
    d.vk.vkDestroyDescriptorPool(d.device, t.pool, nullptr);
    d.vk.vkDestroyDescriptorSetLayout(d.device, t.setLayout, nullptr);
    d.vk.vkDestroySampler(d.device, t.sampler, nullptr);
}

void recordTrivialPass(const core::Device& d, VkCommandBuffer cmd, const TrivialPass& t,
                       const raster::GBuffer& g, const core::Image& output) {
    VkImageMemoryBarrier2 before[] = {
        core::imageBarrier(g.normalCoverage.image, imageStates::fragmentShaderSampled,
                           imageStates::fragmentShaderSampled),
        core::imageBarrier(g.intensityUv.image, imageStates::fragmentShaderSampled,
                           imageStates::fragmentShaderSampled),
        core::imageBarrier(output.image, imageStates::discard, imageStates::colorAttachmentWritten)};
    core::pipelineBarrier(d, cmd, before);
    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = output.view;
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, output.extent};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachments = &color;
    d.vk.vkCmdBeginRendering(cmd, &rendering);
    core::setViewportAndScissor(d, cmd, output.extent);
    d.vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, t.pipeline);
    d.vk.vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, t.layout, 0, 1, &t.set, 0, nullptr);
    d.vk.vkCmdDraw(cmd, 3, 1, 0, 0);
    d.vk.vkCmdEndRendering(cmd);
    VkImageMemoryBarrier2 after = core::imageBarrier(output.image, imageStates::colorAttachmentWritten,
                                                     imageStates::fragmentShaderSampled);
    core::pipelineBarrier(d, cmd, {&after, 1});
}

double timeMs(offline::HeadlessDevice& device, const std::function<void(VkCommandBuffer)>& record) {
    auto start = std::chrono::steady_clock::now();
    offline::submitAndWait(device, record);
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values[values.size() / 2];
}

} // namespace

int main(int argc, char** argv) {
    try {
        VkExtent2D extent{1920, 1080};
        if (argc > 1 && std::sscanf(argv[1], "%ux%u", &extent.width, &extent.height) != 2)
            throw Error(std::string("expected WIDTHxHEIGHT, got '") + argv[1] + "'");
        int iterations = argc > 2 ? std::max(3, std::atoi(argv[2])) : 30;

        offline::HeadlessDevice device = offline::createHeadlessDevice({});
        const core::Device& d = device.device;
        raster::Mesh mesh = raster::loadMesh("/usr/share/glmark2/models/bunny.obj");
        raster::GBuffer g = raster::createGBuffer(d, extent);
        raster::RasterPass raster = raster::createRasterPass(d);
        raster::MeshBuffers buffers = raster::createMeshBuffers(d, mesh);
        raster::Camera camera = raster::frameCamera(mesh.boundsCenter, mesh.boundsRadius, {},
                                                    float(extent.width) / float(extent.height));
        Params params;
        offline::submitAndWait(device, [&](VkCommandBuffer cmd) {
            raster::recordRasterPass(d, cmd, raster, buffers, g, camera.projection * camera.view,
                                     glm::vec3(params.light.x, params.light.y, params.light.z));
            VkImageMemoryBarrier2 toSampled[] = {
                core::imageBarrier(g.normalCoverage.image, imageStates::colorAttachmentWritten,
                                   imageStates::fragmentShaderSampled),
                core::imageBarrier(g.intensityUv.image, imageStates::colorAttachmentWritten,
                                   imageStates::fragmentShaderSampled)};
            core::pipelineBarrier(d, cmd, toSampled);
        });

        constexpr VkFormat kOutput = VK_FORMAT_R8G8B8A8_SRGB;
        core::ImageDesc outputDesc{extent, kOutput,
                                   VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT};
        core::Image output = core::createImage(d, outputDesc);
        TrivialPass trivial = createTrivialPass(d, g, kOutput);

        ContextCreateInfo info = offline::borrowedContextInfo(device);
        info.maxExtent = extent;
        info.outputFormat = kOutput;
        info.framesInFlight = 1;
        info.pushDescriptors = device.pushDescriptors;
        Context context(info);
        FrameInfo frame;
        frame.gbuffer.imageCount = 2;
        auto input = [](const core::Image& image) {
            InputImage in{image.image, image.view, image.format,
                          VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | raster::kGBufferUsage};
            in.before = imageStates::fragmentShaderSampled;
            return in;
        };
        frame.gbuffer.images[0] = input(g.normalCoverage);
        frame.gbuffer.images[1] = input(g.intensityUv);
        frame.output = {output.image, output.view, output.format, outputDesc.usage};
        frame.extent = extent;
        frame.params = params;
        uint32_t frameIndex = 0;
        auto charcoalFrame = [&](VkCommandBuffer cmd) {
            frame.commandBuffer = cmd;
            frame.frameIndex = frameIndex++;
            context.record(frame);
        };
        auto trivialFrame = [&](VkCommandBuffer cmd) { recordTrivialPass(d, cmd, trivial, g, output); };

        timeMs(device, charcoalFrame); // first use uploads the textures: not part of the per-frame cost
        timeMs(device, trivialFrame);
        std::vector<double> charcoalTimes, trivialTimes;
        for (int i = 0; i < iterations; ++i) {
            charcoalTimes.push_back(timeMs(device, charcoalFrame));
            trivialTimes.push_back(timeMs(device, trivialFrame));
        }
        double charcoalMs = median(charcoalTimes), trivialMs = median(trivialTimes);
        std::printf("device: %s (%s %s)\n", device.info.name.c_str(), device.info.driverName.c_str(),
                    device.info.driverInfo.c_str());
        std::printf("%ux%u, %d iterations each, median submit-to-fence time:\n", extent.width, extent.height,
                    iterations);
        std::printf("  trivial fullscreen pass (floor): %8.2f ms\n", trivialMs);
        std::printf("  charcoal pass:                   %8.2f ms\n", charcoalMs);
        std::printf("  ratio charcoal / floor:          %8.2f\n", charcoalMs / trivialMs);

        d.vk.vkDeviceWaitIdle(d.device);
        destroyTrivialPass(d, trivial);
        core::destroyImage(d, output);
        raster::destroyMeshBuffers(d, buffers);
        raster::destroyRasterPass(d, raster);
        raster::destroyGBuffer(d, g);
        {
            Context released = std::move(context); // destroyed before the device
        }
        offline::destroyHeadlessDevice(device);
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "charcoal_bench_pass: error: %s\n", e.what());
        return 1;
    }
}
