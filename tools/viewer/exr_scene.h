// tools/viewer/exr_scene.h — EXR G-buffers, one file or a frame sequence to scrub, drawn exactly as
// `charcoal composite` draws them: frames::decodeViewedFrame (decodeFrame's pixels), then frames::FrameRenderer (render::OfflineRenderer
// and the charcoal::Context) on the window's device, into host memory. The drawing is redrawn only when the
// frame, the parameters or the window size change, and copied each frame, at 1:1 and centred, into the
// swapchain image (cropped when larger, on a grey ground when smaller). So the viewer's pixels are the
// composite's bytes, whatever the window.
#pragma once

#include "command_line.h"
#include "core/resources.h"
#include "offline/device/window_device.h"
#include "offline/frames/compositor.h"
#include "offline/frames/frame_sequence.h"
#include "scene.h"

#include <map>
#include <memory>
#include <optional>
#include <string>

namespace charcoal::viewer {

// What an EXR scene's page follows with dynamic paper (composite's --paper-anchor, --paper-up,
// --camera-track), and those flags as typed, for the command line the panel copies.
struct ExrCameraOptions {
    exr::PaperFollowSettings follow;
    std::shared_ptr<const exr::CameraTrack> track;
    std::string flags; // e.g. " --paper-anchor 0,1,0 --camera-track cams.json"
};

class ExrScene : public Scene {
public:
    // `input` is a file or a frame pattern (its frames are the ones found on disk); `startFrame` picks the
    // first frame shown. `lightGiven`: view.params.light was set on the command line (--light, a preset);
    // otherwise it follows each file's own light. `camera`: what the page follows with dynamic paper, and
    // the camera track for files without a camera. Throws Error naming the file or the pattern.
    ExrScene(offline::WindowDevice& device, std::string input, std::optional<int> startFrame, bool lightGiven,
             VkFormat swapchainFormat, const ExrCameraOptions& camera);
    ~ExrScene() override;
    ExrScene(const ExrScene&) = delete;
    ExrScene& operator=(const ExrScene&) = delete;

    // The index into frames() of the start frame (0 for a single file).
    size_t startIndex() const { return startIndex_; }

    void prepare(ViewSettings& view, VkExtent2D extent) override;
    ImageState record(VkCommandBuffer cmd, uint32_t slot, const FrameTarget& target,
                      const ViewSettings& view) override;
    void completed(uint32_t) override {}
    VkImageUsageFlags targetUsage() const override { return VK_IMAGE_USAGE_TRANSFER_DST_BIT; }
    DrawingRect drawing(VkExtent2D window) const override;
    double passMs() const override { return passMs_; }
    const char* passMsMeaning() const override {
        return "the last redraw: upload, charcoal pass and readback, as composite runs it";
    }
    std::string description() const override;
    const std::vector<int>& frames() const override { return frames_; }
    std::string commandLine(const ViewSettings& view, VkExtent2D window) const override;
    bool followsCamera() const override { return followsCamera_; }
    bool usesLight() const override;
    const std::string& whyNotFollowing() const { return cannotFollow_; }
    const char* followsCameraMeaning() const override {
        return "the page follows the paper anchor through each frame's camera: it slides, zooms and turns "
               "with the scene (charcoal composite --dynamic-paper)";
    }

private:
    offline::WindowDevice& device_;
    const core::Device& d_;
    std::string input_;
    std::string program_ = charcoalProgram(); // how the copied command names charcoal
    frames::FramePattern pattern_;
    std::vector<int> frames_; // of a pattern; empty for one file
    size_t startIndex_ = 0;
    bool lightGiven_;
    bool bgra_; // the swapchain stores blue first: the drawing's RGBA is swizzled once on the host
    frames::CompositeSettings settings_;
    frames::FrameRenderer renderer_;
    std::optional<frames::ViewedFrame> startFrame_; // read by the constructor, until decode() takes it
    std::optional<frames::DecodedFrame> frame_;
    std::optional<size_t> decoded_;            // which frame frame_ holds
    size_t requested_ = 0;                     // which frame the view asks for
    std::map<size_t, std::string> unreadable_; // frames that could not be read, and why: not read again
    Vec3 fileLight_{};    // the light the file itself gives (its attribute, else Params{}'s)
    std::string mapping_; // "blender profile, view layer 'ViewLayer', intensity from beauty"
    ExrCameraOptions camera_;
    bool followsCamera_ = false;        // the start frame has a camera the page can follow
    std::optional<PaperMotion> motion_; // the decoded frame's page under dynamic paper, when it can follow
    bool toldCannotFollow_ = false;
    std::string cannotFollow_; // why the start frame cannot follow, for --dynamic-paper's refusal
    std::optional<Params> drawnParams_;
    bool drawnDynamic_ = false;
    VkExtent2D drawnExtent_{0, 0}, frameExtent_{0, 0};
    core::Buffer staging_; // the window's pixels, copied into each frame's swapchain image
    double passMs_ = 0;

    std::filesystem::path framePath(size_t index) const;
    int frameNumber(size_t index) const; // the sequence's, or CameraTrack::kSingleFileFrame
    frames::ViewedFrame read(size_t index) const;
    void decode(size_t index, ViewSettings& view);
    void redraw(const ViewSettings& view, VkExtent2D extent);
};

} // namespace charcoal::viewer
