// The G-buffer pass for meshes: rasterizes a mesh with depth testing into the two images of the G-buffer
// contract (docs/gbuffer.md). It is one producer among others; engines bring their own.
#pragma once

#include "core/resources.h"
#include "offline/raster/mesh.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace charcoal::raster {

inline constexpr VkFormat kNormalCoverageFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
inline constexpr VkFormat kIntensityUvFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
inline constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
// Every G-buffer image can be rendered to, sampled (the charcoal pass) and copied from (the EXR writer).
inline constexpr VkImageUsageFlags kGBufferUsage =
    VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;

struct RasterTargets {
    core::Image normalCoverage; // xyz world normal, w coverage
    core::Image intensityUv;    // x Lambert intensity, yz surface UV
    core::Image depth;          // D32, standard Z (1 = far), cleared to 1
    VkExtent2D extent{0, 0};
};

// The images have SAMPLED and TRANSFER_SRC usage besides the attachment usage, so they can be read back
// (the EXR writer) or sampled (the charcoal pass).
RasterTargets createRasterTargets(const core::Device& device, VkExtent2D extent);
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
};

RasterPass createRasterPass(const core::Device& device);
void destroyRasterPass(const core::Device& device, RasterPass& pass);

// Records the G-buffer pass: clears to background (coverage 0, normal 0, UV 0, depth 1), draws the mesh.
// The colour images end in the colorAttachmentWritten state, the depth image in depthAttachmentWritten.
void recordRasterPass(const core::Device& device, VkCommandBuffer cmd, const RasterPass& pass,
                      const MeshBuffers& mesh, const RasterTargets& targets, const glm::mat4& viewProjection,
                      glm::vec3 lightDirection);

} // namespace charcoal::raster
