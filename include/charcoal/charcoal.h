// charcoal/charcoal.h — a charcoal-drawing pass for Vulkan 1.3 renderers.
//
// Integration guide
// -----------------
// Where it goes: after your G-buffer is written and before anything drawn over the picture (UI, debug
// overlays). The pass is one fullscreen draw that reads your G-buffer (up to four colour images and
// optionally depth, in the encodings of GBufferInput) and writes one colour target; it replaces your
// lighting/tonemapping output for the frames that should look drawn. docs/integration.md walks through it.
//
// What it needs from you:
//   * your VkInstance, VkPhysicalDevice, VkDevice, the queue family you record for, and your
//     vkGetInstanceProcAddr (vkGetDeviceProcAddr optional). The device must have Vulkan 1.3 with the
//     dynamicRendering and synchronization2 features enabled.
//   * each frame, a command buffer in the recording state outside any render pass, the G-buffer images
//     with SAMPLED usage (roles and encodings: GBufferInput, docs/gbuffer.md), and an output image with
//     COLOR_ATTACHMENT usage. Declare each image's format and usage: the pass checks them by name.
//
// What it does and never does:
//   * records commands into your command buffer: in BarrierMode::Library, barriers on the images you pass
//     (from the state you declare to the state you ask for; none in BarrierMode::Caller), uploads of its
//     own textures when the seed or alpha changes, bakes of its paper and tone curve when they change, the
//     tone abstraction's two passes (coherent grain), one draw;
//   * never creates devices or queues, never submits, never waits, never touches images you did not pass;
//   * owns a few small resources (pipeline, samplers, descriptor sets unless push descriptors are used,
//     four noise textures, the baked paper term at maxExtent, the tone abstraction's images, one staging
//     buffer per frame in flight), all created by the constructor and freed by the destructor (pipelines
//     for looks and layouts not known at creation are added by prepare() or record(), and prepare()
//     stages the textures of the looks it prepares in buffers of their own, 1.7-2.1 MB each, the four most
//     recent kept); nothing is allocated per frame.
//
// Frames in flight and views: record() uses the resources of slot (frameIndex % framesInFlight, view). The
// caller guarantees the GPU has finished the command buffer previously recorded with the same slot (the
// usual fence per frame). Several passes in one frame (two eyes, split screen) each take a view of their
// own: declare ContextCreateInfo::viewsPerFrame and number them with FrameInfo::view. frameIndex may be a
// counter or the slot itself (f % framesInFlight); a view recorded twice in a row with the same frameIndex
// is refused: the second record() would overwrite resources the first one's commands read. (So with
// framesInFlight 1, pass a counter: the slot would be 0 every frame.)
// Threads: record() takes a primary command buffer or a secondary one that continues no render pass (it
// opens its own rendering scope); one thread records a Context at a time, and Contexts share nothing, so
// an engine recording on several threads gives each its own (docs/integration.md, "Threads and secondary
// command buffers").
// Lifetime: destroy (or move-assign over) a Context only when the GPU no longer uses anything it recorded,
// e.g. after vkDeviceWaitIdle.
// Errors: every function reports failure by throwing charcoal::Error with a message naming the value or
// Vulkan call that failed; after a throw from record(), nothing has been recorded.
#pragma once

#include "charcoal/error.h"
#include "charcoal/memory.h"
#include "charcoal/params.h"
#include "charcoal/sync.h"

#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>
#include <span>

namespace charcoal {

// Who records the barriers around the pass's reads and writes of your images.
enum class BarrierMode {
    // The pass transitions every image you pass from InputImage::before to the state it needs, and
    // afterwards to InputImage::after. Simple, and right for engines without a render graph.
    Library,
    // The pass records no barrier on your images: your render graph puts them in the states
    // Context::requirements() lists before record() and takes them from there. The pass still orders
    // its own textures' uploads.
    Caller,
};

// One image the pass reads or writes, as you created it.
struct InputImage {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE; // 2D, one mip level, one layer (`layer`); depth: the depth aspect only
    VkFormat format = VK_FORMAT_UNDEFINED; // the view's format, checked against the role tables below
    VkImageUsageFlags usage = 0;           // the usage it was created with: inputs need SAMPLED
    // Library mode: how you leave it to the pass. The default suits a colour image a G-buffer pass just
    // wrote; GBufferInput::depth starts at depthAttachmentWritten instead.
    ImageState before = imageStates::colorAttachmentWritten;
    ImageState after = imageStates::fragmentShaderSampled; // library mode: how the pass leaves it to you
    // The image's size, so record() can check that FrameInfo::inputOffset + extent lies inside it. {0, 0}:
    // not declared, not checked (the caller then guarantees it).
    VkExtent2D extent{0, 0};
    // The array layer `view` shows (a layer of an array G-buffer, one per view): the barriers cover it alone.
    uint32_t layer = 0;
};

// How the normal is stored.
enum class NormalEncoding {
    SignedXyz,        // xyz in [-1, 1]: RGBA16F, RGBA32F, RGBA16_SNORM, RGBA8_SNORM
    UnormXyz,         // xyz * 0.5 + 0.5: RGBA8_UNORM, A2B10G10R10_UNORM, RGBA16_UNORM
    SignedOctahedral, // octahedral xy in [-1, 1]: RG16F, RG32F, RG16_SNORM, RG8_SNORM (or two of four)
    UnormOctahedral,  // octahedral xy * 0.5 + 0.5: RG8_UNORM, RG16_UNORM (or two of four: RGBA8, RGB10A2)
};

// The space the normals are in. The pass lights them with Params::light given in world space; for view
// space it turns the light into view space with GBufferInput::worldToView (cheaper than every normal).
enum class NormalSpace { World, View };

enum class CoverageSource {
    Channel,      // a channel in [0, 1] (e.g. the normal image's alpha)
    Depth,        // standard Z: covered where depth < 1 (cleared to 1)
    DepthReversed // reversed Z: covered where depth > 0 (cleared to 0)
};

// What the coherent grain is anchored on, so it moves with the surface (docs/grain.md).
enum class GrainAnchor {
    Uv,       // the surface UV (GBufferLayout::uv): the grain follows the artist's mapping
    Position, // a surface position (GBufferLayout::position), mapped triplanar by the position's own
              // geometric normal: for G-buffers without UV. World space holds still under camera motion;
              // view space (reconstructed from depth, say) follows the camera.
};

// A value in the G-buffer: which of GBufferInput::images, and its first channel (0 = R ... 3 = A).
// Multi-channel values (normal, UV) occupy consecutive channels from there.
struct ChannelRef {
    uint32_t image = 0;
    uint32_t channel = 0;

    friend bool operator==(const ChannelRef&, const ChannelRef&) = default;
};

inline constexpr uint32_t kMaxGBufferImages = 4;

// Where each value of the G-buffer is and how it is encoded: fixed for a renderer, so the pass compiles a
// pipeline for it (specialization constants: no per-pixel branch on the layout). Declare the layouts you
// will use in ContextCreateInfo::layouts to compile them up front, or later in Context::prepare.
struct GBufferLayout {
    ChannelRef normal{0, 0};
    NormalEncoding normalEncoding = NormalEncoding::SignedXyz;
    bool hasIntensity = true;   // false: Lambert from the normal and Params::light
    ChannelRef intensity{1, 0}; // Lambert intensity in [0, 1]
    ChannelRef uv{1, 1};        // surface UV, two channels (read with GrainAnchor::Uv)
    CoverageSource coverageSource = CoverageSource::Channel;
    ChannelRef coverage{0, 3};
    GrainAnchor anchor = GrainAnchor::Uv;
    // Surface position, three channels of a float image (read with GrainAnchor::Position). The classic
    // grain has no triplanar mapping: with a position anchor it takes the position's x and y as its UV.
    ChannelRef position{2, 0};
    // Optional, for the drawing's lines and its figure and ground (docs/drawing.md); one channel each.
    //   viewDepth  the distance along the view axis, > 0 on a surface, in any unit (a float image; 0 or a
    //              cleared texel off the surface): occluding contours, and the focus without a ground mask
    //   objectId   equal over an object and different between two (an object or material index, a
    //              stencil value written to a colour channel; exact in the image's format): where one
    //              object meets another at the same depth
    //   ground     1 where the pixel is ground (floor, wall, sky, distance: drawn lighter and looser),
    //              0 on the subject, in between for a soft edge
    // Without them the lines come from the coverage and the normals alone, and everything is subject.
    bool hasViewDepth = false;
    ChannelRef viewDepth{1, 3};
    bool hasObjectId = false;
    ChannelRef objectId{3, 0};
    bool hasGround = false;
    ChannelRef ground{3, 1};

    friend bool operator==(const GBufferLayout&, const GBufferLayout&) = default;
};

// The G-buffer as your renderer wrote it (docs/gbuffer.md): its layout, up to four colour images, plus a
// depth image when coverage comes from depth.
struct GBufferInput : GBufferLayout {
    InputImage images[kMaxGBufferImages]{};
    uint32_t imageCount = 2;
    // D32_SFLOAT, D24_UNORM_S8_UINT, D32_SFLOAT_S8_UINT, D16_UNORM. Its `before` defaults to the state a
    // depth pass leaves it in, not InputImage's colour default (no depth image can be in that layout).
    InputImage depth{VK_NULL_HANDLE,
                     VK_NULL_HANDLE,
                     VK_FORMAT_UNDEFINED,
                     0,
                     imageStates::depthAttachmentWritten,
                     imageStates::fragmentShaderSampled,
                     {0, 0},
                     0};
    NormalSpace normalSpace = NormalSpace::World;
    float worldToView[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; // column-major, for View

    // The layout declared in ContextCreateInfo::layouts, set on a frame without a cast: the images and the
    // rest are kept (`frame.gbuffer = layout;`).
    GBufferInput& operator=(const GBufferLayout& declared) {
        static_cast<GBufferLayout&>(*this) = declared;
        return *this;
    }
    const GBufferLayout& layout() const { return *this; }
};

struct OutputImage {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_UNDEFINED;    // the view's format: must be ContextCreateInfo::outputFormat
    VkImageUsageFlags usage = 0;              // must include COLOR_ATTACHMENT
    ImageState before = imageStates::discard; // every pixel is overwritten, so old contents may go
    ImageState after = imageStates::fragmentShaderSampled;
    // The image's size, checked against FrameInfo::outputOffset + extent; {0, 0}: not declared.
    VkExtent2D extent{0, 0};
    uint32_t layer = 0; // the array layer `view` shows: the barriers cover it alone
};

struct ContextCreateInfo {
    VkInstance instance = VK_NULL_HANDLE;                    // borrowed, outlives the Context
    VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;        // borrowed
    VkDevice device = VK_NULL_HANDLE;                        // borrowed, Vulkan 1.3
    uint32_t queueFamilyIndex = 0;                           // the family whose command buffers record() gets
    PFN_vkGetInstanceProcAddr getInstanceProcAddr = nullptr; // required: all entry points come from it
    PFN_vkGetDeviceProcAddr getDeviceProcAddr = nullptr;     // optional: default from getInstanceProcAddr
    VkPipelineCache pipelineCache = VK_NULL_HANDLE;          // optional
    const VkAllocationCallbacks* allocator = nullptr;        // optional, used for every object created
    // Optional: your device-memory allocator (charcoal/memory.h), asked for every block of memory the pass
    // needs instead of vkAllocateMemory; borrowed, outlives the Context. Null: the pass allocates its own.
    MemoryAllocator* memoryAllocator = nullptr;
    VkExtent2D maxExtent{0, 0};                      // largest render extent record() will be given
    VkFormat outputFormat = VK_FORMAT_R8G8B8A8_SRGB; // see supportedOutputFormats()
    // The colour space the output is presented in: what you gave VkSwapchainCreateInfoKHR::imageColorSpace
    // next to imageFormat (or would, for an offscreen target). Vulkan's own enum rather than one of ours:
    // an engine has already picked the pair from vkGetPhysicalDeviceSurfaceFormatsKHR, so it passes them
    // through unchanged. It is here and not in FrameInfo because the pipeline is specialized on it (the
    // encoding is a specialization constant, no per-pixel branch), as on outputFormat; a swapchain
    // recreated in another colour space needs a new Context, as one in another format does.
    //   VK_COLOR_SPACE_SRGB_NONLINEAR_KHR: SDR, any output format (an R16G16B16A16_SFLOAT target still
    //     takes FrameInfo::paperWhiteNits as scRGB, as before this field existed);
    //   VK_COLOR_SPACE_EXTENDED_SRGB_LINEAR_EXT: scRGB, R16G16B16A16_SFLOAT only;
    //   VK_COLOR_SPACE_HDR10_ST2084_EXT: HDR10, A2B10G10R10_UNORM_PACK32 only: BT.2020 primaries, PQ
    //     (SMPTE ST 2084) code values of absolute luminance, with bare paper at FrameInfo::paperWhiteNits.
    // Any other value, or a format that cannot carry the colour space, is refused by name.
    VkColorSpaceKHR outputColorSpace = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
    uint32_t framesInFlight = 2; // 1..8: how many recorded frames may be pending on the GPU at once
    // 1..8: how many record()s one frame makes (FrameInfo::view 0 .. viewsPerFrame-1), e.g. 2 for two eyes
    // or a split screen. Each view has its own staging buffer and descriptor set per frame in flight, so
    // its textures and descriptors are not overwritten by the frame's other views.
    uint32_t viewsPerFrame = 1;
    BarrierMode barrierMode = BarrierMode::Library;
    // Set when the device was created with VK_KHR_push_descriptor: descriptors are then pushed into the
    // command buffer and the pass allocates no descriptor sets at all.
    bool pushDescriptors = false;
    // Set when the instance was created with VK_EXT_debug_utils: record() wraps its commands in a debug
    // label "charcoal", so the pass is named in RenderDoc, Nsight and the validation layers' messages.
    bool debugLabels = false;
    // Read the G-buffer's colour images as storage images (imageLoad, GENERAL layout) in the frames whose
    // images are all of this format and declare VK_IMAGE_USAGE_STORAGE_BIT in InputImage::usage:
    // VK_FORMAT_R16G16B16A16_SFLOAT or VK_FORMAT_R32G32B32A32_SFLOAT (the shader declares the format it
    // reads). Other frames, and every frame with VK_FORMAT_UNDEFINED (the default), are read through
    // samplers. The picture is the same to the byte; a CPU rasterizer reads storage images for less
    // (docs/integration.md, "Storage reads"). The pipelines compiled up front (`layouts`, prepare()) are
    // then the storage reads'; with BarrierMode::Caller, requirements(gbuffer) names the state a frame's
    // images must be in.
    VkFormat gbufferStorageFormat = VK_FORMAT_UNDEFINED;
    // The G-buffer layouts record() will be given, each compiled into a pipeline by the constructor (only
    // read during construction). Empty: the default GBufferLayout{}. A frame with a layout not declared
    // here still draws: its pipeline is compiled inside that record(), once (tens of milliseconds on a CPU
    // driver), and kept; prepare(params, layouts) compiles one ahead, on any thread.
    std::span<const GBufferLayout> layouts;
    // The Params the first frames will use: the constructor generates their textures, so the first
    // record() only uploads them (see Context::prepare for later changes).
    Params params;
};

// Dynamic paper (Cunzi, Thollot, Paris, Debunne, Gascuel, Durand, "Dynamic Canvas for Non-Photorealistic
// Walkthroughs", GI 2003): the page moved with the scene, a 2D similarity. The paper is drawn in screen
// space, so the figure sits on the page and the page runs on unbroken across silhouettes; but a camera that
// moves then leaves the drawing sliding over a still page (the shower-door effect). Following the screen
// motion of a point of the scene keeps the page under it (docs/integration.md, "Dynamic paper", computes
// the offset and the zoom from the camera). A change of any of them rebakes the paper in record() (one fullscreen pass on
// the GPU); the defaults are the page as it is, bit for bit.
struct PaperMotion {
    // How far the page has slid, in output pixels (+x right, +y down). Finite, within +-kMaxPaperOffset.
    Vec2 offset{0.0f, 0.0f};
    // How much the page is magnified about its fixed point, the output's centre slid by `offset`: a dolly
    // or a zoom lens magnifies the scene. The page is fractal, so its tooth keeps its size on screen at any
    // zoom while its features grow with the scene (two octaves of it blended by the fraction of log2 zoom,
    // as the coherent grain keeps its size). Within 1 / kMaxPaperZoom..kMaxPaperZoom.
    float zoom = 1.0f;
    // How far the page has turned about the same point, in radians, clockwise on the screen (from +x
    // towards +y, y down): a camera's roll. Finite, within +-kMaxPaperRoll.
    float roll = 0.0f;

    friend bool operator==(const PaperMotion&, const PaperMotion&) = default;
};

// PaperMotion's ranges: 2^20 pixels, where a float still holds an eighth of a pixel; a magnification of
// 2^20 either way; 1024 radians, where a float still holds a hundredth of a degree.
inline constexpr float kMaxPaperOffset = 1048576.0f;
inline constexpr float kMaxPaperZoom = 1048576.0f;
inline constexpr float kMaxPaperRoll = 1024.0f;

struct FrameInfo {
    VkCommandBuffer commandBuffer = VK_NULL_HANDLE; // recording, outside a render pass
    GBufferInput gbuffer;
    OutputImage output;
    VkExtent2D extent{0, 0}; // the rendered rectangle's size: at most maxExtent
    // Where the rectangle starts in the G-buffer images and in the output (render size vs display size,
    // side-by-side views): pixel outputOffset + p of the output is drawn from texel inputOffset + p of the
    // G-buffer. Non-negative; even offsets keep the 2x2 quads the grain's derivatives come from aligned,
    // so a rectangle draws bit for bit what it draws at (0, 0).
    VkOffset2D inputOffset{0, 0};
    VkOffset2D outputOffset{0, 0};
    uint32_t frameIndex = 0; // a counter, or the slot; slot = frameIndex % framesInFlight
    uint32_t view = 0;       // which of the frame's ContextCreateInfo::viewsPerFrame record()s this is
    Params params;
    // Optional GPU timing: a VK_QUERY_TYPE_TIMESTAMP pool of yours. record() resets queries
    // firstTimestampQuery and firstTimestampQuery + 1 and writes a timestamp into each, before and after
    // all its commands (ALL_COMMANDS stage). Read them once the frame's fence has signalled.
    VkQueryPool timestampQueryPool = VK_NULL_HANDLE;
    uint32_t firstTimestampQuery = 0;
    // HDR: the luminance of white paper in nits (203 is the usual reference white, ITU-R BT.2408); a paper
    // of another colour (Params::paperColor, cream by default) sits at its own linear luminance times it.
    // Per frame, so it can follow the display's brightness setting; (0, 10000] when set.
    //   scRGB (an R16G16B16A16_SFLOAT target; linear BT.709, 1.0 = 80 nits): the linear colour is scaled by
    //     paperWhiteNits / 80, so bare white paper is paperWhiteNits. 0, the default: linear [0, 1] values.
    //   HDR10 (outputColorSpace VK_COLOR_SPACE_HDR10_ST2084_EXT): required, PQ encodes absolute luminance;
    //     bare white paper is the PQ code of paperWhiteNits.
    // Any other target refuses it by name.
    float paperWhiteNits = 0.0f;
    // Dynamic paper: how the page has moved with the scene this frame (PaperMotion). The default: the page
    // is fixed to the screen.
    PaperMotion paperMotion;
};

// The device memory a Context holds (Context::memoryReport), as it allocated it: every vkAllocateMemory it
// made and has not freed, one per image or buffer (or, with ContextCreateInfo::memoryAllocator, every block
// it was given and has not given back).
struct MemoryReport {
    // Device-local: the noise textures, the baked paper and tone curve, the abstraction's and the key's
    // images (the paper and the abstraction sized for maxExtent).
    uint64_t deviceLocalBytes = 0;
    // Host-visible: the staging buffers and the drawing's uniforms (one per slot), and the textures
    // prepare() staged.
    uint64_t hostVisibleBytes = 0;
    uint32_t allocations = 0;
};

// What a render graph must arrange around record() in BarrierMode::Caller: each G-buffer colour image in
// `gbuffer`, the depth image in `depth`, the output in `output`, for the duration of the pass.
struct PassRequirements {
    ImageState gbuffer;
    ImageState depth;
    ImageState output;
};

class Context {
public:
    // Creates the pipeline, samplers, descriptor pool, textures and staging buffers. Throws Error when the
    // device is not Vulkan 1.3, the output format cannot be a colour attachment or carry the output colour
    // space, or a value is out of range.
    explicit Context(const ContextCreateInfo& info);
    ~Context();
    Context(Context&&) noexcept;
    Context& operator=(Context&&) noexcept;
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    // Records the pass into frame.commandBuffer. Throws Error (recording nothing) when Params are out of
    // range, the extent is zero or larger than maxExtent, a handle is missing, an image's format does not
    // fit its role (the output's: not the Context's outputFormat) or its usage lacks what the pass needs,
    // the view is not below viewsPerFrame, or this view's last record() had the same frameIndex; the message
    // names the image or field and the problem. A Vulkan failure (a pipeline this frame needs first) also
    // throws before anything is recorded.
    // What the Context keeps of its own images follows what it recorded: every command buffer recorded
    // into must be submitted, in the order of the record()s, on one queue, or forgotten with
    // discardRecorded() (docs/integration.md).
    void record(const FrameInfo& frame);

    // The pass drawn inside a rendering scope the caller opened (before its UI, in its own render graph
    // node), in two steps. recordSetup() records everything before the pass's draw: the uploads and bakes
    // of its own images, the automatic key and the tone abstraction, each in a rendering scope of its own,
    // so it goes outside any scope. The caller then begins its dynamic rendering scope (vkCmdBeginRendering)
    // on frame.output, with one colour attachment at location 0 in the Context's outputFormat and no depth
    // or stencil attachment (the pass's pipeline is made for that), and recordDraw() draws the pass into
    // frame.extent from frame.outputOffset. recordDraw() leaves its pipeline, descriptor set 0, push
    // constants, viewport and scissor bound: set your own after it. Both need BarrierMode::Caller (the
    // scope, and the output's state in it, are the caller's: Context::requirements().output) and the same
    // FrameInfo; a record() or recordSetup() of the view between them discards the pending draw. record() is
    // recordSetup() and recordDraw() with a scope of the pass's own between them, and draws the same
    // pixels. Throw Error as record() does, recording nothing; recordDraw() also when no recordSetup() of
    // that frameIndex and view into that command buffer came before it.
    void recordSetup(const FrameInfo& frame);
    void recordDraw(const FrameInfo& frame);

    // For command buffers record() recorded into that will never be submitted (reset or freed instead: a
    // frame abandoned after an error of yours, a swapchain lost mid-frame). The Context's own images
    // (textures, baked paper, tone curve, abstraction) are kept current by what it recorded, so those
    // recordings would leave it believing in uploads and bakes that never ran. This forgets them: the
    // next record() uploads and bakes from nothing, as the first did (about a millisecond plus any
    // generation), and every (frameIndex, view) may be recorded again. Submitted work still running is
    // not disturbed (the rebuild waits for its reads). Not concurrently with record().
    void discardRecorded();

    // Does on the calling thread what a record() with these Params would otherwise do on the render thread:
    // generates the textures they need (they depend on the grain model, seed and alpha; ~10-20 ms of CPU)
    // and compiles the pipelines they draw with (grain, debugView, layer, abstraction on or off: 65-100 ms
    // each on lavapipe, docs/performance.md), for every G-buffer layout the Context has drawn or was created with, and,
    // once, the bake of a page that turns or zooms (dynamic paper, FrameInfo::paperMotion). A later
    // record() with those Params then compiles nothing and writes no texel: prepare() stages the textures
    // in a host-visible buffer of their own, and record() only records the copy out of it (0.04–0.07 ms of
    // CPU at a seed change, docs/performance.md). A staged buffer a frame in flight copies from is kept until
    // that frame's slot is recorded again.
    // Call it from a loading or worker thread ahead of a look change. Thread-safe: it may run while
    // record() runs on another thread (a record() never waits for its compiles), but not concurrently with
    // the Context's destruction or move, and, when ContextCreateInfo::pipelineCache was created
    // VK_PIPELINE_CACHE_CREATE_EXTERNALLY_SYNCHRONIZED_BIT, not concurrently with record() at all. The few
    // most recent (seed, alpha) pairs are kept. Throws Error when the Params are out of range or a
    // pipeline fails to compile.
    void prepare(const Params& params);
    // The same, and for `layouts` too: G-buffer layouts the Context has not drawn yet (an engine about to
    // switch its normal encoding or add a position image), so the first record() with one compiles
    // nothing. A layout that could describe no G-buffer (an enum out of range, a reference past four
    // images of four channels) throws Error naming it, as ContextCreateInfo::layouts do.
    void prepare(const Params& params, std::span<const GBufferLayout> layouts);
    // Whether prepare(params, layouts) has nothing left to do: the textures these Params need are
    // generated, and their pipelines compiled for every layout the Context has drawn or was created with
    // and for `layouts`, with the moving page's bake. A record() with them then compiles nothing. An engine
    // switching looks on a loading thread asks this before the switch (or prepares on its worker and waits
    // on its own future). Cheap: a few locked lookups, no Vulkan calls. Thread-safe as prepare() is. Throws
    // Error when the Params are out of range.
    bool isPrepared(const Params& params, std::span<const GBufferLayout> layouts = {}) const;

    // A new largest extent for record() (a window resized past the one the Context was made for): the
    // images sized by it, the baked paper and the tone abstraction's, are made again at `maxExtent`, larger
    // or smaller; the pipelines, textures and everything else are kept, so nothing compiles and the next
    // record() rebakes what it draws. As destruction, only when the GPU no longer uses anything the
    // Context recorded (after vkDeviceWaitIdle or every frame's fence, as a swapchain recreation waits),
    // and not concurrently with record() or prepare(). Throws Error, as ContextCreateInfo::maxExtent does,
    // for a zero extent or one past the device's limit, leaving the Context as it was; if an image cannot
    // be made (out of memory) it throws the driver's Error and the Context can only be destroyed.
    void setMaxExtent(VkExtent2D maxExtent);

    // The device memory this Context holds now: what its constructor made, and what prepare() and
    // record() added since (pipelines' memory is the driver's and not counted). Thread-safe, no Vulkan
    // call.
    MemoryReport memoryReport() const;

    // The image states the pass works in (for BarrierMode::Caller; library mode transitions to them).
    static PassRequirements requirements();
    // The same for a frame with this G-buffer: its colour images in imageStates::fragmentShaderReadGeneral
    // where the Context reads them as storage images (ContextCreateInfo::gbufferStorageFormat, and images
    // of that format with STORAGE usage), else in fragmentShaderSampled as above.
    PassRequirements requirements(const GBufferInput& gbuffer) const;

    // The output formats a Context can be created with (if the device supports them as colour
    // attachments): R8G8B8A8 and B8G8R8A8 in UNORM and SRGB, A2B10G10R10_UNORM (SDR or HDR10),
    // R16G16B16A16_SFLOAT (SDR linear or scRGB).
    static std::span<const VkFormat> supportedOutputFormats();

private:
    struct Impl;
    Impl& impl(const char* call) const; // throws Error on a moved-from Context
    std::unique_ptr<Impl> impl_;
};

} // namespace charcoal
