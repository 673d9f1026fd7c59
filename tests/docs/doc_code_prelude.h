// What every C++ block of docs/integration.md is compiled after (doc_code.h, test_doc_code.cpp).
//
// The page's blocks are excerpts of samples/engine_integration, so they are checked against the sample's
// own headers (its real types: a renamed field or a changed signature fails here), and against the public
// header as installed. Declared below is only what the excerpts use that the sample keeps in its .cpp files
// (with the signatures it has there), and the interface of the render graph the page imagines.
#pragma once

#include <charcoal/charcoal.h>

#include "frame_loop.h" // the sample's: Engine, Gpu, GBuffer, Camera, FrameTarget, Image, ...

#include <glm/gtc/type_ptr.hpp>

#include <cstring>
#include <functional>
#include <span>
#include <vector>

namespace sample {

// charcoal_integration.cpp
charcoal::InputImage inputImage(const Image& image, const charcoal::ImageState& resting);
charcoal::GBufferInput describeGBuffer(const GBuffer& g, const Camera& camera, bool passLighting);
charcoal::Params drawingParams(charcoal::GrainModel grain);
void transitionAroundPass(VkCommandBuffer cmd, const GBuffer& g, const FrameTarget& target, bool intoPass);

// vulkan_bootstrap.cpp
bool hasExtension(std::span<const VkExtensionProperties> extensions, const char* name);
std::vector<VkExtensionProperties> deviceExtensions(VkPhysicalDevice gpu);

// window.cpp (built only with GLFW): the fields of its swapchain the page shows.
struct Swapchain {
    VkFormat format = VK_FORMAT_UNDEFINED;
    std::vector<VkImage> images;
    std::vector<VkImageView> views;
};
constexpr VkImageUsageFlags kSwapchainUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;

// "In the style of a typical frame graph": the interface the caller-mode example is written against.
using ResourceHandle = uint32_t;
enum class LoadOp { Load, Clear, DontCare };
class RenderGraph {
public:
    class Builder {
    public:
        void read(ResourceHandle, VkPipelineStageFlags2, VkAccessFlags2, VkImageLayout);
        void write(ResourceHandle, VkPipelineStageFlags2, VkAccessFlags2, VkImageLayout, LoadOp);
        void execute(std::function<void(VkCommandBuffer, uint32_t frameIndex)> record);
    };
    void addPass(const char* name, const std::function<void(Builder&)>& declare);
};

} // namespace sample
