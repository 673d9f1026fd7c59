/* charcoal/charcoal_c.h — the charcoal pass from C, or from any language that binds C (Python, Rust, C#),
 * or from C++ built with -fno-exceptions.
 *
 * The same pass as charcoal/charcoal.h (the primary API; read its comments for what each field means),
 * behind an opaque handle: every function returns a charcoal_result instead of throwing, and no exception
 * ever crosses this interface. The message of a failure is kept in the context it happened on
 * (charcoal_context_last_error), or written to the buffer charcoal_context_create is given: the library has
 * no global state, so several contexts on several threads each keep their own.
 *
 * Structures are plain C mirrors of the C++ ones, fields in snake_case. Fill them from the defaults
 * functions (charcoal_*_defaults), which give the C++ defaults, then set what you need: a zeroed structure
 * is not a valid description (the defaults are not all zero).
 */
#ifndef CHARCOAL_CHARCOAL_C_H
#define CHARCOAL_CHARCOAL_C_H

#include <vulkan/vulkan.h>

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct charcoal_context_T* charcoal_context;

typedef enum charcoal_result {
    CHARCOAL_SUCCESS = 0,
    /* A description was refused (a value out of range, a missing handle, a format or state that does not
     * fit): the message names the field and what to do. Nothing was created or recorded. */
    CHARCOAL_ERROR_INVALID_ARGUMENT = -1,
    /* A Vulkan call failed (out of device memory, a lost device): the message names the call and VkResult. */
    CHARCOAL_ERROR_VULKAN = -2,
    CHARCOAL_ERROR_OUT_OF_HOST_MEMORY = -3,
    /* Anything else: a bug in charcoal, please report the message. */
    CHARCOAL_ERROR_INTERNAL = -4
} charcoal_result;

/* charcoal::ImageState (charcoal/sync.h). */
typedef struct charcoal_image_state {
    VkPipelineStageFlags2 stages;
    VkAccessFlags2 access;
    VkImageLayout layout;
} charcoal_image_state;

/* The named states of charcoal::imageStates. */
typedef enum charcoal_named_state {
    CHARCOAL_STATE_DISCARD = 0,
    CHARCOAL_STATE_COLOR_ATTACHMENT_WRITTEN = 1,
    CHARCOAL_STATE_DEPTH_ATTACHMENT_WRITTEN = 2,
    CHARCOAL_STATE_FRAGMENT_SHADER_SAMPLED = 3,
    CHARCOAL_STATE_COPY_SOURCE = 4,
    CHARCOAL_STATE_COPY_DESTINATION = 5,
    CHARCOAL_STATE_PRESENT = 6,
    CHARCOAL_STATE_FRAGMENT_SHADER_READ_GENERAL = 7,
    CHARCOAL_STATE_COMPUTE_STORAGE_WRITTEN = 8
} charcoal_named_state;

charcoal_image_state charcoal_image_state_named(charcoal_named_state state);

typedef enum charcoal_barrier_mode {
    CHARCOAL_BARRIER_MODE_LIBRARY = 0,
    CHARCOAL_BARRIER_MODE_CALLER = 1
} charcoal_barrier_mode;

typedef enum charcoal_normal_encoding {
    CHARCOAL_NORMAL_SIGNED_XYZ = 0,
    CHARCOAL_NORMAL_UNORM_XYZ = 1,
    CHARCOAL_NORMAL_SIGNED_OCTAHEDRAL = 2,
    CHARCOAL_NORMAL_UNORM_OCTAHEDRAL = 3
} charcoal_normal_encoding;

typedef enum charcoal_normal_space {
    CHARCOAL_NORMAL_SPACE_WORLD = 0,
    CHARCOAL_NORMAL_SPACE_VIEW = 1
} charcoal_normal_space;

typedef enum charcoal_coverage_source {
    CHARCOAL_COVERAGE_CHANNEL = 0,
    CHARCOAL_COVERAGE_DEPTH = 1,
    CHARCOAL_COVERAGE_DEPTH_REVERSED = 2
} charcoal_coverage_source;

typedef enum charcoal_grain_anchor {
    CHARCOAL_GRAIN_ANCHOR_UV = 0,
    CHARCOAL_GRAIN_ANCHOR_POSITION = 1
} charcoal_grain_anchor;

typedef enum charcoal_grain_model {
    CHARCOAL_GRAIN_COHERENT = 0,
    CHARCOAL_GRAIN_CLASSIC = 1
} charcoal_grain_model;

/* charcoal::KeyMode: the key's white and black points from the frame, or the manual ones. */
typedef enum charcoal_key_mode { CHARCOAL_KEY_AUTO = 0, CHARCOAL_KEY_MANUAL = 1 } charcoal_key_mode;

/* charcoal::DebugView: CHARCOAL_DEBUG_VIEW_NONE (0) is the drawing; the others are its stages in the order
 * of charcoal/params.h. */
typedef uint32_t charcoal_debug_view;
#define CHARCOAL_DEBUG_VIEW_NONE 0u

/* charcoal::OutputLayer: the drawing, or its ink alone with alpha (docs/composite.md). */
typedef enum charcoal_output_layer {
    CHARCOAL_OUTPUT_LAYER_DRAWING = 0,
    CHARCOAL_OUTPUT_LAYER_INK = 1,
    CHARCOAL_OUTPUT_LAYER_INK_LINEAR = 2
} charcoal_output_layer;

/* charcoal::Medium: dark (charcoal, laid in the shadows) or light (white chalk, laid where the light falls). */
typedef enum charcoal_medium { CHARCOAL_MEDIUM_DARK = 0, CHARCOAL_MEDIUM_LIGHT = 1 } charcoal_medium;

/* charcoal::PaperPattern: an even wove page, or a laid one (the ribs of Ingres paper). */
typedef enum charcoal_paper_pattern {
    CHARCOAL_PAPER_PATTERN_WOVE = 0,
    CHARCOAL_PAPER_PATTERN_LAID = 1
} charcoal_paper_pattern;

typedef struct charcoal_vec2 {
    float x, y;
} charcoal_vec2;

typedef struct charcoal_vec3 {
    float x, y, z;
} charcoal_vec3;

/* charcoal::Params (charcoal/params.h), every field in its order there. */
typedef struct charcoal_params {
    charcoal_vec3 light;
    float ambient;
    float oversaturation;
    float alpha;
    float ratio;
    float u_scale;
    float v_scale;
    float grain_scale;
    charcoal_grain_model grain;
    float grain_size;
    float tooth;
    float abstraction;
    float exposure;
    charcoal_key_mode key;
    float white_point;
    float black_point;
    float key_gamma;
    float form_shadows;
    float line_weight;
    float line_width;
    float line_breaks;
    float line_wobble;
    float creases;
    float marks;
    float stroke_angle;
    float stroke_jitter;
    float stroke_spacing;
    float stroke_length;
    float stroke_follow;
    float stroke_planes;
    float stroke_wrap;
    float ground_lift;
    float ground_tone;
    float focus;
    float focus_range;
    float vignette;
    float contact;
    float ground_shadow;
    charcoal_debug_view debug_view;
    charcoal_output_layer layer;
    float paper_scale;
    charcoal_vec3 paper_light;
    float paper_relief;
    float paper_emboss;
    charcoal_paper_pattern paper_pattern;
    charcoal_vec3 ink_color;
    charcoal_vec3 paper_color;
    charcoal_medium medium;
    uint32_t seed;
} charcoal_params;

typedef struct charcoal_channel_ref {
    uint32_t image;
    uint32_t channel;
} charcoal_channel_ref;

/* charcoal::GBufferLayout. */
typedef struct charcoal_gbuffer_layout {
    charcoal_channel_ref normal;
    charcoal_normal_encoding normal_encoding;
    VkBool32 has_intensity;
    charcoal_channel_ref intensity;
    charcoal_channel_ref uv;
    charcoal_coverage_source coverage_source;
    charcoal_channel_ref coverage;
    charcoal_grain_anchor anchor;
    charcoal_channel_ref position;
    VkBool32 has_view_depth; /* the drawing's lines and focus (charcoal.h, GBufferLayout) */
    charcoal_channel_ref view_depth;
    VkBool32 has_object_id;
    charcoal_channel_ref object_id;
    VkBool32 has_ground;
    charcoal_channel_ref ground;
} charcoal_gbuffer_layout;

/* charcoal::InputImage. */
typedef struct charcoal_input_image {
    VkImage image;
    VkImageView view;
    VkFormat format;
    VkImageUsageFlags usage;
    charcoal_image_state before;
    charcoal_image_state after;
    VkExtent2D extent; /* {0, 0}: not declared, not checked */
    uint32_t layer;    /* the array layer the view shows */
} charcoal_input_image;

#define CHARCOAL_MAX_GBUFFER_IMAGES 4

/* charcoal::GBufferInput. */
typedef struct charcoal_gbuffer {
    charcoal_gbuffer_layout layout;
    charcoal_input_image images[CHARCOAL_MAX_GBUFFER_IMAGES];
    uint32_t image_count;
    charcoal_input_image depth;
    charcoal_normal_space normal_space;
    float world_to_view[16];
} charcoal_gbuffer;

/* charcoal::OutputImage. */
typedef struct charcoal_output_image {
    VkImage image;
    VkImageView view;
    VkFormat format;
    VkImageUsageFlags usage;
    charcoal_image_state before;
    charcoal_image_state after;
    VkExtent2D extent; /* {0, 0}: not declared, not checked */
    uint32_t layer;    /* the array layer the view shows */
} charcoal_output_image;

/* charcoal::MemoryRequest (charcoal/memory.h): what the pass needs a block for. */
typedef struct charcoal_memory_request {
    VkMemoryRequirements requirements;
    VkMemoryPropertyFlags
        required; /* 0 for images; HOST_VISIBLE | HOST_COHERENT for its CPU-written buffers */
    VkMemoryPropertyFlags preferred; /* DEVICE_LOCAL for images */
    VkBool32 image;                  /* an optimal-tiling image, else a buffer (bufferImageGranularity) */
} charcoal_memory_request;

/* charcoal::MemoryBlock (charcoal/memory.h): one block of the engine's device memory. */
typedef struct charcoal_memory_block {
    VkDeviceMemory memory;      /* VK_NULL_HANDLE: refused */
    VkDeviceSize offset;        /* a multiple of the requirements' alignment */
    uint32_t memory_type_index; /* allowed by the requirements, with every required flag */
    void* mapped;               /* host-visible requests: the block's first byte, mapped for its lifetime */
    void* user_data;            /* the allocator's own, given back to free */
} charcoal_memory_block;

/* charcoal::MemoryAllocator (charcoal/memory.h) as two callbacks and their `user` pointer: every block of
 * device memory the pass needs is asked of `allocate` instead of vkAllocateMemory, and given back to
 * `free`. The structure is copied at creation; `user` must outlive the context. */
typedef struct charcoal_memory_allocator {
    charcoal_memory_block (*allocate)(void* user, const charcoal_memory_request* request);
    void (*free)(void* user, const charcoal_memory_block* block);
    void* user;
} charcoal_memory_allocator;

/* charcoal::ContextCreateInfo. `layouts` (layout_count of them) is read only during creation. */
typedef struct charcoal_context_create_info {
    VkInstance instance;
    VkPhysicalDevice physical_device;
    VkDevice device;
    uint32_t queue_family_index;
    PFN_vkGetInstanceProcAddr get_instance_proc_addr;
    PFN_vkGetDeviceProcAddr get_device_proc_addr;
    VkPipelineCache pipeline_cache;
    const VkAllocationCallbacks* allocator;
    const charcoal_memory_allocator* memory_allocator; /* optional: NULL, the pass allocates its own */
    VkExtent2D max_extent;
    VkFormat output_format;
    /* VK_COLOR_SPACE_SRGB_NONLINEAR_KHR (the default), _EXTENDED_SRGB_LINEAR_EXT (scRGB, RGBA16F) or
     * _HDR10_ST2084_EXT (HDR10, A2B10G10R10 with frame paper_white_nits): the swapchain's imageColorSpace. */
    VkColorSpaceKHR output_color_space;
    uint32_t frames_in_flight;
    uint32_t views_per_frame;
    charcoal_barrier_mode barrier_mode;
    VkBool32 push_descriptors;
    VkBool32 debug_labels;
    /* charcoal::ContextCreateInfo::gbufferStorageFormat: VK_FORMAT_R16G16B16A16_SFLOAT or _R32G32B32A32_SFLOAT
     * to read the G-buffer as storage images in the frames whose colour images all have it and declare
     * VK_IMAGE_USAGE_STORAGE_BIT (charcoal_context_gbuffer_read_state names the state they are read in);
     * VK_FORMAT_UNDEFINED (0, the default): through samplers. */
    VkFormat gbuffer_storage_format;
    const charcoal_gbuffer_layout* layouts;
    uint32_t layout_count;
    charcoal_params params;
} charcoal_context_create_info;

/* charcoal::PaperMotion: offset in output pixels, zoom (1: none), roll in radians clockwise on the screen. */
typedef struct charcoal_paper_motion {
    charcoal_vec2 offset;
    float zoom;
    float roll;
} charcoal_paper_motion;

/* charcoal::FrameInfo. */
typedef struct charcoal_frame_info {
    VkCommandBuffer command_buffer;
    charcoal_gbuffer gbuffer;
    charcoal_output_image output;
    VkExtent2D extent;
    VkOffset2D input_offset;
    VkOffset2D output_offset;
    uint32_t frame_index;
    uint32_t view;
    charcoal_params params;
    VkQueryPool timestamp_query_pool;
    uint32_t first_timestamp_query;
    float paper_white_nits;
    charcoal_paper_motion paper_motion; /* dynamic paper: FrameInfo::paperMotion */
} charcoal_frame_info;

/* The C++ defaults. */
void charcoal_params_defaults(charcoal_params* params);
void charcoal_context_create_info_defaults(charcoal_context_create_info* info);
void charcoal_frame_info_defaults(charcoal_frame_info* frame);

/* Creates a context (charcoal::Context). On failure *context is NULL and, when error_message is not NULL,
 * the message is written there, cut to error_message_size bytes including its terminating zero. */
charcoal_result charcoal_context_create(const charcoal_context_create_info* info, charcoal_context* context,
                                        char* error_message, size_t error_message_size);

/* Records the pass (charcoal::Context::record). On failure nothing was recorded; the message is
 * charcoal_context_last_error(context). */
charcoal_result charcoal_context_record(charcoal_context context, const charcoal_frame_info* frame);

/* charcoal::Context::recordSetup and recordDraw: the pass drawn inside a rendering scope the caller
 * opened (caller barrier mode): the setup outside any scope, then the draw inside the caller's scope on
 * the output. On failure nothing was recorded; the message is charcoal_context_last_error(context). */
charcoal_result charcoal_context_record_setup(charcoal_context context, const charcoal_frame_info* frame);
charcoal_result charcoal_context_record_draw(charcoal_context context, const charcoal_frame_info* frame);

/* charcoal::Context::prepare: generates the textures `params` needs and compiles the pipelines they draw
 * with, ahead of a record(), on the calling thread. */
charcoal_result charcoal_context_prepare(charcoal_context context, const charcoal_params* params);

/* charcoal::Context::prepare(params, layouts): the same, and for `layouts` too (layout_count of them, read
 * only during the call): G-buffer layouts the context has not drawn yet. */
charcoal_result charcoal_context_prepare_layouts(charcoal_context context, const charcoal_params* params,
                                                 const charcoal_gbuffer_layout* layouts,
                                                 uint32_t layout_count);

/* charcoal::Context::isPrepared(params, layouts): sets *prepared to 1 when a prepare of `params` (and
 * `layouts`, layout_count of them, may be NULL when 0) has nothing left to do, 0 otherwise. */
charcoal_result charcoal_context_is_prepared(charcoal_context context, const charcoal_params* params,
                                             const charcoal_gbuffer_layout* layouts, uint32_t layout_count,
                                             int* prepared);

/* charcoal::MemoryReport: the device memory a context holds, as it allocated it. */
typedef struct charcoal_memory_report {
    uint64_t device_local_bytes; /* the textures, baked paper and tone curve, abstraction and key images */
    uint64_t host_visible_bytes; /* the staging and uniform buffers, and the textures prepare() staged */
    uint32_t allocations;        /* vkAllocateMemory calls not yet freed */
} charcoal_memory_report;

/* charcoal::Context::requirements(gbuffer).gbuffer: the state a frame with this G-buffer reads its colour
 * images in (with CHARCOAL_BARRIER_MODE_CALLER, the state to leave them in): GENERAL where the context
 * reads them as storage images, SHADER_READ_ONLY_OPTIMAL otherwise. */
charcoal_result charcoal_context_gbuffer_read_state(charcoal_context context, const charcoal_gbuffer* gbuffer,
                                                    charcoal_image_state* state);

/* charcoal::Context::setMaxExtent: the images sized by the largest extent made again at `max_extent`, when
 * the GPU no longer uses anything the context recorded. */
charcoal_result charcoal_context_set_max_extent(charcoal_context context, VkExtent2D max_extent);

/* charcoal::Context::memoryReport: fills *report with what the context holds now. */
charcoal_result charcoal_context_memory_report(charcoal_context context, charcoal_memory_report* report);

/* charcoal::Context::discardRecorded: the command buffers recorded into so far that were not submitted never
 * will be; the next record() rebuilds the context's own images. */
charcoal_result charcoal_context_discard_recorded(charcoal_context context);

/* The message of the calling thread's last failed call on `context` ("" after a success), so a prepare on a
 * loading thread and a record on the render thread each read their own. Valid until that thread's next
 * call on the same context. */
const char* charcoal_context_last_error(charcoal_context context);

/* Destroys the context once the GPU no longer uses anything it recorded. NULL is ignored. */
void charcoal_context_destroy(charcoal_context context);

#ifdef __cplusplus
}
#endif

#endif /* CHARCOAL_CHARCOAL_C_H */
