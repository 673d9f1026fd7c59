#include "bench/ablation.h"

#include "bench/bench_scene.h"
#include "core/barriers.h"
#include "core/samplers.h"
#include "passes/charcoal_descriptors.h"
#include "passes/drawing_uniforms.h"
#include "passes/push_constants.h"

#include "shaders/charcoal.frag.h"
#include "shaders/charcoal_without_contrast_noise.h"
#include "shaders/charcoal_without_every_stage.h"
#include "shaders/charcoal_without_gbuffer.h"
#include "shaders/charcoal_without_grain_noise.h"
#include "shaders/charcoal_without_lines.h"
#include "shaders/charcoal_without_marks.h"
#include "shaders/charcoal_without_output_decode.h"
#include "shaders/charcoal_without_paper.h"
#include "shaders/charcoal_without_random_noise.h"
#include "shaders/charcoal_without_tone_curve.h"
#include "shaders/shared/output_encoding.h"

#include <utility>

namespace charcoal::bench {

// The ablations sample the G-buffer, as the engine API does by default.
constexpr const ImageState& kSampled = imageStates::fragmentShaderSampled;

std::span<const AblationVariant> ablationVariants() {
    constexpr GrainModel coherent = GrainModel::Coherent, classic = GrainModel::Classic;
    static const AblationVariant variants[] = {
        {"coherent: whole pass", coherent, charcoal_frag_spirv, true},
        {"  without the tone abstraction", coherent, charcoal_frag_spirv, false},
        {"  without the G-buffer fetch and decode", coherent, charcoal_without_gbuffer_spirv, false},
        {"  without the grain-noise octaves", coherent, charcoal_without_grain_noise_spirv, true},
        {"  without the marks", coherent, charcoal_without_marks_spirv, true},
        {"  without the lines", coherent, charcoal_without_lines_spirv, true},
        {"  without the tone-curve lookup", coherent, charcoal_without_tone_curve_spirv, true},
        {"  without the baked-paper fetch", coherent, charcoal_without_paper_spirv, true},
        {"  without the sRGB-to-linear output decode", coherent, charcoal_without_output_decode_spirv, true},
        {"  without every stage above at once", coherent, charcoal_without_every_stage_spirv, false},
        {"  the abstraction's rows pass alone", coherent, charcoal_frag_spirv, true,
         AblationVariant::Alone::AbstractionRows},
        {"  the abstraction's two passes alone", coherent, charcoal_frag_spirv, true,
         AblationVariant::Alone::AbstractionPasses},
        {"classic: whole pass", classic, charcoal_frag_spirv},
        {"  without the G-buffer fetch and decode", classic, charcoal_without_gbuffer_spirv},
        {"  without the random-noise lookup", classic, charcoal_without_random_noise_spirv},
        {"  without the contrast-noise lookup", classic, charcoal_without_contrast_noise_spirv},
        {"  without the baked-paper fetch", classic, charcoal_without_paper_spirv},
        {"  without the sRGB-to-linear output decode", classic, charcoal_without_output_decode_spirv},
        {"  without every stage above at once", classic, charcoal_without_every_stage_spirv},
    };
    return variants;
}

AblatedPass::AblatedPass(offline::HeadlessDevice& device, VkExtent2D maxExtent) : device_(device) {
    const core::Device& d = device.device;
    pointSampler_ = core::createSampler(d, core::kPointClampSampler);
    pass_ = core::createFullscreenPass(d, passes::charcoalPassDesc(1, false));
    for (const AblationVariant& variant : ablationVariants()) {
        passes::PipelineVariants pipelines;
        pipelines.fragmentSpirv = variant.spirv;
        pipelines.outputFormat = kOutputFormat;
        pipelines.outputEncoding = shader::kOutputLinear; // the sRGB target decodes
        pipelines_.push_back(std::move(pipelines));
    }
    textures_ = textures::createTextureSet(d, 1);
    paper_ = passes::createPaperBake(d, maxExtent, 1, false);
    toneCurve_ = passes::createToneCurve(d, 1);
    abstraction_ = passes::createToneAbstraction(d, maxExtent, 1, false);
    toneKey_ = passes::createToneKey(d, 1, false);
    drawing_ = passes::createDrawingBuffer(d, 1);
}

AblatedPass::~AblatedPass() {
    const core::Device& d = device_.device;
    d.vk.vkDeviceWaitIdle(d.device);
    passes::destroyToneAbstraction(d, abstraction_);
    passes::destroyToneKey(d, toneKey_);
    passes::destroyDrawingBuffer(d, drawing_);
    passes::destroyToneCurve(d, toneCurve_);
    passes::destroyPaperBake(d, paper_);
    textures::destroyTextureSet(d, textures_);
    staging_.destroy(d);
    for (passes::PipelineVariants& pipelines : pipelines_)
        passes::destroyPipelineVariants(d, pipelines);
    core::destroyFullscreenPass(d, pass_);
    d.vk.vkDestroySampler(d.device, pointSampler_, d.allocator);
}

void AblatedPass::record(VkCommandBuffer cmd, const FrameInfo& given, size_t variant) {
    const core::Device& d = device_.device;
    FrameInfo frame = given;
    const AblationVariant& ablation = ablationVariants()[variant];
    frame.params.grain = ablation.grain;
    if (!ablation.abstraction) frame.params.abstraction = 0;
    const bool abstracts = passes::abstractsTone(frame.params);
    textures::updateTextures(d, textures_, cmd, 0, texels_, staging_, frame.params.seed, frame.params.alpha,
                             {true, true, frame.params.paperPattern});
    passes::updatePaperBake(d, paper_, cmd, 0,
                            passes::paperBakeKey(frame.params, frame.extent, frame.paperMotion), textures_);
    passes::updateToneCurve(d, toneCurve_, cmd, 0, frame.params);
    VkPipeline pipeline =
        passes::pipelineFor(d, pass_, pipelines_[variant],
                            {frame.gbuffer, frame.params.grain, frame.params.debugView, abstracts});
    core::ImageBarrierBatch<3> before, after;
    for (uint32_t i = 0; i < frame.gbuffer.imageCount; ++i) {
        const InputImage& image = frame.gbuffer.images[i];
        before.add(core::imageBarrier(image.image, image.before, imageStates::fragmentShaderSampled));
        after.add(core::imageBarrier(image.image, imageStates::fragmentShaderSampled, image.after));
    }
    before.add(
        core::imageBarrier(frame.output.image, frame.output.before, imageStates::colorAttachmentWritten));
    after.add(
        core::imageBarrier(frame.output.image, imageStates::colorAttachmentWritten, frame.output.after));
    const shader::CharcoalPushConstants pc = passes::packPushConstants(frame);
    const VkDescriptorBufferInfo drawing =
        passes::writeDrawingUniforms(d, drawing_, 0, passes::packDrawingUniforms(frame));
    before.record(d, cmd);
    const bool keys = passes::keysFromFrame(frame.params);
    const VkImageView key = keys ? toneKey_.bake.views[0] : VK_NULL_HANDLE;
    if (keys)
        passes::recordToneKey(d, toneKey_, cmd, 0, frame.gbuffer,
                              passes::charcoalDescriptors(frame.gbuffer, kSampled, pointSampler_, textures_,
                                                          paper_, toneCurve_, VK_NULL_HANDLE, VK_NULL_HANDLE),
                              drawing, pc);
    const passes::CharcoalDescriptors gbufferOnly = passes::charcoalDescriptors(
        frame.gbuffer, kSampled, pointSampler_, textures_, paper_, toneCurve_, VK_NULL_HANDLE, key);
    if (ablation.alone == AblationVariant::Alone::AbstractionRows) {
        core::recordBake(d, abstraction_.rows, cmd, passes::abstractionExtent(frame.extent), gbufferOnly, &pc,
                         0,
                         passes::pipelineFor(d, abstraction_.rows.pass, abstraction_.rowsPipelines,
                                             {frame.gbuffer, GrainModel::Coherent, DebugView::None, false}),
                         {&drawing, 1});
    } else if (abstracts) {
        passes::recordToneAbstraction(d, abstraction_, cmd, 0, frame.gbuffer, frame.extent, gbufferOnly,
                                      drawing, pc);
    }
    if (ablation.alone != AblationVariant::Alone::No) {
        after.record(d, cmd);
        return;
    }
    const passes::CharcoalDescriptors images =
        passes::charcoalDescriptors(frame.gbuffer, kSampled, pointSampler_, textures_, paper_, toneCurve_,
                                    abstracts ? abstraction_.columns.views[0] : VK_NULL_HANDLE, key);
    core::recordFullscreenDraw(
        d, cmd, pass_,
        {pipeline, {&frame.output.view, 1}, frame.extent, images, &pc, 0, {0, 0}, {&drawing, 1}});
    after.record(d, cmd);
}

} // namespace charcoal::bench
