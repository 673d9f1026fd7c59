// tools/viewer/frame_loop.h — the viewer's frames: G-buffer raster pass, charcoal pass into the
// swapchain image, present; two frames in flight.
//
// Per frame: wait for the frame slot's fence, acquire an image, record the raster pass into the G-buffer
// and charcoal::Context::record with the swapchain image as output, submit (waiting for the acquire,
// signalling the image's semaphore), present. One G-buffer serves both slots: the raster pass's first
// barrier orders the previous frame's sampling before its writes on the one queue. Resizes recreate the
// swapchain and the G-buffer, never the Context (its maxExtent is the device's largest image); a 0x0
// (minimised) window blocks in glfwWaitEvents until it has pixels again.
#pragma once

#include "charcoal/charcoal.h"
#include "controls.h"
#include "offline/device/window_device.h"
#include "offline/raster/mesh.h"
#include "offline/raster/raster_pass.h"
#include "screenshot.h"
#include "swapchain.h"
#include "window.h"

#include <array>
#include <filesystem>
#include <optional>
#include <string>

namespace charcoal::viewer {

// --resize-at: a resize the window system carries out as if the user had dragged the window's border.
struct ResizeRequest {
    uint32_t afterFrames = 0; // asked for once this many frames were presented
    VkExtent2D size{0, 0};    // screen coordinates
};

struct FrameLoopOptions {
    std::string model; // shown by H in the `charcoal render` command line
    bool zUp = false;
    std::optional<uint32_t> frames; // stop after this many presented frames
    std::optional<ResizeRequest> resizeAt;
};

struct FrameStats {
    uint32_t frames = 0;
    double firstFrameMs = 0; // includes the pass's first texture upload
    double totalMs = 0;      // from before the first frame to after the last was presented
};

class FrameLoop {
public:
    // Throws Error when the surface offers no usable format, or lacks TRANSFER_SRC while a screenshot is
    // wanted.
    // `samples` is the G-buffer's rasterization samples per pixel (raster::requireSamplesSupported).
    FrameLoop(offline::WindowDevice& device, Window& window, const raster::Mesh& mesh, bool screenshots,
              uint32_t samples);
    ~FrameLoop();
    FrameLoop(const FrameLoop&) = delete;
    FrameLoop& operator=(const FrameLoop&) = delete;

    // Until the window closes, Esc or Q, or options.frames frames. Prints Params when they change.
    FrameStats run(ViewSettings& view, const FrameLoopOptions& options);

    // Writes the last presented image as a PNG (the GPU is idle after run()). Needs `screenshots`.
    void saveScreenshot(const std::filesystem::path& path) const;

private:
    static constexpr uint32_t kFramesInFlight = 2;
    struct Slot {
        VkCommandPool pool = VK_NULL_HANDLE;
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        VkFence done = VK_NULL_HANDLE;         // signalled: the GPU finished this slot's last frame
        VkSemaphore acquired = VK_NULL_HANDLE; // the acquired image is ready to be written
        ScreenshotBuffer screenshot;
    };

    offline::WindowDevice& device_;
    const core::Device& d_;
    Window& window_;
    bool screenshots_;
    uint32_t samples_;
    VkImageUsageFlags usage_; // of the swapchain images: colour attachment, and copy source for screenshots
    VkSurfaceFormatKHR format_;
    Context context_;
    Swapchain swapchain_;
    VkExtent2D swapchainFor_{0, 0}; // the framebuffer size the swapchain was made for
    bool swapchainStale_ = true;
    raster::RasterTargets gbuffer_;
    raster::RasterPass raster_;
    raster::MeshBuffers mesh_;
    raster::BoundingSphere bounds_;
    std::array<Slot, kFramesInFlight> slots_{};
    uint64_t frameIndex_ = 0;
    std::optional<uint32_t> lastSubmittedSlot_;

    void release();
    void recreateSwapchain(VkExtent2D framebuffer);
    // False when the swapchain went out of date before anything was submitted.
    bool drawFrame(const ViewSettings& view);
    void recordFrame(Slot& slot, uint32_t imageIndex, const ViewSettings& view);
};

} // namespace charcoal::viewer
