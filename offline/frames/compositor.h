// offline/frames/compositor.h — the three steps of compositing one frame, as the pipeline runs them:
//   decodeFrame   (decode threads)  EXR file -> host G-buffer, plus what an EXR output keeps of the input
//   FrameRenderer (GPU thread)      host G-buffer -> drawing, on an OfflineRenderer it owns
//   encodeFrame   (encode threads)  drawing -> PNG or EXR, written atomically
// Each step depends only on its frame's input and the settings, so any subset of frames run in any process
// gives the same bytes per frame.
#pragma once

#include "charcoal/params.h"
#include "offline/device/headless_device.h"
#include "offline/exr/camera_track.h"
#include "offline/exr/channel_profiles.h"
#include "offline/exr/gbuffer_from_exr.h"
#include "offline/exr/paper_motion.h"
#include "offline/io/exr_writer.h"
#include "offline/render/offline_renderer.h"

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace charcoal::frames {

enum class OutputFormat {
    Png8,     // 8-bit sRGB PNG: the pass's RGBA8 sRGB output as it is (through a display/view: as Png16)
    Png16,    // 16-bit sRGB PNG, encoded from the pass's half-float linear output (or a display's values)
    ExrHalf,  // linear half EXR: the pass's RGBA16F output as it is
    ExrFloat, // linear float EXR: the same values widened (no extra precision)
};

// From the output's extension (.png, .exr) and the bit depth / EXR sample type asked for. Throws
// charcoal::Error naming the path for any other extension, or bitDepth other than 8 / 16.
OutputFormat outputFormat(const std::filesystem::path& output, int bitDepth, io::SampleType exrType);
bool isExr(OutputFormat format);

struct CompositeSettings {
    exr::ProfileRequest profile;
    exr::Interpretation interpretation;
    Params params; // light replaced per frame by the one decoding chose (see Interpretation)
    OutputFormat format = OutputFormat::Png8;
    Imf::Compression compression = Imf::ZIP_COMPRESSION; // EXR outputs
    bool passthrough = false; // EXR outputs: copy every input channel next to the drawing
    // The colour space (EXR) or display/view (PNG, EXR) written; none: linear Rec. 709 EXR, sRGB PNG.
    exr::OutputColour outputColour;
    // Dynamic paper: the world point the page follows and the up its roll is measured from, through each
    // frame's camera (exr/paper_motion.h); none, the default: the page is fixed to the screen.
    std::optional<exr::PaperFollowSettings> paperFollow;
    // The shot's camera frame by frame (--camera-track): wins over each file's camera attributes.
    std::shared_ptr<const exr::CameraTrack> cameraTrack;
    int threads = 1; // OpenEXR threads per file
};

// One input channel copied to the output as it is (its own sample type), one sample per display pixel.
struct PassthroughPlane {
    std::string name; // the output name: the input's, or "source.<name>" when it clashes with the drawing
    io::SampleType type = io::SampleType::Half;
    std::vector<char> samples;
};

struct DecodedFrame {
    exr::DecodedExr gbuffer;
    std::optional<Imf::Header> header; // EXR outputs: the input part whose attributes are kept
    std::vector<PassthroughPlane> passthrough;
    PaperMotion paperMotion; // FrameInfo::paperMotion: from the frame's camera with paperFollow
};

struct RenderedFrame {
    render::RenderedImage image;
    std::optional<Imf::Header> header;
    std::vector<PassthroughPlane> passthrough;
};

// `frame` is the input's frame number, which picks its camera from settings.cameraTrack
// (exr::CameraTrack::kSingleFileFrame for an input that is one file).
//
// Throws charcoal::Error naming the file for anything wrong with it (see ExrFile, mapChannels,
// decodeGBuffer), or naming the track when it has no camera for the frame. Buffers come from `pool` when
// given; FrameRenderer::render hands them back.
DecodedFrame decodeFrame(const std::filesystem::path& input, int frame, const CompositeSettings& settings,
                         io::BufferPool* pool = nullptr);

// Maps the input's channels and checks the roles without decoding pixels: the early check a command makes
// before starting the GPU. Returns the mapping's one-line description, e.g. "blender profile, view layer
// 'ViewLayer', intensity from beauty" (and ", grain on depth+fov" when the grain is not on the UV).
std::string checkInput(const std::filesystem::path& input, int frame, const CompositeSettings& settings);
// Reads the header of `input` and throws what decodeFrame would about its camera (the track has no camera
// for the frame; with settings.paperFollow, a missing worldToNDC, an anchor behind the camera...), so a
// sequence fails before its first frame is written.
void checkCamera(const std::filesystem::path& input, int frame, const CompositeSettings& settings);
// The page's motion for `input` under `follow`, through its frame's camera (settings.cameraTrack's, or
// its file's attributes); throws what decodeFrame would with settings.paperFollow = follow.
PaperMotion framePaperMotion(const std::filesystem::path& input, int frame, const CompositeSettings& settings,
                             const exr::PaperFollowSettings& follow);

// A frame as the viewer shows it, from one reading of its file: what decodeFrame decodes, checkInput's
// description, and the page's motion under `follow` when the frame's camera lets the page follow it (else
// why not, in `cannotFollow`), so dynamic paper toggles without reading the file again.
struct ViewedFrame {
    DecodedFrame decoded;
    std::string description;
    std::optional<PaperMotion> followed;
    std::string cannotFollow;
};
// Throws what checkInput and decodeFrame throw; a camera the page cannot follow is not an error here.
ViewedFrame decodeViewedFrame(const std::filesystem::path& input, int frame,
                              const CompositeSettings& settings, const exr::PaperFollowSettings& follow);
// What the input's header says its normals are (the charcoal.normalSpace attribute our G-buffers carry:
// "world"), read from the part holding the normals; empty when the file does not say.
std::string declaredNormalSpace(const std::filesystem::path& input, const CompositeSettings& settings);
// The warning for a beauty whose file says it is not linear Rec. 709 while no OpenColorIO config is in use
// (exr::colourWarning); empty when there is none or the intensity does not come from the beauty.
std::string colourWarning(const std::filesystem::path& input, const CompositeSettings& settings);

// decodeFrame of a file already open: an in-memory one (io::ExrFile's second constructor: the Python
// module's arrays) or one the caller opened itself. With `description`, checkInput's text goes there.
DecodedFrame decodeOpenFile(const io::ExrFile& file, int frame, const CompositeSettings& settings,
                            std::string* description = nullptr, io::BufferPool* pool = nullptr);

// What a decoded frame gives a user reason to hear: its grain anchored on an assumed lens, its data
// window outside its picture, non-finite pixels made background, ground or subject IDs that name nothing.
struct FrameWarning {
    // Empty: said for every frame it holds for. Else said once a run per key (the same lens for every
    // frame; an object out of shot for a while is ordinary).
    std::string oncePerRun;
    std::string text;
};
std::vector<FrameWarning> frameWarnings(const std::filesystem::path& input, const exr::DecodedExr& frame,
                                        const CompositeSettings& settings);

// What the pass writes for these settings: the PNG bytes for an 8-bit PNG, else linear half floats (16-bit
// PNGs, EXRs, and any output through a display/view, which starts from linear values).
render::OutputEncoding drawingEncoding(const CompositeSettings& settings);

// Owns the OfflineRenderer; recreates it when a frame is larger than any before (sequences rarely change
// size, and a fixed maximum would waste memory on small shots).
class FrameRenderer {
public:
    FrameRenderer(offline::HeadlessDevice& device, render::OutputEncoding encoding);
    ~FrameRenderer();
    // Throws charcoal::Error when the frame exceeds the device's image size limit. The frame's G-buffer
    // goes back to `pool` (when given) once uploaded.
    RenderedFrame render(DecodedFrame& frame, const Params& params, io::BufferPool* pool = nullptr);

private:
    offline::HeadlessDevice& device_;
    render::OutputEncoding encoding_;
    VkExtent2D maxExtent_{0, 0};
    std::unique_ptr<render::OfflineRenderer> renderer_;
};

// Writes the output atomically (temporary file, then rename). Throws charcoal::Error naming the file.
// `beforeCommit`, when given, runs once the temporary file is complete and before the rename; whatever it
// throws removes the temporary file and leaves any existing output untouched.
void encodeFrame(const std::filesystem::path& output, RenderedFrame& frame, const CompositeSettings& settings,
                 const std::function<void()>& beforeCommit = {});

} // namespace charcoal::frames
