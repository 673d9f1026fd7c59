// tools/viewer/scene.h — what the viewer draws into the swapchain image: a mesh (mesh_scene.h: the raster
// G-buffer pass and the charcoal pass, as `charcoal render`) or EXR G-buffers (exr_scene.h: decoded and drawn
// as `charcoal composite` does). The frame loop (frame_loop.h) owns the window side: the swapchain, the
// panel over the drawing, screenshots and presentation.
#pragma once

#include "charcoal/sync.h"
#include "controls.h"

#include <vulkan/vulkan.h>

#include <string>
#include <vector>

namespace charcoal::viewer {

// The swapchain image a frame draws into, in `acquired` (its old contents discarded) when record() starts.
struct FrameTarget {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkImageUsageFlags usage = 0;
    VkExtent2D extent{0, 0};
    ImageState acquired;
    uint64_t frameIndex = 0; // counts submitted frames; frameIndex % frames in flight is the slot
};

// Where the drawing lies in the window: the whole window for a mesh, an EXR's frame at 1:1 for files.
struct DrawingRect {
    VkOffset2D offset{0, 0};
    VkExtent2D extent{0, 0};
};

// The room the panel (panel.h) takes at the window's left: its fixed width and its margin either side. An
// EXR's frame is drawn beside it when the window holds both (ExrScene::drawing), so the panel covers none
// of the picture; the viewer's window for an EXR is that wide by default (main.cpp).
inline constexpr uint32_t kPanelMargin = 8;
inline constexpr uint32_t kPanelRoom = 380 + 2 * kPanelMargin;

class Scene {
public:
    virtual ~Scene() = default;

    // Host work before the frame is recorded, with the window's extent (an EXR scene draws its frame here
    // when the frame, the parameters or the extent changed). `view.frame` indexes frames(); the scene may
    // set `view.params.light` to a newly decoded file's light while the light is the file's.
    virtual void prepare(ViewSettings& view, VkExtent2D extent) = 0;
    // Records the drawing into the target for frame-in-flight `slot`; returns the state it leaves the image in.
    virtual ImageState record(VkCommandBuffer cmd, uint32_t slot, const FrameTarget& target,
                              const ViewSettings& view) = 0;
    // The slot's last frame finished on the GPU (its fence was waited for): timings can be read.
    virtual void completed(uint32_t slot) = 0;

    // Swapchain image usage record() needs besides colour attachment.
    virtual VkImageUsageFlags targetUsage() const = 0;
    virtual DrawingRect drawing(VkExtent2D window) const = 0;
    // The last measured time of the charcoal pass, in ms (0 until measured), and what it covers.
    virtual double passMs() const = 0;
    virtual const char* passMsMeaning() const = 0;
    // One line saying what is shown: "bunny.obj (35947 triangles)", "shot.0012.exr, 160x120, blender profile".
    virtual std::string description() const = 0;
    // The frame numbers a sequence can scrub through; empty for a mesh or a single file.
    virtual const std::vector<int>& frames() const = 0;
    // The `charcoal render` or `charcoal composite` command that draws what is shown at `window`'s size.
    virtual std::string commandLine(const ViewSettings& view, VkExtent2D window) const = 0;
    // Whether ViewSettings::dynamicPaper means anything here: a mesh's orbit camera, or EXR files with a
    // camera (their worldToNDC, or a --camera-track's); and what the page then follows, for the panel.
    virtual bool followsCamera() const = 0;
    virtual const char* followsCameraMeaning() const = 0;
    // Whether Params::light shades the picture: Lambert from the normals (a mesh, or files without an
    // intensity or beauty). Files whose own intensity shades them ignore it, and the panel does not offer it.
    virtual bool usesLight() const = 0;
};

} // namespace charcoal::viewer
