#include "bench/bench_scene.h"

#include "core/barriers.h"
#include "core/samplers.h"
#include "offline/raster/camera.h"

#include "shaders/trivial_pass.frag.h"

#include <algorithm>
#include <chrono>
#include <ctime>

namespace charcoal::bench {
namespace {

constexpr VkImageUsageFlags kOutputUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
constexpr VkImageUsageFlags kGBufferUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | raster::kGBufferUsage;

} // namespace

BenchScene::BenchScene(offline::HeadlessDevice& device, const raster::Mesh& mesh, VkExtent2D extent)
    : device_(device), extent_(extent) {
    layout_.hasViewDepth = true;
    layout_.viewDepth = {1, 3};
    const core::Device& d = device.device;
    gbuffer_ = raster::createRasterTargets(d, extent);
    output_ = core::createImage(d, {extent, kOutputFormat, kOutputUsage});
    sampler_ = core::createSampler(d, core::kPointClampSampler);
    trivialPass_ = core::createFullscreenPass(d, {2, 0, 1, false});
    trivialPipeline_ =
        core::createFullscreenPipeline(d, trivialPass_, trivial_pass_frag_spirv, kOutputFormat);

    raster::RasterPass raster = raster::createRasterPass(d);
    raster::MeshBuffers buffers = raster::createMeshBuffers(d, mesh);
    raster::Camera camera = raster::frameCamera(mesh.boundsCenter, mesh.boundsRadius, {},
                                                float(extent.width) / float(extent.height));
    const Params params;
    offline::submitAndWait(device, [&](VkCommandBuffer cmd) {
        raster::recordRasterPass(d, cmd, raster, buffers, gbuffer_, camera.projection * camera.view,
                                 glm::vec3(params.light.x, params.light.y, params.light.z));
        VkImageMemoryBarrier2 toSampled[] = {
            core::imageBarrier(gbuffer_.normalCoverage.image, imageStates::colorAttachmentWritten,
                               imageStates::fragmentShaderSampled),
            core::imageBarrier(gbuffer_.intensityUv.image, imageStates::colorAttachmentWritten,
                               imageStates::fragmentShaderSampled)};
        core::pipelineBarrier(d, cmd, toSampled);
    });
    raster::destroyMeshBuffers(d, buffers);
    raster::destroyRasterPass(d, raster);
}

BenchScene::~BenchScene() {
    const core::Device& d = device_.device;
    d.vk.vkDeviceWaitIdle(d.device);
    d.vk.vkDestroyPipeline(d.device, trivialPipeline_, d.allocator);
    core::destroyFullscreenPass(d, trivialPass_);
    d.vk.vkDestroySampler(d.device, sampler_, d.allocator);
    core::destroyImage(d, output_);
    raster::destroyRasterTargets(d, gbuffer_);
}

ContextCreateInfo BenchScene::contextInfo(uint32_t framesInFlight) const {
    ContextCreateInfo info = offline::borrowedContextInfo(device_);
    info.maxExtent = extent_;
    info.outputFormat = kOutputFormat;
    info.framesInFlight = framesInFlight;
    info.pushDescriptors = device_.pushDescriptors;
    info.layouts = {&layout_, 1};
    return info;
}

FrameInfo BenchScene::frame() const {
    FrameInfo frame;
    auto input = [](const core::Image& image) {
        InputImage in{image.image, image.view, image.format, kGBufferUsage};
        in.before = imageStates::fragmentShaderSampled;
        return in;
    };
    frame.gbuffer = layout_;
    frame.gbuffer.imageCount = 2;
    frame.gbuffer.images[0] = input(gbuffer_.normalCoverage);
    frame.gbuffer.images[1] = input(gbuffer_.intensityUv);
    frame.output = {output_.image, output_.view, output_.format, kOutputUsage};
    frame.extent = extent_;
    return frame;
}

void BenchScene::recordTrivial(VkCommandBuffer cmd) const {
    const core::Device& d = device_.device;
    core::ImageBarrierBatch<3> before, after;
    for (const core::Image* image : {&gbuffer_.normalCoverage, &gbuffer_.intensityUv}) {
        before.add(core::imageBarrier(image->image, imageStates::fragmentShaderSampled,
                                      imageStates::fragmentShaderSampled));
        after.add(core::imageBarrier(image->image, imageStates::fragmentShaderSampled,
                                     imageStates::fragmentShaderSampled));
    }
    before.add(core::imageBarrier(output_.image, imageStates::discard, imageStates::colorAttachmentWritten));
    after.add(core::imageBarrier(output_.image, imageStates::colorAttachmentWritten,
                                 imageStates::fragmentShaderSampled));
    const VkDescriptorImageInfo images[2] = {
        {sampler_, gbuffer_.normalCoverage.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL},
        {sampler_, gbuffer_.intensityUv.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL}};
    before.record(d, cmd);
    core::recordFullscreenDraw(d, cmd, trivialPass_,
                               {trivialPipeline_, {&output_.view, 1}, extent_, images, nullptr, 0});
    after.record(d, cmd);
}

namespace {

double processCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

} // namespace

double submitMs(offline::HeadlessDevice& device, const std::function<void(VkCommandBuffer)>& record,
                Clock clock) {
    if (clock == Clock::ProcessCpu) {
        const double start = processCpuMs();
        offline::submitAndWait(device, record);
        return processCpuMs() - start;
    }
    auto start = std::chrono::steady_clock::now();
    offline::submitAndWait(device, record);
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values[values.size() / 2];
}

std::vector<double> interleavedMedians(offline::HeadlessDevice& device,
                                       const std::vector<std::function<void(VkCommandBuffer)>>& passes,
                                       int iterations, Clock clock) {
    std::vector<std::vector<double>> times(passes.size());
    for (const auto& pass : passes)
        submitMs(device, pass); // first use: pipelines' draw-time variants, uploads, the paper bake
    for (int i = 0; i < iterations; ++i)
        for (size_t p = 0; p < passes.size(); ++p)
            times[p].push_back(submitMs(device, passes[p], clock));
    std::vector<double> medians;
    for (std::vector<double>& t : times)
        medians.push_back(median(std::move(t)));
    return medians;
}

} // namespace charcoal::bench
