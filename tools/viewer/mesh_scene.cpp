#include "mesh_scene.h"

#include "command_line.h"
#include "core/vk_check.h"
#include "offline/raster/camera.h"
#include "offline/raster/paper_follow.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <utility>

namespace charcoal::viewer {

namespace {

constexpr VkImageUsageFlags kGBufferImageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | raster::kGBufferUsage;

// Window sizes are rounded up to this many pixels per side for the Context's maxExtent, so dragging a
// window's border makes a new Context (about 30 ms on lavapipe) every few hundred pixels, not every frame.
constexpr uint32_t kContextExtentStep = 512;

uint32_t roundedSide(uint32_t side, uint32_t limit) {
    return std::min(limit, (side + kContextExtentStep - 1) / kContextExtentStep * kContextExtentStep);
}

ContextCreateInfo contextInfo(const offline::WindowDevice& wd, VkFormat format, VkExtent2D maxExtent) {
    const offline::HeadlessDevice& hd = wd.base;
    ContextCreateInfo info = offline::borrowedContextInfo(hd);
    info.maxExtent = maxExtent;
    info.outputFormat = format;
    info.framesInFlight = MeshScene::kSlots;
    info.pushDescriptors = hd.pushDescriptors;
    // The raster G-buffer's images have STORAGE usage: read so, the pass costs less on a CPU rasterizer.
    info.gbufferStorageFormat = raster::kNormalCoverageFormat;
    return info;
}

InputImage gbufferImage(const core::Image& image) {
    return {image.image,
            image.view,
            image.format,
            kGBufferImageUsage,
            imageStates::colorAttachmentWritten,
            imageStates::fragmentShaderSampled};
}

bool sameExtent(VkExtent2D a, VkExtent2D b) {
    return a.width == b.width && a.height == b.height;
}

} // namespace

MeshScene::MeshScene(offline::WindowDevice& device, const raster::Mesh& mesh, std::string model, bool zUp,
                     uint32_t samples, VkFormat outputFormat)
    : device_(device), d_(device.base.device), outputFormat_(outputFormat), model_(std::move(model)),
      zUp_(zUp), samples_(samples), triangles_(mesh.indices.size() / 3) {
    try {
        raster::requireSamplesSupported(d_, samples_);
        raster_ = raster::createRasterPass(d_, samples_, kSlots);
        mesh_ = raster::createMeshBuffers(d_, mesh);
        bounds_ = {mesh.boundsCenter, mesh.boundsRadius};
        if (d_.limits.timestampComputeAndGraphics && d_.limits.timestampPeriod > 0) {
            VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
            info.queryType = VK_QUERY_TYPE_TIMESTAMP;
            info.queryCount = 2 * kSlots;
            CHARCOAL_VK_CHECK(d_.vk.vkCreateQueryPool(d_.device, &info, d_.allocator, &timestamps_));
            timestampPeriodNs_ = d_.limits.timestampPeriod;
        }
    } catch (...) {
        release();
        throw;
    }
}

MeshScene::~MeshScene() {
    release();
}

void MeshScene::release() {
    d_.vk.vkDeviceWaitIdle(d_.device);
    if (timestamps_) d_.vk.vkDestroyQueryPool(d_.device, timestamps_, d_.allocator);
    timestamps_ = VK_NULL_HANDLE;
    raster::destroyRasterTargets(d_, gbuffer_);
    raster::destroyMeshBuffers(d_, mesh_);
    raster::destroyRasterPass(d_, raster_);
}

void MeshScene::prepare(ViewSettings&, VkExtent2D extent) {
    if (sameExtent(gbuffer_.extent, extent)) return;
    CHARCOAL_VK_CHECK(d_.vk.vkDeviceWaitIdle(d_.device)); // both frames in flight read the one G-buffer
    raster::destroyRasterTargets(d_, gbuffer_);
    gbuffer_ = raster::createRasterTargets(d_, extent, samples_);
    if (!context_ || extent.width > contextExtent_.width || extent.height > contextExtent_.height) {
        const uint32_t limit = d_.limits.maxImageDimension2D;
        contextExtent_ = {roundedSide(extent.width, limit), roundedSide(extent.height, limit)};
        context_.reset();
        context_.emplace(contextInfo(device_, outputFormat_, contextExtent_));
    }
}

ImageState MeshScene::record(VkCommandBuffer cmd, uint32_t slot, const FrameTarget& target,
                             const ViewSettings& view) {
    const VkExtent2D extent = target.extent;
    raster::Camera camera = raster::frameCamera(bounds_.center, bounds_.radius, view.camera,
                                                float(extent.width) / float(extent.height));
    const Vec3& light = view.params.light;
    raster::recordRasterPass(d_, cmd, raster_, mesh_, gbuffer_, camera.projection * camera.view,
                             glm::vec3(light.x, light.y, light.z), slot);

    FrameInfo frame;
    frame.commandBuffer = cmd;
    frame.gbuffer.images[0] = gbufferImage(gbuffer_.normalCoverage);
    frame.gbuffer.images[1] = gbufferImage(gbuffer_.intensityUv);
    frame.gbuffer.hasViewDepth = true; // the raster pass writes it to the intensity image's w, as render's
    frame.gbuffer.viewDepth = {1, 3};
    frame.output = {target.image, target.view,     target.format,
                    target.usage, target.acquired, imageStates::colorAttachmentWritten};
    frame.extent = extent;
    frame.frameIndex = uint32_t(target.frameIndex); // the Context's slot is the frame loop's
    frame.params = view.params;
    if (view.dynamicPaper) {
        // The orbit's centre is in front of the camera and in the middle of the picture; only a model of
        // extreme size (a zoom beyond 2^20 image heights per unit either way) leaves the page behind, where
        // `charcoal render --dynamic-paper` refuses the view: said once, and the page stays fixed.
        const raster::PaperFollow follow = raster::followOrbit(camera, bounds_.center, extent);
        if (follow.problem == raster::PaperFollowProblem::None)
            frame.paperMotion = follow.motion;
        else if (!std::exchange(toldPaperCannotFollow_, true))
            std::cerr << "charcoal_viewer: warning: the dynamic paper cannot follow this model (shown at "
                      << follow.pixelsPerUnit << " pixels per unit); the page stays fixed\n";
    }
    if (timestamps_) {
        d_.vk.vkCmdResetQueryPool(cmd, timestamps_, 2 * slot, 2);
        d_.vk.vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, timestamps_, 2 * slot);
    }
    context_->record(frame);
    if (timestamps_) {
        d_.vk.vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, timestamps_, 2 * slot + 1);
        timed_[slot] = true;
    }
    return imageStates::colorAttachmentWritten;
}

void MeshScene::completed(uint32_t slot) {
    if (!timestamps_ || !timed_[slot]) return;
    uint64_t ticks[2] = {0, 0};
    // The fence was waited for, so the results are there: no WAIT flag, and NOT_READY would be a bug.
    VkResult result = d_.vk.vkGetQueryPoolResults(d_.device, timestamps_, 2 * slot, 2, sizeof ticks, ticks,
                                                  sizeof ticks[0], VK_QUERY_RESULT_64_BIT);
    if (result == VK_SUCCESS && ticks[1] >= ticks[0])
        passMs_ = double(ticks[1] - ticks[0]) * timestampPeriodNs_ / 1e6;
}

std::string MeshScene::description() const {
    return std::filesystem::path(model_).filename().string() + " (" + std::to_string(triangles_) +
           " triangles)";
}

std::string MeshScene::commandLine(const ViewSettings& view, VkExtent2D window) const {
    return renderCommand(program_, model_, zUp_, samples_, window.width, window.height, view);
}

} // namespace charcoal::viewer
