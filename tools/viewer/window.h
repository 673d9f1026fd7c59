// tools/viewer/window.h — the GLFW side of the viewer: the library's lifetime, one window without a
// client API (Vulkan presents to it), its surface, and input callbacks that only record events.
//
// No global state: the callbacks reach the WindowState through glfwGetWindowUserPointer and append to its
// InputEvents; the frame loop takes them once per frame (takeEvents) and applies them (controls.h).
#pragma once

#include "charcoal/error.h"
#include "controls.h"

#include <vulkan/vulkan.h>

#include <string>
#include <vector>

struct GLFWwindow;

namespace charcoal::viewer {

// GLFW could not reach a display (no DISPLAY, or the X server refused the connection).
class NoDisplay : public Error {
public:
    using Error::Error;
};

// Initialises GLFW for the process's lifetime. Throws NoDisplay without a display and offline::NoVulkanDevice
// when GLFW finds no Vulkan loader. `loader` is the vkGetInstanceProcAddr the device is created with
// (offline::loadVulkanLoader): GLFW 3.4 is handed it, GLFW 3.3 opens libvulkan.so.1 itself and must find the
// same function there, else the surface would belong to another loader's instance (throws Error).
class GlfwSession {
public:
    explicit GlfwSession(PFN_vkGetInstanceProcAddr loader);
    ~GlfwSession();
    GlfwSession(const GlfwSession&) = delete;
    GlfwSession& operator=(const GlfwSession&) = delete;

    // The instance extensions a surface needs on this window system (VK_KHR_surface + the platform's).
    std::vector<const char*> requiredInstanceExtensions() const;
};

struct WindowState {
    InputEvents events;
    bool dragging = false;
    double lastX = 0, lastY = 0; // cursor position at the last callback while dragging
};

class Window {
public:
    // A resizable window of `size` screen coordinates. `state` must outlive the window.
    Window(VkExtent2D size, const std::string& title, WindowState& state);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    GLFWwindow* handle() const { return window_; }
    // Throws Error naming GLFW's message when the surface cannot be created.
    VkSurfaceKHR createSurface(VkInstance instance) const;
    // In pixels; 0x0 while minimised.
    VkExtent2D framebufferExtent() const;
    bool shouldClose() const;
    void setTitle(const std::string& title) const;
    // Asks the window system for a new size in screen coordinates (what a user's drag does); the framebuffer
    // follows once the window system has applied it.
    void requestSize(VkExtent2D size) const;
    // Everything the callbacks recorded since the last call.
    InputEvents takeEvents();

private:
    GLFWwindow* window_ = nullptr;
    WindowState& state_;
};

} // namespace charcoal::viewer
