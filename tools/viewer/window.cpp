#include "window.h"

#include "core/vk_check.h"
#include "offline/device/headless_device.h"

// Vulkan's types first: GLFW declares its Vulkan functions only when it sees them.
#include <GLFW/glfw3.h>
#include <vulkan/vulkan.h>

#include <algorithm>
#include <utility>

namespace charcoal::viewer {

namespace {

// GLFW keeps its last error per thread; reading it here avoids an error callback (which has no user pointer).
std::string lastGlfwError() {
    const char* description = nullptr;
    glfwGetError(&description);
    return description ? description : "no description";
}

WindowState& stateOf(GLFWwindow* window) {
    return *static_cast<WindowState*>(glfwGetWindowUserPointer(window));
}

void onKey(GLFWwindow* window, int key, int, int action, int mods) {
    if (action == GLFW_PRESS || action == GLFW_REPEAT)
        stateOf(window).events.keys.push_back({key, (mods & GLFW_MOD_SHIFT) != 0});
}

void onMouseButton(GLFWwindow* window, int button, int action, int) {
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    WindowState& state = stateOf(window);
    state.dragging = action == GLFW_PRESS;
    glfwGetCursorPos(window, &state.lastX, &state.lastY);
}

void onCursor(GLFWwindow* window, double x, double y) {
    WindowState& state = stateOf(window);
    if (!state.dragging) return;
    state.events.dragX += x - state.lastX;
    state.events.dragY += y - state.lastY;
    state.lastX = x;
    state.lastY = y;
}

void onScroll(GLFWwindow* window, double, double y) {
    stateOf(window).events.scroll += y;
}

} // namespace

GlfwSession::GlfwSession(PFN_vkGetInstanceProcAddr loader) {
#if GLFW_VERSION_MAJOR > 3 || (GLFW_VERSION_MAJOR == 3 && GLFW_VERSION_MINOR >= 4)
    glfwInitVulkanLoader(loader); // before glfwInit: GLFW then never opens a loader of its own
#endif
    if (!glfwInit())
        throw NoDisplay("no display: set DISPLAY or run under xvfb-run (GLFW: " + lastGlfwError() + ")");
    if (!glfwVulkanSupported()) {
        glfwTerminate();
        throw offline::NoVulkanDevice("GLFW found no Vulkan loader (Debian: apt-get install libvulkan1 "
                                      "mesa-vulkan-drivers)");
    }
    // GLFW 3.3 dlopens libvulkan.so.1 like offline::loadVulkanLoader, so the dynamic linker hands both the same
    // library; a different one (an LD_LIBRARY_PATH or RPATH quirk) would fail surface creation obscurely.
    auto glfwLoader = reinterpret_cast<PFN_vkGetInstanceProcAddr>(
        glfwGetInstanceProcAddress(nullptr, "vkGetInstanceProcAddr"));
    if (glfwLoader != loader) {
        glfwTerminate();
        throw Error(
            "GLFW opened a different Vulkan loader than the viewer's libvulkan.so.1: its surfaces would "
            "not belong to the viewer's instance");
    }
}

GlfwSession::~GlfwSession() {
    glfwTerminate();
}

std::vector<const char*> GlfwSession::requiredInstanceExtensions() const {
    uint32_t count = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&count);
    if (!names)
        throw offline::NoVulkanDevice(
            "the Vulkan loader cannot create window surfaces (GLFW: " + lastGlfwError() + ")");
    return {names, names + count};
}

Window::Window(VkExtent2D size, const std::string& title, WindowState& state) : state_(state) {
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API); // Vulkan presents: no GL context
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    window_ = glfwCreateWindow(int(size.width), int(size.height), title.c_str(), nullptr, nullptr);
    if (!window_)
        throw Error("cannot open a " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                    " window (GLFW: " + lastGlfwError() + ")");
    glfwSetWindowUserPointer(window_, &state_);
    glfwSetKeyCallback(window_, onKey);
    glfwSetMouseButtonCallback(window_, onMouseButton);
    glfwSetCursorPosCallback(window_, onCursor);
    glfwSetScrollCallback(window_, onScroll);
}

Window::~Window() {
    glfwDestroyWindow(window_);
}

VkSurfaceKHR Window::createSurface(VkInstance instance) const {
    // GLFW calls the platform's vkCreate*SurfaceKHR through its loader, which GlfwSession made sure is the
    // device's own (offline::loadVulkanLoader), so the instance handle is valid for it.
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    VkResult result = glfwCreateWindowSurface(instance, window_, nullptr, &surface);
    if (result != VK_SUCCESS)
        throw Error(std::string("cannot create a Vulkan surface for the window (") +
                    core::resultName(result) + ", GLFW: " + lastGlfwError() + ")");
    return surface;
}

VkExtent2D Window::framebufferExtent() const {
    int width = 0, height = 0;
    glfwGetFramebufferSize(window_, &width, &height);
    return {uint32_t(std::max(width, 0)), uint32_t(std::max(height, 0))};
}

bool Window::shouldClose() const {
    return glfwWindowShouldClose(window_);
}

void Window::setTitle(const std::string& title) const {
    glfwSetWindowTitle(window_, title.c_str());
}

void Window::requestSize(VkExtent2D size) const {
    glfwSetWindowSize(window_, int(size.width), int(size.height));
}

InputEvents Window::takeEvents() {
    return std::exchange(state_.events, InputEvents{});
}

} // namespace charcoal::viewer
