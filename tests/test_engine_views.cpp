// Several record()s of one Context in one frame (ContextCreateInfo::viewsPerFrame, FrameInfo::view): each
// view draws exactly what it draws alone, with descriptor sets and push descriptors, while the views'
// Params (and so their textures) differ; and a (frameIndex, view) recorded twice is refused by name,
// recording nothing. All under synchronization validation, through the public API.
#include "engine_frame.h"
#include "error_message.h"
#include "gpu_test.h"
#include "reference_charcoal.h"

#include <cstring>
#include <string>
#include <vector>

namespace charcoal::testing {
namespace {

constexpr uint32_t kSize = 32;
constexpr VkExtent2D kExtent{kSize, kSize};

// Two looks whose textures differ (seed and alpha), so a view given the other's textures would show.
Params look(int which) {
    Params p;
    if (which == 1) p.seed = 9, p.alpha = 3.0f, p.ratio = 0.3f;
    return p;
}

// One G-buffer (the synthetic sphere) and two outputs; records views into one command buffer per frame.
class ViewsScene {
public:
    explicit ViewsScene(offline::HeadlessDevice& device) : device_(device) {
        render::HostGBuffer g = syntheticGBuffer(kSize, Params{}, true, 5);
        for (int i = 0; i < 2; ++i) {
            gbuffer_[i] = createEngineImage(device, VK_FORMAT_R32G32B32A32_SFLOAT, kExtent, kInputUsage);
            const std::vector<float>& source = i == 0 ? g.normalCoverage : g.intensityUv;
            std::vector<uint8_t> bytes(source.size() * sizeof(float));
            std::memcpy(bytes.data(), source.data(), bytes.size());
            uploadTexels(device, gbuffer_[i], bytes);
            outputs_[i] = createEngineImage(device, VK_FORMAT_R8G8B8A8_UNORM, kExtent, kOutputUsage);
        }
    }
    ~ViewsScene() {
        for (int i = 0; i < 2; ++i)
            destroyEngineImage(device_, gbuffer_[i]), destroyEngineImage(device_, outputs_[i]);
    }

    FrameInfo frame(VkCommandBuffer cmd, uint32_t frameIndex, uint32_t view, const Params& params,
                    int output) {
        FrameInfo f;
        f.commandBuffer = cmd;
        for (int i = 0; i < 2; ++i) {
            f.gbuffer.images[i] = asInput(gbuffer_[i], gbufferState_);
            f.gbuffer.images[i].after = imageStates::fragmentShaderSampled;
        }
        const EngineImage& out = outputs_[output];
        f.output = asReadbackOutput(out);
        f.extent = kExtent;
        f.frameIndex = frameIndex;
        f.view = view;
        f.params = params;
        return f;
    }
    // After a record() that succeeded: the G-buffer is where its `after` left it.
    void recorded() { gbufferState_ = imageStates::fragmentShaderSampled; }

    std::vector<uint8_t> read(int output) { return readTexels(device_, outputs_[output], 4); }

private:
    offline::HeadlessDevice& device_;
    EngineImage gbuffer_[2];
    EngineImage outputs_[2];
    ImageState gbufferState_ = imageStates::copyDestination; // as uploadTexels left it
};

class EngineViews : public GpuTest {
protected:
    ContextCreateInfo info(uint32_t views, bool push) {
        ContextCreateInfo i = contextInfoFor(device(), kExtent, VK_FORMAT_R8G8B8A8_UNORM);
        i.framesInFlight = 2;
        i.viewsPerFrame = views;
        i.pushDescriptors = push;
        return i;
    }

    // What look `which` draws with a Context of its own, one view, one frame.
    std::vector<uint8_t> alone(int which, bool push) {
        ViewsScene scene(device());
        Context context(info(1, push));
        offline::submitAndWait(
            device(), [&](VkCommandBuffer cmd) { context.record(scene.frame(cmd, 0, 0, look(which), 0)); });
        return scene.read(0);
    }
};

TEST_F(EngineViews, TwoViewsInOneFrameDrawWhatEachDrawsAlone) {
    std::vector<bool> modes{false};
    if (device().pushDescriptors) modes.push_back(true);
    for (bool push : modes) {
        SCOPED_TRACE(push ? "push descriptors" : "descriptor sets");
        const std::vector<uint8_t> expected[2] = {alone(0, push), alone(1, push)};
        ASSERT_NE(expected[0], expected[1]) << "the two looks must differ for the test to mean anything";
        ViewsScene scene(device());
        Context context(info(2, push));
        // Frame 0: view 0 draws look 0, view 1 look 1; frame 1 swaps them, so every frame uploads textures
        // between its two views, in both directions.
        for (uint32_t frame = 0; frame < 2; ++frame) {
            offline::submitAndWait(device(), [&](VkCommandBuffer cmd) {
                for (uint32_t view = 0; view < 2; ++view) {
                    int which = int((view + frame) % 2);
                    context.record(scene.frame(cmd, frame, view, look(which), int(view)));
                    scene.recorded();
                }
            });
            for (uint32_t view = 0; view < 2; ++view)
                EXPECT_EQ(scene.read(int(view)), expected[(view + frame) % 2])
                    << "frame " << frame << ", view " << view << " differs from its look drawn alone";
        }
    }
}

// Issue #28: frameIndex = f % framesInFlight, a common engine habit, was refused on the third frame (the
// slot's index came round). Only a view recorded twice in a row with one frameIndex is refused now.
TEST_F(EngineViews, ASlotStyleFrameIndexComingRoundIsANewFrame) {
    const std::vector<uint8_t> expected = alone(0, false);
    ViewsScene scene(device());
    Context context(info(1, false)); // two frames in flight
    for (uint32_t f = 0; f < 5; ++f) {
        offline::submitAndWait(device(), [&](VkCommandBuffer cmd) {
            EXPECT_NO_THROW(context.record(scene.frame(cmd, f % 2, 0, look(0), 0))) << "frame " << f;
        });
        scene.recorded();
        EXPECT_EQ(scene.read(0), expected) << "frame " << f;
    }
}

TEST_F(EngineViews, ASlotRecordedTwiceIsRefusedByNameAndRecordsNothing) {
    const std::vector<uint8_t> expected = alone(0, false);
    ViewsScene scene(device());
    Context context(info(1, false));
    std::string repeated, beyond;
    offline::submitAndWait(device(), [&](VkCommandBuffer cmd) {
        context.record(scene.frame(cmd, 0, 0, look(0), 0));
        scene.recorded();
        // A second eye drawn with the same frameIndex and no view of its own, into the same target: it
        // must be refused, and nothing of it may reach the picture.
        repeated = errorOf([&] { context.record(scene.frame(cmd, 0, 0, look(1), 0)); });
        beyond = errorOf([&] { context.record(scene.frame(cmd, 0, 1, look(1), 0)); });
    });
    EXPECT_NE(repeated.find("FrameInfo::frameIndex 0 with view 0 was already recorded by this Context"),
              std::string::npos)
        << repeated;
    EXPECT_NE(repeated.find("create the Context with viewsPerFrame = 2 and give each record() a different "
                            "FrameInfo::view"),
              std::string::npos)
        << repeated;
    EXPECT_NE(beyond.find("FrameInfo::view is 1 but the Context was created with viewsPerFrame 1"),
              std::string::npos)
        << beyond;
    EXPECT_EQ(scene.read(0), expected) << "a refused record() drew over the picture";

    // The next frames (a new frameIndex, the same slot again with frame 2) are accepted.
    // (EngineViews.ASlotStyleFrameIndexComingRoundIsANewFrame: the slot itself as the index, too.)
    offline::submitAndWait(device(),
                           [&](VkCommandBuffer cmd) { context.record(scene.frame(cmd, 1, 0, look(0), 0)); });
    offline::submitAndWait(device(),
                           [&](VkCommandBuffer cmd) { context.record(scene.frame(cmd, 2, 0, look(0), 0)); });
    EXPECT_EQ(scene.read(0), expected);
}

TEST_F(EngineViews, ViewsPerFrameOutOfRangeIsRefusedAtCreation) {
    for (uint32_t views : {0u, 9u}) {
        std::string message = errorOf([&] { Context context(info(views, false)); });
        EXPECT_NE(message.find("ContextCreateInfo::viewsPerFrame is " + std::to_string(views) +
                               ": expected 1 to 8"),
                  std::string::npos)
            << message;
    }
}

} // namespace
} // namespace charcoal::testing
