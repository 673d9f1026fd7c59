#include "imgui_overlay.h"

#include "charcoal/error.h"
#include "core/vk_check.h"

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>
#include <imgui.h>

#include <algorithm>

namespace charcoal::viewer {

namespace {

// ImGui reports Vulkan failures through a plain function pointer: thrown on as the tools' Error.
void checkImguiResult(VkResult result) {
    if (result < 0) throw Error(std::string("Dear ImGui's Vulkan backend: ") + core::resultName(result));
}

template <typename Function> Function loadDeviceFunction(const core::Device& d, const char* name) {
    PFN_vkVoidFunction f = d.vki.vkGetDeviceProcAddr(d.device, name);
    if (!f) throw Error(std::string("the device lacks ") + name);
    return reinterpret_cast<Function>(f);
}

VkRenderPass createOverlayRenderPass(const core::Device& d, PFN_vkCreateRenderPass create, VkFormat format) {
    VkAttachmentDescription color{};
    color.format = format;
    color.samples = VK_SAMPLE_COUNT_1_BIT;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD; // the drawing under the panel
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    color.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    color.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    color.initialLayout = kOverlayTarget.layout;
    color.finalLayout = kOverlayTarget.layout;
    VkAttachmentReference reference{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &reference;
    // The caller's barriers bring the image into and out of kOverlayTarget; these say the same to the pass.
    VkSubpassDependency dependencies[2]{};
    dependencies[0].srcSubpass = VK_SUBPASS_EXTERNAL;
    dependencies[0].dstSubpass = 0;
    dependencies[0].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    dependencies[0].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    dependencies[0].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    dependencies[0].dstAccessMask =
        VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    dependencies[1].srcSubpass = 0;
    dependencies[1].dstSubpass = VK_SUBPASS_EXTERNAL;
    dependencies[1].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    dependencies[1].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    dependencies[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    dependencies[1].dstAccessMask =
        VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    info.attachmentCount = 1;
    info.pAttachments = &color;
    info.subpassCount = 1;
    info.pSubpasses = &subpass;
    info.dependencyCount = 2;
    info.pDependencies = dependencies;
    VkRenderPass pass = VK_NULL_HANDLE;
    CHARCOAL_VK_CHECK(create(d.device, &info, d.allocator, &pass));
    return pass;
}

} // namespace

ImguiOverlay::ImguiOverlay(offline::WindowDevice& device, GLFWwindow* window, VkFormat format,
                           uint32_t imageCount)
    : d_(device.base.device) {
    f_.createRenderPass = loadDeviceFunction<PFN_vkCreateRenderPass>(d_, "vkCreateRenderPass");
    f_.destroyRenderPass = loadDeviceFunction<PFN_vkDestroyRenderPass>(d_, "vkDestroyRenderPass");
    f_.createFramebuffer = loadDeviceFunction<PFN_vkCreateFramebuffer>(d_, "vkCreateFramebuffer");
    f_.destroyFramebuffer = loadDeviceFunction<PFN_vkDestroyFramebuffer>(d_, "vkDestroyFramebuffer");
    f_.beginRenderPass = loadDeviceFunction<PFN_vkCmdBeginRenderPass>(d_, "vkCmdBeginRenderPass");
    f_.endRenderPass = loadDeviceFunction<PFN_vkCmdEndRenderPass>(d_, "vkCmdEndRenderPass");
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    try {
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr; // no imgui.ini in the working directory: the panel starts the same each run
        ImGui::StyleColorsDark();
        if (!ImGui_ImplGlfw_InitForVulkan(window, true))
            throw Error("Dear ImGui's GLFW backend did not start");
        glfwBackend_ = true;

        VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 4}; // the font atlas, and room
        VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
        poolInfo.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
        poolInfo.maxSets = 4;
        poolInfo.poolSizeCount = 1;
        poolInfo.pPoolSizes = &size;
        CHARCOAL_VK_CHECK(d_.vk.vkCreateDescriptorPool(d_.device, &poolInfo, d_.allocator, &pool_));
        renderPass_ = createOverlayRenderPass(d_, f_.createRenderPass, format);

        ImGui_ImplVulkan_InitInfo info{};
        info.Instance = d_.instance;
        info.PhysicalDevice = d_.physicalDevice;
        info.Device = d_.device;
        info.QueueFamily = d_.queueFamily;
        info.Queue = device.base.queue;
        info.PipelineCache = d_.pipelineCache;
        info.DescriptorPool = pool_;
        info.Subpass = 0;
        // The backend keeps ImageCount sets of vertex buffers and cycles them per recorded frame: at least
        // as many as the frames in flight, so a set is reused only after its frame's fence was waited for.
        info.MinImageCount = std::max(imageCount, 2u);
        info.ImageCount = std::max(imageCount, 2u);
        info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
        info.Allocator = d_.allocator;
        info.CheckVkResultFn = checkImguiResult;
        if (!ImGui_ImplVulkan_Init(&info, renderPass_))
            throw Error("Dear ImGui's Vulkan backend did not start");
        vulkanBackend_ = true;
        offline::submitAndWait(device.base,
                               [](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
        ImGui_ImplVulkan_DestroyFontUploadObjects();
    } catch (...) {
        release();
        throw;
    }
}

ImguiOverlay::~ImguiOverlay() {
    release();
}

void ImguiOverlay::release() {
    if (d_.device) d_.vk.vkDeviceWaitIdle(d_.device);
    destroyFramebuffers();
    if (vulkanBackend_) ImGui_ImplVulkan_Shutdown();
    if (glfwBackend_) ImGui_ImplGlfw_Shutdown();
    vulkanBackend_ = glfwBackend_ = false;
    if (renderPass_) f_.destroyRenderPass(d_.device, renderPass_, d_.allocator);
    if (pool_) d_.vk.vkDestroyDescriptorPool(d_.device, pool_, d_.allocator);
    renderPass_ = VK_NULL_HANDLE;
    pool_ = VK_NULL_HANDLE;
    if (ImGui::GetCurrentContext()) ImGui::DestroyContext();
}

void ImguiOverlay::destroyFramebuffers() {
    for (VkFramebuffer framebuffer : framebuffers_)
        f_.destroyFramebuffer(d_.device, framebuffer, d_.allocator);
    framebuffers_.clear();
}

void ImguiOverlay::detach() {
    destroyFramebuffers(); // the caller waited for the GPU before recreating the swapchain
}

void ImguiOverlay::attach(const Swapchain& swapchain) {
    destroyFramebuffers();
    for (VkImageView view : swapchain.views) {
        VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
        info.renderPass = renderPass_;
        info.attachmentCount = 1;
        info.pAttachments = &view;
        info.width = swapchain.extent.width;
        info.height = swapchain.extent.height;
        info.layers = 1;
        VkFramebuffer framebuffer = VK_NULL_HANDLE;
        CHARCOAL_VK_CHECK(f_.createFramebuffer(d_.device, &info, d_.allocator, &framebuffer));
        framebuffers_.push_back(framebuffer);
    }
}

void ImguiOverlay::pollInput() {
    ImGui_ImplVulkan_NewFrame();
    ImGui_ImplGlfw_NewFrame();
}

void ImguiOverlay::newFrame() {
    ImGui::NewFrame();
}

void ImguiOverlay::endFrame() {
    ImGui::Render();
}

void ImguiOverlay::record(VkCommandBuffer cmd, uint32_t imageIndex, VkExtent2D extent) {
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = renderPass_;
    begin.framebuffer = framebuffers_.at(imageIndex);
    begin.renderArea = {{0, 0}, extent};
    f_.beginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd);
    f_.endRenderPass(cmd);
}

} // namespace charcoal::viewer
