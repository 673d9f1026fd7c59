// charcoal_bench_draw_floor: the least a program that draws a picture does on this driver, for
// bench/cold_start.sh to time beside `charcoal devices` and the real commands. It creates the device as
// the command line does (its persistent pipeline cache included), one fullscreen pipeline whose shader
// writes a gradient, draws it once into a small image, reads it back and writes a PNG. Whatever this
// costs above `charcoal devices`, every command that draws pays too.
//
// Usage: charcoal_bench_draw_floor OUT.png [WIDTH HEIGHT] (default 64 48)

#include "core/barriers.h"
#include "core/fullscreen_pass.h"
#include "core/resources.h"
#include "core/transfer.h"
#include "offline/device/headless_device.h"
#include "offline/io/png.h"

#include "shaders/draw_floor.frag.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

namespace {

int drawFloor(const char* out, VkExtent2D extent) {
    using namespace charcoal;
    offline::HeadlessDeviceOptions options;
    options.persistentPipelineCache = true; // as the command line keeps it (tools/charcoal/cli_common.cpp)
    offline::HeadlessDevice device = offline::createHeadlessDevice(options);
    const core::Device& d = device.device;
    constexpr VkFormat kFormat = VK_FORMAT_R8G8B8A8_SRGB;
    core::Image target = core::createImage(
        d, {extent, kFormat, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    const VkDeviceSize bytes = VkDeviceSize(extent.width) * extent.height * 4;
    core::Buffer readback =
        core::createBuffer(d, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, core::MemoryUse::Readback);
    core::FullscreenPass pass = core::createFullscreenPass(d, {0, 0, 1, false});
    VkPipeline pipeline = core::createFullscreenPipeline(d, pass, draw_floor_frag_spirv, kFormat);

    offline::submitAndWait(device, [&](VkCommandBuffer cmd) {
        VkImageMemoryBarrier2 toTarget =
            core::imageBarrier(target.image, imageStates::discard, imageStates::colorAttachmentWritten);
        core::pipelineBarrier(d, cmd, std::span(&toTarget, 1));
        core::recordFullscreenDraw(d, cmd, pass, {pipeline, {&target.view, 1}, extent, {}, nullptr, 0});
        VkImageMemoryBarrier2 toCopy =
            core::imageBarrier(target.image, imageStates::colorAttachmentWritten, imageStates::copySource);
        core::pipelineBarrier(d, cmd, std::span(&toCopy, 1));
        core::copyImageToHostBuffer(d, cmd, target.image, extent, readback.buffer);
    });
    core::invalidateBuffer(d, readback);
    io::ImageRgba8 image{extent.width, extent.height, std::vector<uint8_t>(size_t(bytes))};
    std::memcpy(image.pixels.data(), readback.mapped, size_t(bytes));
    io::writePng(out, image);

    d.vk.vkDestroyPipeline(d.device, pipeline, d.allocator);
    core::destroyFullscreenPass(d, pass);
    core::destroyBuffer(d, readback);
    core::destroyImage(d, target);
    offline::destroyHeadlessDevice(device);
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 2 && argc != 4) {
        std::fprintf(stderr, "usage: charcoal_bench_draw_floor OUT.png [WIDTH HEIGHT]\n");
        return 64;
    }
    const VkExtent2D extent{argc == 4 ? uint32_t(std::atoi(argv[2])) : 64u,
                            argc == 4 ? uint32_t(std::atoi(argv[3])) : 48u};
    if (extent.width == 0 || extent.height == 0 || extent.width > 16384 || extent.height > 16384) {
        std::fprintf(stderr, "charcoal_bench_draw_floor: WIDTH and HEIGHT must be 1 to 16384\n");
        return 64;
    }
    try {
        return drawFloor(argv[1], extent);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "charcoal_bench_draw_floor: %s\n", e.what());
        return 1;
    }
}
