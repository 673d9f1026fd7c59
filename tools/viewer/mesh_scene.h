// tools/viewer/mesh_scene.h — a mesh drawn each frame as `charcoal render` draws it: the raster G-buffer pass,
// then charcoal::Context::record straight into the swapchain image. One G-buffer serves both frames in
// flight: the raster pass's first barrier orders the previous frame's sampling before its writes on the one
// queue. The Context's baked images (paper, tone abstraction) are allocated at its maxExtent, so it is made
// for the window's size rounded up to a step and made again only when the window outgrows it. The pass's
// GPU time is measured with timestamps around record().
#pragma once

#include "charcoal/charcoal.h"
#include "command_line.h"
#include "offline/device/window_device.h"
#include "offline/raster/mesh.h"
#include "offline/raster/raster_pass.h"
#include "scene.h"

#include <array>
#include <optional>

namespace charcoal::viewer {

class MeshScene : public Scene {
public:
    static constexpr uint32_t kSlots = 2; // frames in flight

    // `samples`: the G-buffer's rasterization samples per pixel (raster::requireSamplesSupported).
    MeshScene(offline::WindowDevice& device, const raster::Mesh& mesh, std::string model, bool zUp,
              uint32_t samples, VkFormat outputFormat);
    ~MeshScene() override;
    MeshScene(const MeshScene&) = delete;
    MeshScene& operator=(const MeshScene&) = delete;

    void prepare(ViewSettings& view, VkExtent2D extent) override;
    ImageState record(VkCommandBuffer cmd, uint32_t slot, const FrameTarget& target,
                      const ViewSettings& view) override;
    void completed(uint32_t slot) override;
    VkImageUsageFlags targetUsage() const override { return 0; }
    DrawingRect drawing(VkExtent2D window) const override { return {{0, 0}, window}; }
    double passMs() const override { return passMs_; }
    const char* passMsMeaning() const override { return "the charcoal pass on the GPU (timestamps)"; }
    std::string description() const override;
    const std::vector<int>& frames() const override { return noFrames_; }
    std::string commandLine(const ViewSettings& view, VkExtent2D window) const override;
    bool followsCamera() const override { return true; }
    bool usesLight() const override { return true; }
    const char* followsCameraMeaning() const override {
        return "the page follows the model's centre: zooming magnifies the page with the model, its tooth "
               "keeping its size (charcoal render --dynamic-paper)";
    }

private:
    offline::WindowDevice& device_;
    const core::Device& d_;
    VkFormat outputFormat_;
    std::optional<Context> context_; // made by prepare() for the first extent, and when one outgrows it
    VkExtent2D contextExtent_{0, 0};
    raster::RasterTargets gbuffer_;
    raster::RasterPass raster_;
    raster::MeshBuffers mesh_;
    raster::BoundingSphere bounds_;
    std::string model_;
    std::string program_ = charcoalProgram(); // how the copied command names charcoal
    bool zUp_;
    uint32_t samples_;
    size_t triangles_;
    VkQueryPool timestamps_ = VK_NULL_HANDLE; // two per slot: before and after record()
    std::array<bool, kSlots> timed_{};        // the slot's queries were written by a submitted frame
    double timestampPeriodNs_ = 0;
    double passMs_ = 0;
    bool toldPaperCannotFollow_ = false; // said once: the view is kept, with the page fixed
    std::vector<int> noFrames_;

    void release();
};

} // namespace charcoal::viewer
