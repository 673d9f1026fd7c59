// The G-buffer pass for meshes: rasterizes a mesh with depth testing into the two images of the G-buffer
// contract (docs/gbuffer.md). It is one producer among others; engines bring their own.
#pragma once

#include "core/fullscreen_pass.h"
#include "core/resources.h"
#include "offline/raster/mesh.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace charcoal::raster {

inline constexpr VkFormat kNormalCoverageFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
inline constexpr VkFormat kIntensityUvFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
inline constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
// Every G-buffer image can be rendered to, read by the charcoal pass (as a storage image: the offline
// renderer's Context reads it so, ContextCreateInfo::gbufferStorageFormat; sampled by the tone abstraction
// and the key) and copied from (the EXR writer).
inline constexpr VkImageUsageFlags kGBufferUsage =
    VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
// The depth image is sampled (coverage from depth) and copied, never a storage image (D32 cannot be one).
inline constexpr VkImageUsageFlags kDepthUsage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;

struct RasterTargets {
    core::Image normalCoverage; // xyz world normal, w coverage (fractional with several samples)
    core::Image intensityUv;    // x Lambert intensity, yz surface UV, w view depth (0: background)
    core::Image depth;          // D32, standard Z (1 = far), cleared to 1; multisampled with several samples
    // With several samples: where the mesh is drawn, resolved into the two images above.
    core::Image multisampledNormalCoverage, multisampledIntensityUv;
    VkExtent2D extent{0, 0};
    uint32_t samples = 1;
};

// The two G-buffer images have SAMPLED and TRANSFER_SRC usage besides the attachment usage, so they can be
// read back (the EXR writer) or sampled (the charcoal pass). `samples` is 1 or a count the device supports
// for these formats (samplesSupported).
RasterTargets createRasterTargets(const core::Device& device, VkExtent2D extent, uint32_t samples = 1);
// Throws charcoal::Error naming the counts the device offers when `samples` is not one of them.
void requireSamplesSupported(const core::Device& device, uint32_t samples);
void destroyRasterTargets(const core::Device& device, RasterTargets& targets);

// A mesh in host-visible buffers the vertex stage reads directly: uploads are a memcpy, which suits a tool
// that draws each mesh a few times.
struct MeshBuffers {
    core::Buffer vertices;
    core::Buffer indices;
    uint32_t indexCount = 0;
};

MeshBuffers createMeshBuffers(const core::Device& device, const Mesh& mesh);
void destroyMeshBuffers(const core::Device& device, MeshBuffers& buffers);

struct RasterPass {
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkPipeline pipeline = VK_NULL_HANDLE;
    uint32_t samples = 1;
    // With several samples, the resolve to fractional coverage (shaders/gbuffer_resolve.frag).
    core::FullscreenPass resolve;
    VkPipeline resolvePipeline = VK_NULL_HANDLE;
    VkSampler resolveSampler = VK_NULL_HANDLE;
};

// For RasterTargets of the same sample count. `framesInFlight`: how many recorded frames may be pending at
// once (the resolve keeps a descriptor set for each).
RasterPass createRasterPass(const core::Device& device, uint32_t samples = 1, uint32_t framesInFlight = 1);
void destroyRasterPass(const core::Device& device, RasterPass& pass);

// Records the G-buffer pass: clears to background (coverage 0, normal 0, UV 0, depth 1), draws the mesh, and
// with several samples resolves them. The colour images end in the colorAttachmentWritten state, the depth
// image in depthAttachmentWritten. `slot` counts the frames in flight (any integer; taken modulo theirs).
void recordRasterPass(const core::Device& device, VkCommandBuffer cmd, const RasterPass& pass,
                      const MeshBuffers& mesh, const RasterTargets& targets, const glm::mat4& viewProjection,
                      glm::vec3 lightDirection, uint32_t slot = 0);

} // namespace charcoal::raster
