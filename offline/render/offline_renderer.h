// Offline rendering on a headless device: mesh or host G-buffer in, pixels out. The command line and the
// tests drive the public charcoal::Context through this, exactly as an engine would: the renderer owns
// its device, G-buffer and output image, and the pass only records into its command buffers.
#pragma once

#include "charcoal/charcoal.h"
#include "offline/device/headless_device.h"
#include "offline/raster/camera.h"
#include "offline/raster/mesh.h"
#include "offline/raster/raster_pass.h"

#include <array>
#include <vector>

namespace charcoal::render {

enum class OutputEncoding {
    Srgb8,      // RGBA8 sRGB: the PNG bytes
    LinearHalf, // RGBA16F linear: the EXR values
};

// A G-buffer held in host memory, in the contract's encodings (docs/gbuffer.md): what an EXR file or a
// test provides. RGBA float per pixel, rows top-down.
struct HostGBuffer {
    uint32_t width = 0, height = 0;
    std::vector<float> normalCoverage; // xyz normal, w coverage
    std::vector<float> intensityUv;    // x intensity, yz UV, w the view depth (when hasViewDepth)
    bool hasIntensity = true;          // false: the pass lights the normals with Params::light
    bool hasViewDepth = false;         // intensityUv's w is the view depth, > 0 on a surface (the lines')
    NormalSpace normalSpace = NormalSpace::World;
    std::array<float, 16> worldToView{1, 0, 0, 0, 0, 1, 0, 0,
                                      0, 0, 1, 0, 0, 0, 0, 1}; // column-major, for View
    // xyz surface position, w unused; empty: none. With a position the grain is anchored on it
    // (GrainAnchor::Position) and the UV is not read: G-buffers without UV.
    std::vector<float> position;
    // x the object ID (small whole numbers, 0 off the surface), y the ground mask (1: ground), zw unused;
    // empty: none (offline/exr/figure_ground.h makes them from a file's IDs).
    std::vector<float> objects;
};

struct RenderedImage {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba8;    // Srgb8: sRGB-encoded bytes
    std::vector<float> rgbaLinear; // LinearHalf: linear values widened to float
};

// Wall-clock milliseconds of each GPU step, each submitted and waited for on its own.
struct RenderTimings {
    double gbufferMs = 0;
    double charcoalMs = 0;
    double readbackMs = 0;
};

// Which G-buffers a renderer draws most: the pass reads that kind as storage images (RGBA16F raster targets,
// or RGBA32F uploads: ContextCreateInfo::gbufferStorageFormat), the other through samplers, the same picture.
enum class GBufferSource { Raster, Host };

class OfflineRenderer {
public:
    // maxExtent bounds every later render; the output encoding fixes the pass's output format; `samples`
    // is the raster G-buffer's (renderMesh): 1, or more for fractional coverage at silhouettes. The pass's
    // pipelines for `firstParams` on the raster G-buffer's layout are compiled here (a CPU driver spends
    // about a tenth of a second on each); other looks and layouts compile at their first frame.
    OfflineRenderer(offline::HeadlessDevice& device, VkExtent2D maxExtent, OutputEncoding encoding,
                    uint32_t samples = 1, const Params& firstParams = Params{},
                    GBufferSource source = GBufferSource::Raster);
    ~OfflineRenderer();
    OfflineRenderer(const OfflineRenderer&) = delete;
    OfflineRenderer& operator=(const OfflineRenderer&) = delete;

    // Uploads the mesh that renderMesh draws (replacing any earlier one).
    void setMesh(const raster::Mesh& mesh);

    // Rasterizes the mesh into the G-buffer (light: params.light) and runs the charcoal pass over it; with
    // `dynamicPaper` the page follows the orbit's centre (raster/paper_follow.h: magnified with the camera's
    // distance and lens), as `charcoal composite --dynamic-paper` of the same view anchored there draws it.
    RenderedImage renderMesh(VkExtent2D extent, const raster::CameraSettings& camera, const Params& params,
                             RenderTimings* timings = nullptr, bool dynamicPaper = false);

    // Reads back the G-buffer the last renderMesh produced, in the HostGBuffer encodings.
    HostGBuffer readGBuffer();

    // Runs the charcoal pass over a G-buffer uploaded from host memory, the page moved by `paper`
    // (FrameInfo::paperMotion: dynamic paper).
    RenderedImage renderGBuffer(const HostGBuffer& gbuffer, const Params& params,
                                const PaperMotion& paper = {}, RenderTimings* timings = nullptr);

private:
    offline::HeadlessDevice& device_;
    VkExtent2D maxExtent_;
    OutputEncoding encoding_;
    uint32_t samples_;
    Context context_;
    raster::RasterPass rasterPass_;
    raster::BoundingSphere meshBounds_;
    raster::MeshBuffers meshBuffers_;
    raster::RasterTargets gbuffer_; // the raster pass's, recreated when the extent changes
    core::Image uploadedNormal_;    // host G-buffers as RGBA32F, recreated when the extent changes
    core::Image uploadedSurface_;
    core::Image uploadedPosition_; // only for host G-buffers with a position
    core::Image uploadedObjects_;  // only for host G-buffers with object IDs
    core::Buffer uploadStaging_;   // reused by every renderGBuffer: a sequence re-allocates nothing
    core::Image output_;
    core::Buffer readback_;
    uint32_t frameIndex_ = 0;

    void ensureOutput(VkExtent2D extent);
    RenderedImage runCharcoal(const GBufferInput& inputs, VkExtent2D extent, const Params& params,
                              const PaperMotion& paper, RenderTimings* timings);
    RenderedImage readOutput(VkExtent2D extent, RenderTimings* timings);
};

} // namespace charcoal::render
