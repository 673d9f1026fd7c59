// The C interface (include/charcoal/charcoal_c.h) over charcoal::Context: conversions of the C mirrors into
// the C++ structures, and every exception caught at the boundary and turned into a charcoal_result.
#include "charcoal/charcoal_c.h"

#include "capi/field_count.h"
#include "charcoal/charcoal.h"
#include "core/vulkan_error.h"

#include <algorithm>
#include <cstring>
#include <memory>
#include <mutex>
#include <new>
#include <optional>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

// The mirrors must hold the same fields as the C++ structures: a field added on one side and not the other
// changes the size and stops the build here, rather than shifting every later field at run time.
static_assert(sizeof(charcoal_params) == sizeof(charcoal::Params),
              "charcoal_params mirrors charcoal::Params");
static_assert(sizeof(charcoal_image_state) == sizeof(charcoal::ImageState));
static_assert(sizeof(charcoal_memory_block) == sizeof(charcoal::MemoryBlock));
static_assert(CHARCOAL_MAX_GBUFFER_IMAGES == charcoal::kMaxGBufferImages);
static_assert(CHARCOAL_PAPER_PATTERN_LAID == uint32_t(charcoal::PaperPattern::Laid));
// The structures without arrays, field by field (capi/field_count.h).
using charcoal::capi::fieldCount;
static_assert(fieldCount<charcoal_gbuffer_layout>() == fieldCount<charcoal::GBufferLayout>());
static_assert(fieldCount<charcoal_input_image>() == fieldCount<charcoal::InputImage>());
static_assert(fieldCount<charcoal_output_image>() == fieldCount<charcoal::OutputImage>());
static_assert(fieldCount<charcoal_frame_info>() == fieldCount<charcoal::FrameInfo>());
static_assert(fieldCount<charcoal_paper_motion>() == fieldCount<charcoal::PaperMotion>());
static_assert(sizeof(charcoal_paper_motion) == sizeof(charcoal::PaperMotion));
static_assert(fieldCount<charcoal_context_create_info>() == fieldCount<charcoal::ContextCreateInfo>() + 1,
              "the C mirror spells ContextCreateInfo::layouts (a span) as a pointer and a count");

namespace {

// The C allocator's callbacks as a charcoal::MemoryAllocator; the handle owns it, declared before the
// Context so it outlives the blocks the Context gives back as it is destroyed.
class CMemoryAllocator final : public charcoal::MemoryAllocator {
public:
    explicit CMemoryAllocator(const charcoal_memory_allocator& c) : c_(c) {}
    charcoal::MemoryBlock allocate(const charcoal::MemoryRequest& r) override {
        const charcoal_memory_request request{r.requirements, r.required, r.preferred,
                                              r.image ? VK_TRUE : VK_FALSE};
        const charcoal_memory_block b = c_.allocate(c_.user, &request);
        return {b.memory, b.offset, b.memory_type_index, b.mapped, b.user_data};
    }
    void free(const charcoal::MemoryBlock& block) noexcept override {
        const charcoal_memory_block b{block.memory, block.offset, block.memoryTypeIndex, block.mapped,
                                      block.userData};
        c_.free(c_.user, &b);
    }

private:
    charcoal_memory_allocator c_;
};

} // namespace

struct charcoal_context_T {
    std::unique_ptr<CMemoryAllocator> memoryAllocator; // null without one
    charcoal::Context context;
    // Each thread's last message: prepare may run on a loading thread while record runs on the render
    // thread (charcoal::Context::prepare), and neither may write the string the other is reading. A thread
    // only ever touches its own entry, and the map's elements stay where they are as it grows.
    std::mutex errorsMutex;
    std::unordered_map<std::thread::id, std::string> errors;

    std::string& lastError() {
        std::lock_guard lock(errorsMutex);
        return errors[std::this_thread::get_id()];
    }
};

namespace {

using namespace charcoal;

ImageState toCpp(const charcoal_image_state& s) {
    return {s.stages, s.access, s.layout};
}
charcoal_image_state toC(const ImageState& s) {
    return {s.stages, s.access, s.layout};
}
Vec3 toCpp(const charcoal_vec3& v) {
    return {v.x, v.y, v.z};
}
charcoal_vec3 toC(const Vec3& v) {
    return {v.x, v.y, v.z};
}
ChannelRef toCpp(const charcoal_channel_ref& r) {
    return {r.image, r.channel};
}
charcoal_channel_ref toC(const ChannelRef& r) {
    return {r.image, r.channel};
}

Params toCpp(const charcoal_params& p) {
    Params q;
    q.light = toCpp(p.light);
    q.ambient = p.ambient;
    q.oversaturation = p.oversaturation;
    q.alpha = p.alpha;
    q.ratio = p.ratio;
    q.uScale = p.u_scale;
    q.vScale = p.v_scale;
    q.grainScale = p.grain_scale;
    q.grain = GrainModel(p.grain);
    q.grainSize = p.grain_size;
    q.tooth = p.tooth;
    q.abstraction = p.abstraction;
    q.exposure = p.exposure;
    q.key = KeyMode(p.key);
    q.whitePoint = p.white_point;
    q.blackPoint = p.black_point;
    q.keyGamma = p.key_gamma;
    q.formShadows = p.form_shadows;
    q.lineWeight = p.line_weight;
    q.lineWidth = p.line_width;
    q.lineBreaks = p.line_breaks;
    q.lineWobble = p.line_wobble;
    q.creases = p.creases;
    q.marks = p.marks;
    q.strokeAngle = p.stroke_angle;
    q.strokeJitter = p.stroke_jitter;
    q.strokeSpacing = p.stroke_spacing;
    q.strokeLength = p.stroke_length;
    q.strokeFollow = p.stroke_follow;
    q.strokePlanes = p.stroke_planes;
    q.strokeWrap = p.stroke_wrap;
    q.groundLift = p.ground_lift;
    q.groundTone = p.ground_tone;
    q.focus = p.focus;
    q.focusRange = p.focus_range;
    q.vignette = p.vignette;
    q.contact = p.contact;
    q.groundShadow = p.ground_shadow;
    q.debugView = DebugView(p.debug_view);
    q.layer = OutputLayer(p.layer);
    q.paperScale = p.paper_scale;
    q.paperLight = toCpp(p.paper_light);
    q.paperRelief = p.paper_relief;
    q.paperEmboss = p.paper_emboss;
    q.paperPattern = PaperPattern(p.paper_pattern);
    q.inkColor = toCpp(p.ink_color);
    q.paperColor = toCpp(p.paper_color);
    q.medium = Medium(p.medium);
    q.seed = p.seed;
    return q;
}

charcoal_params toC(const Params& q) {
    charcoal_params p;
    p.light = toC(q.light);
    p.ambient = q.ambient;
    p.oversaturation = q.oversaturation;
    p.alpha = q.alpha;
    p.ratio = q.ratio;
    p.u_scale = q.uScale;
    p.v_scale = q.vScale;
    p.grain_scale = q.grainScale;
    p.grain = charcoal_grain_model(q.grain);
    p.grain_size = q.grainSize;
    p.tooth = q.tooth;
    p.abstraction = q.abstraction;
    p.exposure = q.exposure;
    p.key = charcoal_key_mode(q.key);
    p.white_point = q.whitePoint;
    p.black_point = q.blackPoint;
    p.key_gamma = q.keyGamma;
    p.form_shadows = q.formShadows;
    p.line_weight = q.lineWeight;
    p.line_width = q.lineWidth;
    p.line_breaks = q.lineBreaks;
    p.line_wobble = q.lineWobble;
    p.creases = q.creases;
    p.marks = q.marks;
    p.stroke_angle = q.strokeAngle;
    p.stroke_jitter = q.strokeJitter;
    p.stroke_spacing = q.strokeSpacing;
    p.stroke_length = q.strokeLength;
    p.stroke_follow = q.strokeFollow;
    p.stroke_planes = q.strokePlanes;
    p.stroke_wrap = q.strokeWrap;
    p.ground_lift = q.groundLift;
    p.ground_tone = q.groundTone;
    p.focus = q.focus;
    p.focus_range = q.focusRange;
    p.vignette = q.vignette;
    p.contact = q.contact;
    p.ground_shadow = q.groundShadow;
    p.debug_view = charcoal_debug_view(q.debugView);
    p.layer = charcoal_output_layer(q.layer);
    p.paper_scale = q.paperScale;
    p.paper_light = toC(q.paperLight);
    p.paper_relief = q.paperRelief;
    p.paper_emboss = q.paperEmboss;
    p.paper_pattern = charcoal_paper_pattern(q.paperPattern);
    p.ink_color = toC(q.inkColor);
    p.paper_color = toC(q.paperColor);
    p.medium = charcoal_medium(q.medium);
    p.seed = q.seed;
    return p;
}

GBufferLayout toCpp(const charcoal_gbuffer_layout& l) {
    GBufferLayout g;
    g.normal = toCpp(l.normal);
    g.normalEncoding = NormalEncoding(l.normal_encoding);
    g.hasIntensity = l.has_intensity != VK_FALSE;
    g.intensity = toCpp(l.intensity);
    g.uv = toCpp(l.uv);
    g.coverageSource = CoverageSource(l.coverage_source);
    g.coverage = toCpp(l.coverage);
    g.anchor = GrainAnchor(l.anchor);
    g.position = toCpp(l.position);
    g.hasViewDepth = l.has_view_depth != VK_FALSE;
    g.viewDepth = toCpp(l.view_depth);
    g.hasObjectId = l.has_object_id != VK_FALSE;
    g.objectId = toCpp(l.object_id);
    g.hasGround = l.has_ground != VK_FALSE;
    g.ground = toCpp(l.ground);
    return g;
}

charcoal_gbuffer_layout toC(const GBufferLayout& g) {
    charcoal_gbuffer_layout l;
    l.normal = toC(g.normal);
    l.normal_encoding = charcoal_normal_encoding(g.normalEncoding);
    l.has_intensity = g.hasIntensity ? VK_TRUE : VK_FALSE;
    l.intensity = toC(g.intensity);
    l.uv = toC(g.uv);
    l.coverage_source = charcoal_coverage_source(g.coverageSource);
    l.coverage = toC(g.coverage);
    l.anchor = charcoal_grain_anchor(g.anchor);
    l.position = toC(g.position);
    l.has_view_depth = g.hasViewDepth ? VK_TRUE : VK_FALSE;
    l.view_depth = toC(g.viewDepth);
    l.has_object_id = g.hasObjectId ? VK_TRUE : VK_FALSE;
    l.object_id = toC(g.objectId);
    l.has_ground = g.hasGround ? VK_TRUE : VK_FALSE;
    l.ground = toC(g.ground);
    return l;
}

InputImage toCpp(const charcoal_input_image& i) {
    return {i.image, i.view, i.format, i.usage, toCpp(i.before), toCpp(i.after), i.extent, i.layer};
}
charcoal_input_image toC(const InputImage& i) {
    return {i.image, i.view, i.format, i.usage, toC(i.before), toC(i.after), i.extent, i.layer};
}

GBufferInput toCpp(const charcoal_gbuffer& g) {
    GBufferInput gbuffer;
    gbuffer = toCpp(g.layout);
    for (uint32_t i = 0; i < kMaxGBufferImages; ++i)
        gbuffer.images[i] = toCpp(g.images[i]);
    gbuffer.imageCount = g.image_count;
    gbuffer.depth = toCpp(g.depth);
    gbuffer.normalSpace = NormalSpace(g.normal_space);
    std::memcpy(gbuffer.worldToView, g.world_to_view, sizeof(gbuffer.worldToView));
    return gbuffer;
}

FrameInfo toCpp(const charcoal_frame_info& f) {
    FrameInfo frame;
    frame.commandBuffer = f.command_buffer;
    frame.gbuffer = toCpp(f.gbuffer);
    const charcoal_output_image& o = f.output;
    frame.output = {o.image, o.view, o.format, o.usage, toCpp(o.before), toCpp(o.after), o.extent, o.layer};
    frame.extent = f.extent;
    frame.inputOffset = f.input_offset;
    frame.outputOffset = f.output_offset;
    frame.frameIndex = f.frame_index;
    frame.view = f.view;
    frame.params = toCpp(f.params);
    frame.timestampQueryPool = f.timestamp_query_pool;
    frame.firstTimestampQuery = f.first_timestamp_query;
    frame.paperWhiteNits = f.paper_white_nits;
    frame.paperMotion = {
        {f.paper_motion.offset.x, f.paper_motion.offset.y}, f.paper_motion.zoom, f.paper_motion.roll};
    return frame;
}

// Runs `call`, turning whatever it throws into a result and a message: nothing may unwind into C.
template <typename Call> charcoal_result guarded(std::string& message, Call&& call) noexcept {
    try {
        call();
        message.clear();
        return CHARCOAL_SUCCESS;
    } catch (const core::VulkanError& e) {
        message = e.what();
        return CHARCOAL_ERROR_VULKAN;
    } catch (const Error& e) {
        message = e.what();
        return CHARCOAL_ERROR_INVALID_ARGUMENT;
    } catch (const std::bad_alloc&) {
        message = "out of host memory";
        return CHARCOAL_ERROR_OUT_OF_HOST_MEMORY;
    } catch (const std::exception& e) {
        message = std::string("internal error: ") + e.what();
        return CHARCOAL_ERROR_INTERNAL;
    } catch (...) {
        message = "internal error: an unknown exception";
        return CHARCOAL_ERROR_INTERNAL;
    }
}

void copyMessage(const std::string& message, char* out, size_t size) {
    if (!out || size == 0) return;
    size_t n = std::min(message.size(), size - 1);
    std::memcpy(out, message.data(), n);
    out[n] = '\0';
}

} // namespace

extern "C" {

charcoal_image_state charcoal_image_state_named(charcoal_named_state state) {
    switch (state) {
    case CHARCOAL_STATE_COLOR_ATTACHMENT_WRITTEN:
        return toC(imageStates::colorAttachmentWritten);
    case CHARCOAL_STATE_DEPTH_ATTACHMENT_WRITTEN:
        return toC(imageStates::depthAttachmentWritten);
    case CHARCOAL_STATE_FRAGMENT_SHADER_SAMPLED:
        return toC(imageStates::fragmentShaderSampled);
    case CHARCOAL_STATE_COPY_SOURCE:
        return toC(imageStates::copySource);
    case CHARCOAL_STATE_COPY_DESTINATION:
        return toC(imageStates::copyDestination);
    case CHARCOAL_STATE_PRESENT:
        return toC(imageStates::present);
    case CHARCOAL_STATE_FRAGMENT_SHADER_READ_GENERAL:
        return toC(imageStates::fragmentShaderReadGeneral);
    case CHARCOAL_STATE_COMPUTE_STORAGE_WRITTEN:
        return toC(imageStates::computeStorageWritten);
    case CHARCOAL_STATE_DISCARD:
    default:
        return toC(imageStates::discard);
    }
}

void charcoal_params_defaults(charcoal_params* params) {
    if (params) *params = toC(Params{});
}

void charcoal_context_create_info_defaults(charcoal_context_create_info* info) {
    if (!info) return;
    const ContextCreateInfo d;
    *info = {};
    info->queue_family_index = d.queueFamilyIndex;
    info->max_extent = d.maxExtent;
    info->output_format = d.outputFormat;
    info->output_color_space = d.outputColorSpace;
    info->frames_in_flight = d.framesInFlight;
    info->views_per_frame = d.viewsPerFrame;
    info->barrier_mode = charcoal_barrier_mode(d.barrierMode);
    info->push_descriptors = d.pushDescriptors ? VK_TRUE : VK_FALSE;
    info->debug_labels = d.debugLabels ? VK_TRUE : VK_FALSE;
    info->params = toC(d.params);
}

void charcoal_frame_info_defaults(charcoal_frame_info* frame) {
    if (!frame) return;
    const FrameInfo d;
    *frame = {};
    frame->command_buffer = d.commandBuffer;
    frame->gbuffer.layout = toC(d.gbuffer.layout());
    for (uint32_t i = 0; i < kMaxGBufferImages; ++i)
        frame->gbuffer.images[i] = toC(d.gbuffer.images[i]);
    frame->gbuffer.image_count = d.gbuffer.imageCount;
    frame->gbuffer.depth = toC(d.gbuffer.depth);
    frame->gbuffer.normal_space = charcoal_normal_space(d.gbuffer.normalSpace);
    std::memcpy(frame->gbuffer.world_to_view, d.gbuffer.worldToView, sizeof(d.gbuffer.worldToView));
    const OutputImage& o = d.output;
    frame->output = {o.image, o.view, o.format, o.usage, toC(o.before), toC(o.after), o.extent, o.layer};
    frame->extent = d.extent;
    frame->input_offset = d.inputOffset;
    frame->output_offset = d.outputOffset;
    frame->frame_index = d.frameIndex;
    frame->view = d.view;
    frame->params = toC(d.params);
    frame->timestamp_query_pool = d.timestampQueryPool;
    frame->first_timestamp_query = d.firstTimestampQuery;
    frame->paper_white_nits = d.paperWhiteNits;
    const PaperMotion& m = d.paperMotion;
    frame->paper_motion = {{m.offset.x, m.offset.y}, m.zoom, m.roll};
}

charcoal_result charcoal_context_create(const charcoal_context_create_info* info, charcoal_context* context,
                                        char* error_message, size_t error_message_size) {
    std::string message;
    if (context) *context = nullptr;
    charcoal_result result = guarded(message, [&] {
        if (!info) throw Error("charcoal_context_create: info is NULL");
        if (!context) throw Error("charcoal_context_create: context (where the handle goes) is NULL");
        if (info->layout_count && !info->layouts)
            throw Error("charcoal_context_create_info::layouts is NULL but layout_count is " +
                        std::to_string(info->layout_count));
        std::vector<GBufferLayout> layouts;
        for (uint32_t i = 0; i < info->layout_count; ++i)
            layouts.push_back(toCpp(info->layouts[i]));
        ContextCreateInfo c;
        c.instance = info->instance;
        c.physicalDevice = info->physical_device;
        c.device = info->device;
        c.queueFamilyIndex = info->queue_family_index;
        c.getInstanceProcAddr = info->get_instance_proc_addr;
        c.getDeviceProcAddr = info->get_device_proc_addr;
        c.pipelineCache = info->pipeline_cache;
        c.allocator = info->allocator;
        std::unique_ptr<CMemoryAllocator> memoryAllocator;
        if (const charcoal_memory_allocator* m = info->memory_allocator) {
            if (!m->allocate || !m->free)
                throw Error(
                    "charcoal_context_create_info::memory_allocator needs both callbacks: allocate is " +
                    std::string(m->allocate ? "set" : "NULL") + ", free is " +
                    std::string(m->free ? "set" : "NULL"));
            memoryAllocator = std::make_unique<CMemoryAllocator>(*m);
            c.memoryAllocator = memoryAllocator.get();
        }
        c.maxExtent = info->max_extent;
        c.outputFormat = info->output_format;
        c.outputColorSpace = info->output_color_space;
        c.framesInFlight = info->frames_in_flight;
        c.viewsPerFrame = info->views_per_frame;
        c.barrierMode = BarrierMode(info->barrier_mode);
        c.pushDescriptors = info->push_descriptors != VK_FALSE;
        c.debugLabels = info->debug_labels != VK_FALSE;
        c.gbufferStorageFormat = info->gbuffer_storage_format;
        c.layouts = layouts;
        c.params = toCpp(info->params);
        *context = new charcoal_context_T{std::move(memoryAllocator), Context(c), {}, {}};
    });
    copyMessage(message, error_message, error_message_size);
    return result;
}

charcoal_result charcoal_context_gbuffer_read_state(charcoal_context context, const charcoal_gbuffer* gbuffer,
                                                    charcoal_image_state* state) {
    if (!context) return CHARCOAL_ERROR_INVALID_ARGUMENT;
    return guarded(context->lastError(), [&] {
        if (!gbuffer) throw Error("charcoal_context_gbuffer_read_state: gbuffer is NULL");
        if (!state) throw Error("charcoal_context_gbuffer_read_state: state (where it goes) is NULL");
        *state = toC(context->context.requirements(toCpp(*gbuffer)).gbuffer);
    });
}

charcoal_result charcoal_context_record(charcoal_context context, const charcoal_frame_info* frame) {
    if (!context) return CHARCOAL_ERROR_INVALID_ARGUMENT; // no context to keep the message in
    return guarded(context->lastError(), [&] {
        if (!frame) throw Error("charcoal_context_record: frame is NULL");
        context->context.record(toCpp(*frame));
    });
}

charcoal_result charcoal_context_record_setup(charcoal_context context, const charcoal_frame_info* frame) {
    if (!context) return CHARCOAL_ERROR_INVALID_ARGUMENT;
    return guarded(context->lastError(), [&] {
        if (!frame) throw Error("charcoal_context_record_setup: frame is NULL");
        context->context.recordSetup(toCpp(*frame));
    });
}

charcoal_result charcoal_context_record_draw(charcoal_context context, const charcoal_frame_info* frame) {
    if (!context) return CHARCOAL_ERROR_INVALID_ARGUMENT;
    return guarded(context->lastError(), [&] {
        if (!frame) throw Error("charcoal_context_record_draw: frame is NULL");
        context->context.recordDraw(toCpp(*frame));
    });
}

charcoal_result charcoal_context_prepare(charcoal_context context, const charcoal_params* params) {
    if (!context) return CHARCOAL_ERROR_INVALID_ARGUMENT;
    return guarded(context->lastError(), [&] {
        if (!params) throw Error("charcoal_context_prepare: params is NULL");
        context->context.prepare(toCpp(*params));
    });
}

namespace {
// `layout_count` layouts from `layouts`, refused by name (`call`) when NULL with a count.
std::vector<GBufferLayout> layoutsOf(const char* call, const charcoal_gbuffer_layout* layouts,
                                     uint32_t layout_count) {
    if (layout_count && !layouts)
        throw Error(std::string(call) + ": layouts is NULL but layout_count is " +
                    std::to_string(layout_count));
    std::vector<GBufferLayout> converted;
    for (uint32_t i = 0; i < layout_count; ++i)
        converted.push_back(toCpp(layouts[i]));
    return converted;
}
} // namespace

charcoal_result charcoal_context_prepare_layouts(charcoal_context context, const charcoal_params* params,
                                                 const charcoal_gbuffer_layout* layouts,
                                                 uint32_t layout_count) {
    if (!context) return CHARCOAL_ERROR_INVALID_ARGUMENT;
    return guarded(context->lastError(), [&] {
        if (!params) throw Error("charcoal_context_prepare_layouts: params is NULL");
        context->context.prepare(toCpp(*params),
                                 layoutsOf("charcoal_context_prepare_layouts", layouts, layout_count));
    });
}

charcoal_result charcoal_context_is_prepared(charcoal_context context, const charcoal_params* params,
                                             const charcoal_gbuffer_layout* layouts, uint32_t layout_count,
                                             int* prepared) {
    if (!context) return CHARCOAL_ERROR_INVALID_ARGUMENT;
    return guarded(context->lastError(), [&] {
        if (!params) throw Error("charcoal_context_is_prepared: params is NULL");
        if (!prepared) throw Error("charcoal_context_is_prepared: prepared is NULL");
        *prepared = context->context.isPrepared(
                        toCpp(*params), layoutsOf("charcoal_context_is_prepared", layouts, layout_count))
                        ? 1
                        : 0;
    });
}

charcoal_result charcoal_context_memory_report(charcoal_context context, charcoal_memory_report* report) {
    if (!context) return CHARCOAL_ERROR_INVALID_ARGUMENT;
    return guarded(context->lastError(), [&] {
        if (!report) throw Error("charcoal_context_memory_report: report is NULL");
        const MemoryReport r = context->context.memoryReport();
        *report = {r.deviceLocalBytes, r.hostVisibleBytes, r.allocations};
    });
}

charcoal_result charcoal_context_set_max_extent(charcoal_context context, VkExtent2D max_extent) {
    if (!context) return CHARCOAL_ERROR_INVALID_ARGUMENT;
    return guarded(context->lastError(), [&] { context->context.setMaxExtent(max_extent); });
}

charcoal_result charcoal_context_discard_recorded(charcoal_context context) {
    if (!context) return CHARCOAL_ERROR_INVALID_ARGUMENT;
    return guarded(context->lastError(), [&] { context->context.discardRecorded(); });
}

const char* charcoal_context_last_error(charcoal_context context) {
    return context ? context->lastError().c_str() : "charcoal_context_last_error: context is NULL";
}

void charcoal_context_destroy(charcoal_context context) {
    delete context;
}

} // extern "C"
