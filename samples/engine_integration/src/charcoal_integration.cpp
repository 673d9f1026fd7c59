#include "charcoal_integration.h"

#include <glm/gtc/type_ptr.hpp>

#include <cstring>

namespace sample {

namespace {

// One of the engine's G-buffer images as charcoal sees it. Library mode transitions it from `before` and
// back to `after`; both are the resting state, because the next user is the next frame's G-buffer pass.
charcoal::InputImage inputImage(const Image& image, const charcoal::ImageState& resting) {
    charcoal::InputImage input;
    input.image = image.image;
    input.view = image.view;
    input.format = image.format;
    input.usage = image.usage;
    input.before = resting;
    input.after = resting;
    return input;
}

// Where the values live in this engine's G-buffer, which was not designed for charcoal.
charcoal::GBufferInput describeGBuffer(const GBuffer& g, const Camera& camera, bool passLighting) {
    charcoal::GBufferInput input;
    input.imageCount = 3;
    input.images[0] = inputImage(g.normals, kGBufferResting);  // R16G16_SFLOAT
    input.images[1] = inputImage(g.lighting, kGBufferResting); // R8G8B8A8_UNORM
    input.images[2] = inputImage(g.uv, kGBufferResting);       // R16G16_SFLOAT
    input.normal = {0, 0};                                     // image 0, channels R and G
    input.normalEncoding = charcoal::NormalEncoding::SignedOctahedral;
    input.normalSpace = charcoal::NormalSpace::View;
    std::memcpy(input.worldToView, glm::value_ptr(camera.worldToView), sizeof(input.worldToView));
    input.hasIntensity = !passLighting;
    input.intensity = {1, 0}; // image 1, channel R: the engine's own lighting, shadows included
    input.uv = {2, 0};        // image 2, channels R and G
    input.depth = inputImage(g.depth, kDepthResting);
    input.coverageSource = charcoal::CoverageSource::DepthReversed; // covered where depth > 0
    return input;
}

charcoal::Params drawingParams(charcoal::GrainModel grain) {
    charcoal::Params params; // the drawing, on Params{}' cream sheet
    params.grain = grain;
    if (grain == charcoal::GrainModel::Classic) {
        // The article's grain on the article's page, black on white, as `charcoal render --grain classic`.
        params.inkColor = charcoal::kArticleInkColor;
        params.paperColor = charcoal::kArticlePaperColor;
    }
    // World space, like every Params direction; with NormalSpace::View charcoal turns it into view space
    // with worldToView. Only read when the pass does the lighting (--pass-lighting).
    glm::vec3 light = keyLightDirection();
    params.light = {light.x, light.y, light.z};
    return params;
}

// Caller mode: what a render graph derives from Context::requirements() for the pass's reads and its
// write, in one batch each side. Here the "graph" knows every image's state before and after the pass.
void transitionAroundPass(VkCommandBuffer cmd, const GBuffer& g, const FrameTarget& target, bool intoPass) {
    const charcoal::PassRequirements pass = charcoal::Context::requirements();
    auto between = [&](const Image& image, const charcoal::ImageState& outside,
                       const charcoal::ImageState& inside) {
        return intoPass ? imageBarrier(image, outside, inside) : imageBarrier(image, inside, outside);
    };
    VkImageMemoryBarrier2 barriers[] = {
        between(g.normals, kGBufferResting, pass.gbuffer), between(g.lighting, kGBufferResting, pass.gbuffer),
        between(g.uv, kGBufferResting, pass.gbuffer), between(g.depth, kDepthResting, pass.depth),
        intoPass ? imageBarrier(target.image, VK_IMAGE_ASPECT_COLOR_BIT, target.before, pass.output)
                 : imageBarrier(target.image, VK_IMAGE_ASPECT_COLOR_BIT, pass.output, target.after)};
    pipelineBarrier(cmd, barriers);
}

} // namespace

charcoal::Context createCharcoalContext(const Gpu& gpu, VkExtent2D maxExtent, VkFormat outputFormat,
                                        charcoal::BarrierMode barrierMode) {
    charcoal::ContextCreateInfo info;
    info.instance = gpu.instance;
    info.physicalDevice = gpu.physicalDevice;
    info.device = gpu.device;
    info.queueFamilyIndex = gpu.queueFamily;
    info.getInstanceProcAddr = vkGetInstanceProcAddr; // the loader's; an engine using volk passes its own
    info.maxExtent = maxExtent;
    info.outputFormat = outputFormat;
    info.framesInFlight = kFramesInFlight;
    info.barrierMode = barrierMode;
    info.pushDescriptors = gpu.pushDescriptors; // only if the device was created with VK_KHR_push_descriptor
    return charcoal::Context(info);
}

void recordCharcoalPass(charcoal::Context& context, const CharcoalSettings& settings, VkCommandBuffer cmd,
                        uint32_t frameIndex, const GBuffer& gbuffer, const Camera& camera,
                        const FrameTarget& target) {
    charcoal::FrameInfo frame;
    frame.commandBuffer = cmd;
    frame.gbuffer = describeGBuffer(gbuffer, camera, settings.passLighting);
    frame.output = {target.image, target.view, target.format, target.usage, target.before, target.after};
    frame.extent = gbuffer.normals.extent;
    frame.frameIndex = frameIndex; // charcoal's slot is frameIndex % kFramesInFlight, like ours
    frame.params = drawingParams(settings.grain);
    if (settings.barrierMode == charcoal::BarrierMode::Library) {
        context.record(frame); // barriers from each image's `before` into the pass, and out to its `after`
        return;
    }
    transitionAroundPass(cmd, gbuffer, target, true);
    // No barrier on our images now. record() still checks before/after against each image's usage, so
    // they stay truthful (the same states as in library mode) rather than left at their defaults.
    context.record(frame);
    transitionAroundPass(cmd, gbuffer, target, false);
}

} // namespace sample
