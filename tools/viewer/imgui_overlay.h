// tools/viewer/imgui_overlay.h — Dear ImGui (Debian's libimgui-dev, its GLFW and Vulkan backends) drawn over
// the drawing in the swapchain image, after the charcoal pass.
//
// The overlay owns the ImGui context and both backends for its lifetime, a descriptor pool for the font,
// and a render pass that loads the image (the drawing stays under the panel) and leaves it a colour
// attachment; framebuffers follow the swapchain. With nothing to draw (the panel hidden), recording draws
// nothing: the image's pixels are the pass's.
#pragma once

#include "charcoal/sync.h"
#include "offline/device/window_device.h"
#include "swapchain.h"

#include <vulkan/vulkan.h>

#include <vector>

struct GLFWwindow;

namespace charcoal::viewer {

// The state an image is in when the overlay's render pass loads it: a colour attachment, read and written.
inline constexpr ImageState kOverlayTarget{VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                           VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT |
                                               VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                                           VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};

class ImguiOverlay {
public:
    // Installs ImGui's GLFW callbacks after the window's own (ImGui calls them on), uploads the font.
    ImguiOverlay(offline::WindowDevice& device, GLFWwindow* window, VkFormat format, uint32_t imageCount);
    ~ImguiOverlay();
    ImguiOverlay(const ImguiOverlay&) = delete;
    ImguiOverlay& operator=(const ImguiOverlay&) = delete;

    // After every swapchain (re)creation: framebuffers for its images; detach() before the swapchain goes.
    void attach(const Swapchain& swapchain);
    void detach();
    // A frame of widgets: pollInput() (the backends read the window's input; a script may then replace it
    // in ImGui::GetIO()), newFrame(), the caller's widgets, endFrame().
    void pollInput();
    void newFrame();
    void endFrame();
    // Records the frame's widgets into the image (in kOverlayTarget); it stays in kOverlayTarget.
    void record(VkCommandBuffer cmd, uint32_t imageIndex, VkExtent2D extent);

private:
    // The render-pass entry points the pass itself never needs (it renders dynamically), loaded for the
    // overlay alone from the device's own vkGetDeviceProcAddr.
    struct RenderPassFunctions {
        PFN_vkCreateRenderPass createRenderPass = nullptr;
        PFN_vkDestroyRenderPass destroyRenderPass = nullptr;
        PFN_vkCreateFramebuffer createFramebuffer = nullptr;
        PFN_vkDestroyFramebuffer destroyFramebuffer = nullptr;
        PFN_vkCmdBeginRenderPass beginRenderPass = nullptr;
        PFN_vkCmdEndRenderPass endRenderPass = nullptr;
    };

    const core::Device& d_;
    RenderPassFunctions f_;
    VkDescriptorPool pool_ = VK_NULL_HANDLE;
    VkRenderPass renderPass_ = VK_NULL_HANDLE;
    std::vector<VkFramebuffer> framebuffers_;
    bool vulkanBackend_ = false, glfwBackend_ = false;

    void destroyFramebuffers();
    void release();
};

} // namespace charcoal::viewer
