#include "exr_scene.h"

#include "command_line.h"
#include "core/barriers.h"
#include "core/transfer.h"
#include "core/vk_check.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <iostream>
#include <thread>
#include <utility>

namespace charcoal::viewer {

namespace {

// The ground around a frame smaller than the window: a neutral mid grey, not mistaken for paper.
constexpr uint8_t kGround[4] = {64, 64, 64, 255};

frames::CompositeSettings viewerSettings() {
    frames::CompositeSettings settings; // as `charcoal composite` with no flags
    settings.format = frames::OutputFormat::Png8;
    settings.threads = std::max(1, int(std::thread::hardware_concurrency()));
    return settings;
}

} // namespace

ExrScene::ExrScene(offline::WindowDevice& device, std::string input, std::optional<int> startFrame,
                   bool lightGiven, VkFormat swapchainFormat, const ExrCameraOptions& camera)
    : device_(device), d_(device.base.device), input_(std::move(input)), pattern_(input_),
      lightGiven_(lightGiven),
      bgra_(swapchainFormat == VK_FORMAT_B8G8R8A8_SRGB || swapchainFormat == VK_FORMAT_B8G8R8A8_UNORM),
      settings_(viewerSettings()), renderer_(device.base, frames::drawingEncoding(settings_)) {
    if (pattern_.hasPlaceholder()) {
        frames_ = frames::findFrames(pattern_);
        if (frames_.empty())
            throw Error("no file matches the input pattern '" + input_ + "'" +
                        frames::otherPaddingHint(pattern_));
        if (startFrame) {
            auto at = std::find(frames_.begin(), frames_.end(), *startFrame);
            if (at == frames_.end())
                throw Error("--frame " + std::to_string(*startFrame) + ": '" +
                            pattern_.path(*startFrame).string() + "' is not among the frames found on disk");
            startIndex_ = size_t(at - frames_.begin());
        }
    } else if (startFrame) {
        throw Error("--frame given but '" + input_ + "' is one file, not a frame pattern");
    }
    settings_.cameraTrack = camera.track;
    camera_ = camera;
    // The first frame shown is read whole here, before the frame loop, so a file that cannot be drawn is
    // refused before anything is shown; decode() takes it from here instead of reading it again.
    startFrame_ = read(startIndex_);
    mapping_ = startFrame_->description;
    // Dynamic paper is offered when the first frame shown has a camera the page can follow.
    followsCamera_ = startFrame_->followed.has_value();
    cannotFollow_ = startFrame_->cannotFollow;
}

ExrScene::~ExrScene() {
    d_.vk.vkDeviceWaitIdle(d_.device); // a frame in flight may still copy from the staging buffer
    core::destroyBuffer(d_, staging_);
}

std::filesystem::path ExrScene::framePath(size_t index) const {
    return frames_.empty() ? std::filesystem::path(input_) : pattern_.path(frames_.at(index));
}

int ExrScene::frameNumber(size_t index) const {
    return frames_.empty() ? exr::CameraTrack::kSingleFileFrame : frames_.at(index);
}

frames::ViewedFrame ExrScene::read(size_t index) const {
    return frames::decodeViewedFrame(framePath(index), frameNumber(index), settings_, camera_.follow);
}

void ExrScene::decode(size_t index, ViewSettings& view) {
    // The new frame is read whole before the shown one is replaced: a frame that cannot be read (truncated,
    // a pass missing) leaves the last good one on screen, said in the panel and once on stderr, and the
    // viewer scrubs on. Only the first frame shown must be readable. One reading of the file gives the
    // pixels, the mapping's description and the page's motion.
    std::optional<frames::ViewedFrame> viewed = std::exchange(startFrame_, std::nullopt);
    if (index != startIndex_) viewed.reset();
    if (!viewed) {
        try {
            viewed = read(index);
        } catch (const Error& e) {
            if (!decoded_) throw;
            unreadable_[index] = e.what();
            std::cerr << "charcoal_viewer: warning: " << e.what() << "; frame " << frameNumber(index)
                      << " is not shown (frame " << frameNumber(*decoded_) << " stays)\n";
            return;
        }
    }
    frame_ = std::move(viewed->decoded);
    mapping_ = std::move(viewed->description); // a sequence may mix profiles: each frame says its own
    // A later frame the page cannot follow (its camera missing, the anchor behind it) keeps a fixed page,
    // said once when dynamic paper is on: the viewer scrubs on rather than stopping.
    motion_ = followsCamera_ ? viewed->followed : std::nullopt;
    if (followsCamera_ && !motion_ && view.dynamicPaper && !std::exchange(toldCannotFollow_, true))
        std::cerr << "charcoal_viewer: warning: " << viewed->cannotFollow << "; its page stays fixed\n";
    const Vec3 previousFileLight = fileLight_;
    fileLight_ = frame_->gbuffer.light; // settings_ name no light: this is the file's own
    const render::HostGBuffer& g = frame_->gbuffer.gbuffer;
    frameExtent_ = {g.width, g.height};
    // The light follows the files unless it was given or moved: then it stays where it was put.
    if (decoded_ ? view.params.light == previousFileLight : !lightGiven_) view.params.light = fileLight_;
    decoded_ = index;
    drawnParams_.reset();
}

DrawingRect ExrScene::drawing(VkExtent2D window) const {
    // Beside the panel's room when the window holds both (the default window does), so the panel covers
    // none of the picture, whether it is shown or not (F1 does not move the picture); else centred, the
    // panel over its left side until it is moved, collapsed or hidden. A frame larger than the window
    // shows its middle.
    auto place = [](uint32_t frame, uint32_t room) {
        return room >= frame ? int32_t((room - frame) / 2) : 0;
    };
    const uint32_t beside = window.width >= frameExtent_.width + kPanelRoom ? kPanelRoom : 0;
    return {{int32_t(beside) + place(frameExtent_.width, window.width - beside),
             place(frameExtent_.height, window.height)},
            {std::min(frameExtent_.width, window.width), std::min(frameExtent_.height, window.height)}};
}

void ExrScene::redraw(const ViewSettings& view, VkExtent2D extent) {
    auto start = std::chrono::steady_clock::now();
    frame_->gbuffer.light = view.params.light; // what FrameRenderer lights the frame with
    frame_->paperMotion = view.dynamicPaper && motion_ ? *motion_ : PaperMotion{};
    frames::RenderedFrame drawn = renderer_.render(*frame_, view.params);
    passMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

    // Frames in flight may still be copying the old pixels: the staging buffer is rewritten only once idle.
    CHARCOAL_VK_CHECK(d_.vk.vkDeviceWaitIdle(d_.device));
    const VkDeviceSize bytes = VkDeviceSize(extent.width) * extent.height * 4;
    if (staging_.size < bytes) {
        core::destroyBuffer(d_, staging_);
        staging_ = core::createBuffer(d_, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, core::MemoryUse::Upload);
    }
    auto* window = static_cast<uint8_t*>(staging_.mapped);
    for (VkDeviceSize i = 0; i < bytes; i += 4)
        std::memcpy(window + i, kGround, 4);
    const DrawingRect rect = drawing(extent);
    const uint32_t cropX = (drawn.image.width - rect.extent.width) / 2,
                   cropY = (drawn.image.height - rect.extent.height) / 2;
    for (uint32_t y = 0; y < rect.extent.height; ++y) {
        const uint8_t* from = &drawn.image.rgba8[(size_t(y + cropY) * drawn.image.width + cropX) * 4];
        uint8_t* to =
            window + (size_t(y + uint32_t(rect.offset.y)) * extent.width + uint32_t(rect.offset.x)) * 4;
        std::memcpy(to, from, size_t(rect.extent.width) * 4);
        for (uint32_t x = 0; bgra_ && x < rect.extent.width; ++x)
            std::swap(to[x * 4], to[x * 4 + 2]);
    }
    core::flushBuffer(d_, staging_);
    drawnParams_ = view.params;
    drawnDynamic_ = view.dynamicPaper;
    drawnExtent_ = extent;
}

void ExrScene::prepare(ViewSettings& view, VkExtent2D extent) {
    const size_t count = std::max<size_t>(frames_.size(), 1);
    view.frame = std::min(view.frame, count - 1);
    requested_ = view.frame;
    if (decoded_ != view.frame && !unreadable_.count(view.frame)) decode(view.frame, view);
    if (!drawnParams_ || !(*drawnParams_ == view.params) || drawnDynamic_ != view.dynamicPaper ||
        drawnExtent_.width != extent.width || drawnExtent_.height != extent.height)
        redraw(view, extent);
}

ImageState ExrScene::record(VkCommandBuffer cmd, uint32_t, const FrameTarget& target, const ViewSettings&) {
    VkImageMemoryBarrier2 toCopy =
        core::imageBarrier(target.image, target.acquired, imageStates::copyDestination);
    core::pipelineBarrier(d_, cmd, {&toCopy, 1});
    core::copyBufferToImage(d_, cmd, staging_.buffer, 0, target.image, target.extent);
    return imageStates::copyDestination;
}

bool ExrScene::usesLight() const {
    // The frame shown, or before the first decode the one read to check the file.
    const frames::DecodedFrame* shown = frame_ ? &*frame_ : startFrame_ ? &startFrame_->decoded : nullptr;
    return !shown || shown->gbuffer.intensity == exr::IntensitySource::Lambert;
}

std::string ExrScene::description() const {
    std::string shown = framePath(decoded_.value_or(startIndex_)).filename().string();
    if (auto bad = unreadable_.find(requested_); bad != unreadable_.end() && decoded_ != requested_)
        return framePath(requested_).filename().string() + " cannot be read (" + bad->second + "); showing " +
               shown;
    return shown + ", " + std::to_string(frameExtent_.width) + "x" + std::to_string(frameExtent_.height) +
           ", " + mapping_;
}

std::string ExrScene::commandLine(const ViewSettings& view, VkExtent2D) const {
    std::optional<int> frame;
    if (!frames_.empty()) frame = frames_.at(std::min(view.frame, frames_.size() - 1));
    std::string command = compositeCommand(program_, input_, frame, view.params, fileLight_);
    if (view.dynamicPaper && followsCamera_) command += " --dynamic-paper";
    return command + camera_.flags;
}

} // namespace charcoal::viewer
