// What charcoal_bench_pass measures on: a headless device, the Stanford bunny rasterized into our G-buffer
// at one extent, an RGBA8 sRGB output, and the floor every figure is a ratio against — a trivial fullscreen
// pass that reads the same two G-buffer texels per pixel and writes the same output.
#pragma once

#include "charcoal/charcoal.h"
#include "core/fullscreen_pass.h"
#include "offline/device/headless_device.h"
#include "offline/raster/mesh.h"
#include "offline/raster/raster_pass.h"

#include <functional>
#include <vector>

namespace charcoal::bench {

inline constexpr VkFormat kOutputFormat = VK_FORMAT_R8G8B8A8_SRGB;

class BenchScene {
public:
    BenchScene(offline::HeadlessDevice& device, const raster::Mesh& mesh, VkExtent2D extent);
    ~BenchScene();
    BenchScene(const BenchScene&) = delete;
    BenchScene& operator=(const BenchScene&) = delete;

    VkExtent2D extent() const { return extent_; }
    // The layout `charcoal render` draws (offline_renderer.cpp's rasterLayout()): the raster pass's two
    // images, with its view depth in the intensity image's w, so the lines' depth tests, the ground by
    // focus and the contact accents are in the figures.
    const GBufferLayout& layout() const { return layout_; }
    // A Context for this scene: its extent and output, the device's push descriptors, and layout()
    // declared, compiled at creation as an engine declares its own. Points at this scene's layout.
    ContextCreateInfo contextInfo(uint32_t framesInFlight) const;
    // The G-buffer and output as the pass's FrameInfo takes them (commandBuffer, frameIndex and Params to fill).
    FrameInfo frame() const;
    // Records the trivial pass with the same barriers the charcoal pass records in library mode.
    void recordTrivial(VkCommandBuffer cmd) const;

private:
    offline::HeadlessDevice& device_;
    VkExtent2D extent_;
    GBufferLayout layout_;
    raster::RasterTargets gbuffer_;
    core::Image output_;
    VkSampler sampler_ = VK_NULL_HANDLE;
    core::FullscreenPass trivialPass_;
    VkPipeline trivialPipeline_ = VK_NULL_HANDLE;
};

// Wall-clock milliseconds of one submission of `record`, from submit to fence.
// What a time is: the wall clock, or the CPU time of the whole process (lavapipe's rasterizer threads are
// ours), which other processes' load on the machine leaves alone as long as nothing is swapped out.
enum class Clock { Wall, ProcessCpu };

double submitMs(offline::HeadlessDevice& device, const std::function<void(VkCommandBuffer)>& record,
                Clock clock = Clock::Wall);
double median(std::vector<double> values);

// Median submit-to-fence times of several passes measured in one loop, one submission of each per
// iteration, so drift in machine load affects all of them alike. Each pass runs once untimed first.
std::vector<double> interleavedMedians(offline::HeadlessDevice& device,
                                       const std::vector<std::function<void(VkCommandBuffer)>>& passes,
                                       int iterations, Clock clock = Clock::Wall);

} // namespace charcoal::bench
