#include "offline/render/offline_renderer.h"

#include "core/barriers.h"
#include "core/transfer.h"
#include "core/vk_check.h"
#include "offline/raster/paper_follow.h"

#include <glm/gtc/packing.hpp>

#include <chrono>
#include <cstring>
#include <string>

namespace charcoal::render {

namespace {

constexpr VkFormat kUploadFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
// Read by the charcoal pass as storage images (ContextCreateInfo::gbufferStorageFormat, for a
// GBufferSource::Host renderer) and sampled by the tone abstraction and the key.
constexpr VkImageUsageFlags kUploadUsage =
    VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
constexpr VkImageUsageFlags kRasterUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | raster::kGBufferUsage;
constexpr VkImageUsageFlags kOutputUsage =
    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;

InputImage inputImage(const core::Image& image, VkImageUsageFlags usage, const ImageState& before) {
    InputImage input;
    input.image = image.image;
    input.view = image.view;
    input.format = image.format;
    input.usage = usage;
    input.before = before;
    input.after = imageStates::fragmentShaderSampled;
    return input;
}

VkFormat outputFormat(OutputEncoding encoding) {
    return encoding == OutputEncoding::Srgb8 ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R16G16B16A16_SFLOAT;
}

class Stopwatch {
public:
    double elapsedMs() const {
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
    }

private:
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

bool sameExtent(VkExtent2D a, VkExtent2D b) {
    return a.width == b.width && a.height == b.height;
}

void checkExtent(VkExtent2D extent, VkExtent2D maxExtent) {
    if (extent.width == 0 || extent.height == 0 || extent.width > maxExtent.width ||
        extent.height > maxExtent.height)
        throw Error("render size " + std::to_string(extent.width) + "x" + std::to_string(extent.height) +
                    " is outside 1x1.." + std::to_string(maxExtent.width) + "x" +
                    std::to_string(maxExtent.height));
}

// The layout of the raster pass's G-buffer as renderMesh hands it over: the default two images, with the
// view depth in the intensity image's w.
GBufferLayout rasterLayout() {
    GBufferLayout layout;
    layout.hasIntensity = true;
    layout.hasViewDepth = true; // the raster pass writes it to the intensity image's w
    layout.viewDepth = {1, 3};
    return layout;
}

ContextCreateInfo contextInfo(offline::HeadlessDevice& hd, VkExtent2D maxExtent, OutputEncoding encoding,
                              const Params& firstParams, const GBufferLayout& layout, GBufferSource source) {
    ContextCreateInfo info = offline::borrowedContextInfo(hd);
    info.maxExtent = maxExtent;
    info.outputFormat = outputFormat(encoding);
    info.framesInFlight = 1; // every frame is waited for before the next is recorded
    // The G-buffer images are made with STORAGE usage: read so, the pass costs less on a CPU rasterizer
    // (docs/performance.md, "Storage-image reads"), and draws the same picture. One format a Context: the
    // kind of G-buffer this renderer draws most.
    info.gbufferStorageFormat =
        source == GBufferSource::Raster ? raster::kNormalCoverageFormat : kUploadFormat;
    info.params = firstParams;
    info.layouts = {&layout, 1};
    return info;
}

// Half-float RGBA rows from a readback buffer, widened to float.
std::vector<float> widenHalves(const void* data, size_t count) {
    std::vector<float> values(count);
    const uint16_t* halves = static_cast<const uint16_t*>(data);
    for (size_t i = 0; i < count; ++i)
        values[i] = glm::unpackHalf1x16(halves[i]);
    return values;
}

} // namespace

OfflineRenderer::OfflineRenderer(offline::HeadlessDevice& device, VkExtent2D maxExtent,
                                 OutputEncoding encoding, uint32_t samples, const Params& firstParams,
                                 GBufferSource source)
    : device_(device), maxExtent_(maxExtent), encoding_(encoding), samples_(samples),
      context_(contextInfo(device, maxExtent, encoding, firstParams, rasterLayout(), source)) {
    rasterPass_ = raster::createRasterPass(device_.device, samples);
}

OfflineRenderer::~OfflineRenderer() {
    const core::Device& d = device_.device;
    d.vk.vkDeviceWaitIdle(d.device);
    raster::destroyRasterPass(d, rasterPass_);
    raster::destroyMeshBuffers(d, meshBuffers_);
    raster::destroyRasterTargets(d, gbuffer_);
    core::destroyImage(d, uploadedNormal_);
    core::destroyImage(d, uploadedSurface_);
    core::destroyImage(d, uploadedPosition_);
    core::destroyImage(d, uploadedObjects_);
    core::destroyBuffer(d, uploadStaging_);
    core::destroyImage(d, output_);
    core::destroyBuffer(d, readback_);
}

void OfflineRenderer::setMesh(const raster::Mesh& mesh) {
    raster::destroyMeshBuffers(device_.device, meshBuffers_);
    meshBuffers_ = raster::createMeshBuffers(device_.device, mesh);
    meshBounds_ = {mesh.boundsCenter, mesh.boundsRadius};
}

void OfflineRenderer::ensureOutput(VkExtent2D extent) {
    checkExtent(extent, maxExtent_);
    if (sameExtent(output_.extent, extent)) return;
    const core::Device& d = device_.device;
    core::destroyImage(d, output_);
    core::destroyBuffer(d, readback_);
    core::ImageDesc desc;
    desc.extent = extent;
    desc.format = outputFormat(encoding_);
    desc.usage = kOutputUsage;
    output_ = core::createImage(d, desc);
    // Large enough for the output and for reading back both G-buffer images (RGBA16F each).
    VkDeviceSize pixels = VkDeviceSize(extent.width) * extent.height;
    readback_ =
        core::createBuffer(d, pixels * 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT, core::MemoryUse::Readback);
}

RenderedImage OfflineRenderer::renderMesh(VkExtent2D extent, const raster::CameraSettings& camera,
                                          const Params& params, RenderTimings* timings, bool dynamicPaper) {
    if (!meshBuffers_.indexCount) throw Error("renderMesh: no mesh was set");
    if (std::string problem = validateParams(params); !problem.empty()) throw Error(problem);
    ensureOutput(extent);
    const core::Device& d = device_.device;
    if (!sameExtent(gbuffer_.extent, extent)) {
        raster::destroyRasterTargets(d, gbuffer_);
        gbuffer_ = raster::createRasterTargets(d, extent, samples_);
    }
    raster::Camera view = raster::frameCamera(meshBounds_.center, meshBounds_.radius, camera,
                                              float(extent.width) / extent.height);
    glm::vec3 light(params.light.x, params.light.y, params.light.z);
    Stopwatch gbufferTime;
    offline::submitAndWait(device_, [&](VkCommandBuffer cmd) {
        raster::recordRasterPass(d, cmd, rasterPass_, meshBuffers_, gbuffer_, view.projection * view.view,
                                 light);
    });
    if (timings) timings->gbufferMs = gbufferTime.elapsedMs();

    GBufferInput inputs;
    inputs = rasterLayout();
    inputs.images[0] = inputImage(gbuffer_.normalCoverage, kRasterUsage, imageStates::colorAttachmentWritten);
    inputs.images[1] = inputImage(gbuffer_.intensityUv, kRasterUsage, imageStates::colorAttachmentWritten);
    PaperMotion paper;
    if (dynamicPaper) {
        const raster::PaperFollow follow = raster::followOrbit(view, meshBounds_.center, extent);
        if (follow.problem != raster::PaperFollowProblem::None)
            throw Error("the dynamic paper cannot follow the model's centre from this camera (shown at " +
                        std::to_string(follow.pixelsPerUnit) + " pixels per unit)");
        paper = follow.motion;
    }
    return runCharcoal(inputs, extent, params, paper, timings);
}

HostGBuffer OfflineRenderer::readGBuffer() {
    if (!gbuffer_.extent.width) throw Error("readGBuffer: nothing was rendered yet");
    const core::Device& d = device_.device;
    VkExtent2D extent = gbuffer_.extent;
    VkDeviceSize imageBytes = VkDeviceSize(extent.width) * extent.height * 8;
    offline::submitAndWait(device_, [&](VkCommandBuffer cmd) {
        const core::Image* images[] = {&gbuffer_.normalCoverage, &gbuffer_.intensityUv};
        VkImageMemoryBarrier2 toCopy[2], back[2];
        for (int i = 0; i < 2; ++i) {
            toCopy[i] = core::imageBarrier(images[i]->image, imageStates::fragmentShaderSampled,
                                           imageStates::copySource);
            back[i] = core::imageBarrier(images[i]->image, imageStates::copySource,
                                         imageStates::fragmentShaderSampled);
        }
        core::pipelineBarrier(d, cmd, toCopy);
        for (int i = 0; i < 2; ++i)
            core::copyImageToHostBuffer(d, cmd, images[i]->image, extent, readback_.buffer, imageBytes * i);
        core::pipelineBarrier(d, cmd, back);
    });
    core::invalidateBuffer(d, readback_);
    HostGBuffer host;
    host.width = extent.width;
    host.height = extent.height;
    size_t count = size_t(extent.width) * extent.height * 4;
    host.normalCoverage = widenHalves(readback_.mapped, count);
    host.intensityUv = widenHalves(static_cast<const uint8_t*>(readback_.mapped) + imageBytes, count);
    host.hasIntensity = true;
    host.hasViewDepth = true;
    return host;
}

RenderedImage OfflineRenderer::renderGBuffer(const HostGBuffer& host, const Params& params,
                                             const PaperMotion& paper, RenderTimings* timings) {
    VkExtent2D extent{host.width, host.height};
    size_t count = size_t(host.width) * host.height * 4;
    if (host.normalCoverage.size() != count || host.intensityUv.size() != count ||
        (!host.position.empty() && host.position.size() != count) ||
        (!host.objects.empty() && host.objects.size() != count))
        throw Error("host G-buffer of " + std::to_string(host.width) + "x" + std::to_string(host.height) +
                    " needs " + std::to_string(count) + " floats per image");
    if (std::string problem = validateParams(params); !problem.empty()) throw Error(problem);
    ensureOutput(extent);
    const core::Device& d = device_.device;
    // The images the G-buffer has, in order: normal and coverage, intensity, UV and depth, then the
    // position and the object IDs when it has them.
    core::Image* images[4] = {&uploadedNormal_, &uploadedSurface_};
    const std::vector<float>* planes[4] = {&host.normalCoverage, &host.intensityUv};
    size_t imageCount = 2;
    uint32_t positionImage = 0, objectsImage = 0;
    if (!host.position.empty()) {
        positionImage = uint32_t(imageCount);
        images[imageCount] = &uploadedPosition_;
        planes[imageCount++] = &host.position;
    }
    if (!host.objects.empty()) {
        objectsImage = uint32_t(imageCount);
        images[imageCount] = &uploadedObjects_;
        planes[imageCount++] = &host.objects;
    }
    for (size_t i = 0; i < imageCount; ++i) {
        if (sameExtent(images[i]->extent, extent)) continue;
        core::destroyImage(d, *images[i]);
        *images[i] = core::createImage(d, {extent, kUploadFormat, kUploadUsage});
    }
    const VkDeviceSize imageBytes = count * sizeof(float);
    if (uploadStaging_.size < imageBytes * imageCount) {
        core::destroyBuffer(d, uploadStaging_);
        uploadStaging_ = core::createBuffer(d, imageBytes * imageCount, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                            core::MemoryUse::Upload);
    }
    for (size_t i = 0; i < imageCount; ++i)
        std::memcpy(static_cast<uint8_t*>(uploadStaging_.mapped) + imageBytes * i, planes[i]->data(),
                    imageBytes);
    core::flushBuffer(d, uploadStaging_);
    offline::submitAndWait(device_, [&](VkCommandBuffer cmd) {
        VkImageMemoryBarrier2 toCopy[4];
        for (size_t i = 0; i < imageCount; ++i)
            toCopy[i] =
                core::imageBarrier(images[i]->image, imageStates::discard, imageStates::copyDestination);
        core::pipelineBarrier(d, cmd, std::span(toCopy, imageCount));
        for (size_t i = 0; i < imageCount; ++i)
            core::copyBufferToImage(d, cmd, uploadStaging_.buffer, imageBytes * i, images[i]->image, extent);
    });

    GBufferInput inputs;
    inputs.imageCount = uint32_t(imageCount);
    for (size_t i = 0; i < imageCount; ++i)
        inputs.images[i] = inputImage(*images[i], kUploadUsage, imageStates::copyDestination);
    inputs.hasIntensity = host.hasIntensity;
    inputs.normalSpace = host.normalSpace;
    std::copy(host.worldToView.begin(), host.worldToView.end(), inputs.worldToView);
    if (!host.position.empty()) {
        inputs.anchor = GrainAnchor::Position;
        inputs.position = {positionImage, 0};
    }
    inputs.hasViewDepth = host.hasViewDepth;
    inputs.viewDepth = {1, 3};
    if (!host.objects.empty()) {
        inputs.hasObjectId = inputs.hasGround = true;
        inputs.objectId = {objectsImage, 0};
        inputs.ground = {objectsImage, 1};
    }
    return runCharcoal(inputs, extent, params, paper, timings);
}

RenderedImage OfflineRenderer::runCharcoal(const GBufferInput& inputs, VkExtent2D extent,
                                           const Params& params, const PaperMotion& paper,
                                           RenderTimings* timings) {
    FrameInfo frame;
    frame.gbuffer = inputs;
    frame.output = {output_.image, output_.view,         output_.format,
                    kOutputUsage,  imageStates::discard, imageStates::copySource};
    frame.extent = extent;
    frame.frameIndex = frameIndex_++;
    frame.params = params;
    frame.paperMotion = paper;
    Stopwatch charcoalTime;
    offline::submitAndWait(device_, [&](VkCommandBuffer cmd) {
        frame.commandBuffer = cmd;
        context_.record(frame);
    });
    if (timings) timings->charcoalMs = charcoalTime.elapsedMs();
    return readOutput(extent, timings);
}

RenderedImage OfflineRenderer::readOutput(VkExtent2D extent, RenderTimings* timings) {
    const core::Device& d = device_.device;
    Stopwatch readbackTime;
    offline::submitAndWait(device_, [&](VkCommandBuffer cmd) {
        core::copyImageToHostBuffer(d, cmd, output_.image, extent, readback_.buffer);
    });
    core::invalidateBuffer(d, readback_);
    RenderedImage image;
    image.width = extent.width;
    image.height = extent.height;
    size_t count = size_t(extent.width) * extent.height * 4;
    if (encoding_ == OutputEncoding::Srgb8) {
        const uint8_t* bytes = static_cast<const uint8_t*>(readback_.mapped);
        image.rgba8.assign(bytes, bytes + count);
    } else {
        image.rgbaLinear = widenHalves(readback_.mapped, count);
    }
    if (timings) timings->readbackMs = readbackTime.elapsedMs();
    return image;
}

} // namespace charcoal::render
