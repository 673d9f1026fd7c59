// tools/viewer/frame_loop.h — the viewer's frames: the scene's drawing (scene.h) into the swapchain image,
// the panel over it (panel.h through imgui_overlay.h), present; two frames in flight.
//
// Per frame: the window's input goes to the panel first (a script may stand in for it, script.h) and to
// the keys and mouse only where the panel does not want it; wait for the frame slot's fence, acquire an
// image, record the scene, [copy the drawing for --screenshot], the panel, [copy the window for
// --window-screenshot], submit (waiting for the acquire, signalling the image's semaphore), present. The
// drawing is copied before the panel is drawn, so the panel never changes a screenshot of it. Resizes
// recreate the swapchain; a 0x0 (minimised) window blocks in glfwWaitEvents until it has pixels again.
#pragma once

#include "imgui_overlay.h"
#include "offline/device/window_device.h"
#include "panel.h"
#include "scene.h"
#include "screenshot.h"
#include "script.h"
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
    std::optional<uint32_t> frames; // stop after this many presented frames
    std::optional<ResizeRequest> resizeAt;
    std::optional<InputScript> script;
    bool panelHidden = false;
    std::string presetPath = "charcoal-preset.json";
    std::string startPreset;         // --preset FILE|NAME, shown in the panel's preset widgets
    bool drawingScreenshots = false; // --screenshot: keep a copy of each frame's drawing
    bool windowScreenshots = false;  // --window-screenshot: and of the window as presented
};

struct FrameStats {
    uint32_t frames = 0;
    double firstFrameMs = 0; // includes the pass's first texture upload
    double totalMs = 0;      // from before the first frame to after the last was presented
};

class FrameLoop {
public:
    // Throws Error when the surface lacks a usage the scene or a screenshot needs.
    FrameLoop(offline::WindowDevice& device, Window& window, Scene& scene, VkSurfaceFormatKHR format,
              FrameLoopOptions options);
    ~FrameLoop();
    FrameLoop(const FrameLoop&) = delete;
    FrameLoop& operator=(const FrameLoop&) = delete;

    // Until the window closes, Esc or Q, the script's quit, or options.frames frames.
    FrameStats run(ViewSettings& view);

    // The last presented frame's drawing, or the whole window with the panel (the GPU is idle after run()).
    void saveDrawing(const std::filesystem::path& path) const;
    void saveWindow(const std::filesystem::path& path) const;

private:
    static constexpr uint32_t kFramesInFlight = 2;
    struct Slot {
        VkCommandPool pool = VK_NULL_HANDLE;
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        VkFence done = VK_NULL_HANDLE;         // signalled: the GPU finished this slot's last frame
        VkSemaphore acquired = VK_NULL_HANDLE; // the acquired image is ready to be written
        ScreenshotBuffer drawing, window;
    };

    offline::WindowDevice& device_;
    const core::Device& d_;
    Window& window_;
    Scene& scene_;
    FrameLoopOptions options_;
    VkSurfaceFormatKHR format_;
    VkImageUsageFlags usage_; // of the swapchain images
    ImguiOverlay overlay_;
    Panel panel_;
    bool panelVisible_;
    Swapchain swapchain_;
    VkExtent2D swapchainFor_{0, 0}; // the framebuffer size the swapchain was made for
    bool swapchainStale_ = true;
    std::array<Slot, kFramesInFlight> slots_{};
    uint64_t frameIndex_ = 0;
    std::optional<uint32_t> lastSubmittedSlot_;

    void release();
    // The window's input since the last frame: to the panel (or the script) first, then the keys.
    ControlResult input(ViewSettings& view, const ViewSettings& initial, const PanelStats& stats);
    void recreateSwapchain(VkExtent2D framebuffer);
    // False when the swapchain went out of date before anything was submitted.
    bool drawFrame(const ViewSettings& view);
    void recordFrame(Slot& slot, uint32_t slotIndex, uint32_t imageIndex, const ViewSettings& view);
};

} // namespace charcoal::viewer
