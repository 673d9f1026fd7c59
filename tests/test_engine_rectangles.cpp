// Input and output rectangles (FrameInfo::inputOffset, outputOffset, extent): two views side by side in one
// G-buffer and one target, straight and crossed, each bit-identical to its scene drawn alone at (0, 0); and
// a rectangle outside a declared image extent refused by name. Under synchronization validation.
#include "engine_frame.h"
#include "error_message.h"
#include "gpu_test.h"
#include "reference_charcoal.h"

#include <cstring>
#include <string>
#include <vector>

namespace charcoal::testing {
namespace {

constexpr uint32_t kSize = 32; // one view: kSize x kSize; two side by side: 2 kSize x kSize
constexpr VkExtent2D kView{kSize, kSize};
constexpr VkExtent2D kPair{2 * kSize, kSize};

// The two channels-images of a synthetic scene (normal + coverage, intensity + UV), RGBA32F texels.
struct Scene {
    std::vector<float> images[2];
};

Scene scene(uint32_t seed) {
    render::HostGBuffer g = syntheticGBuffer(kSize, Params{}, true, seed);
    return {{g.normalCoverage, g.intensityUv}};
}

std::vector<uint8_t> bytesOf(const std::vector<float>& texels) {
    std::vector<uint8_t> bytes(texels.size() * sizeof(float));
    std::memcpy(bytes.data(), texels.data(), bytes.size());
    return bytes;
}

// `left` and `right` side by side, row by row.
std::vector<float> sideBySide(const std::vector<float>& left, const std::vector<float>& right) {
    std::vector<float> out;
    for (uint32_t y = 0; y < kSize; ++y) {
        out.insert(out.end(), left.begin() + y * kSize * 4, left.begin() + (y + 1) * kSize * 4);
        out.insert(out.end(), right.begin() + y * kSize * 4, right.begin() + (y + 1) * kSize * 4);
    }
    return out;
}

// Columns [x0, x0 + kSize) of a 2 kSize wide RGBA8 picture.
std::vector<uint8_t> half(const std::vector<uint8_t>& rgba, uint32_t x0) {
    std::vector<uint8_t> out;
    for (uint32_t y = 0; y < kSize; ++y) {
        auto row = rgba.begin() + (y * 2 * kSize + x0) * 4;
        out.insert(out.end(), row, row + kSize * 4);
    }
    return out;
}

// A G-buffer (two images) and an output of one size, with their extents declared.
struct Target {
    offline::HeadlessDevice& device;
    VkExtent2D extent;
    EngineImage gbuffer[2];
    EngineImage output;

    Target(offline::HeadlessDevice& d, VkExtent2D e, const std::vector<float>& image0,
           const std::vector<float>& image1)
        : device(d), extent(e) {
        for (int i = 0; i < 2; ++i) {
            gbuffer[i] = createEngineImage(d, VK_FORMAT_R32G32B32A32_SFLOAT, e, kInputUsage);
            uploadTexels(d, gbuffer[i], bytesOf(i == 0 ? image0 : image1));
        }
        output = createEngineImage(d, VK_FORMAT_R8G8B8A8_UNORM, e, kOutputUsage);
    }
    ~Target() {
        for (EngineImage& image : gbuffer)
            destroyEngineImage(device, image);
        destroyEngineImage(device, output);
    }

    // A rectangle of kView: from `in` in the G-buffer to `out` in the output. The G-buffer is left where
    // it was found (copyDestination -> sampled on the first record, sampled -> sampled after).
    FrameInfo frame(VkCommandBuffer cmd, VkOffset2D in, VkOffset2D out, uint32_t view, bool first) const {
        FrameInfo f;
        f.commandBuffer = cmd;
        for (int i = 0; i < 2; ++i) {
            f.gbuffer.images[i] = asInput(gbuffer[i], first ? imageStates::copyDestination
                                                            : imageStates::fragmentShaderSampled);
            f.gbuffer.images[i].extent = extent;
        }
        // The other view has written its own rectangle of the output: its contents must stay, so the
        // second record() keeps the layout (a discard would lose the first view's pixels).
        f.output = {output.image.image,
                    output.image.view,
                    output.image.format,
                    output.usage,
                    first ? imageStates::discard : imageStates::copySource,
                    imageStates::copySource,
                    extent};
        f.extent = kView;
        f.inputOffset = in;
        f.outputOffset = out;
        f.view = view;
        return f;
    }
};

class EngineRectangles : public GpuTest {
protected:
    ContextCreateInfo info(uint32_t views) {
        ContextCreateInfo i = contextInfoFor(device(), kView, VK_FORMAT_R8G8B8A8_UNORM);
        i.viewsPerFrame = views;
        return i;
    }

    std::vector<uint8_t> alone(const Scene& s) {
        Target target(device(), kView, s.images[0], s.images[1]);
        Context context(info(1));
        offline::submitAndWait(device(), [&](VkCommandBuffer cmd) {
            context.record(target.frame(cmd, {0, 0}, {0, 0}, 0, true));
        });
        return readTexels(device(), target.output, 4);
    }
};

TEST_F(EngineRectangles, TwoRectanglesOfOneTargetDrawWhatEachDrawsAlone) {
    const Scene a = scene(5), b = scene(7);
    const std::vector<uint8_t> expected[2] = {alone(a), alone(b)};
    ASSERT_NE(expected[0], expected[1]) << "the two scenes must differ for the test to mean anything";
    Target pair(device(), kPair, sideBySide(a.images[0], b.images[0]), sideBySide(a.images[1], b.images[1]));
    Context context(info(2));
    const int32_t right = int32_t(kSize);
    // Frame 0 straight (a | b); frame 1 crossed: each view reads the other half of the G-buffer.
    for (uint32_t frameIndex = 0; frameIndex < 2; ++frameIndex) {
        const bool crossed = frameIndex == 1;
        offline::submitAndWait(device(), [&](VkCommandBuffer cmd) {
            for (uint32_t view = 0; view < 2; ++view) {
                VkOffset2D in{(view == 1) != crossed ? right : 0, 0}, out{view == 1 ? right : 0, 0};
                FrameInfo f = pair.frame(cmd, in, out, view, view == 0);
                if (frameIndex > 0 && view == 0)
                    for (InputImage& image : f.gbuffer.images)
                        image.before = imageStates::fragmentShaderSampled;
                f.frameIndex = frameIndex;
                context.record(f);
            }
        });
        const std::vector<uint8_t> rgba = readTexels(device(), pair.output, 4);
        EXPECT_EQ(half(rgba, 0), expected[crossed ? 1 : 0]) << (crossed ? "crossed" : "straight") << ", left";
        EXPECT_EQ(half(rgba, kSize), expected[crossed ? 0 : 1])
            << (crossed ? "crossed" : "straight") << ", right";
    }
}

TEST_F(EngineRectangles, ARectangleOutsideADeclaredExtentIsRefusedByName) {
    const Scene a = scene(5);
    Target pair(device(), kPair, sideBySide(a.images[0], a.images[0]), sideBySide(a.images[1], a.images[1]));
    Context context(info(1));
    std::string input, output, negative;
    offline::submitAndWait(device(), [&](VkCommandBuffer cmd) {
        input = errorOf([&] { context.record(pair.frame(cmd, {40, 0}, {0, 0}, 0, true)); });
        output = errorOf([&] { context.record(pair.frame(cmd, {0, 0}, {0, 8}, 0, true)); });
        negative = errorOf([&] { context.record(pair.frame(cmd, {0, 0}, {-2, 0}, 0, true)); });
    });
    EXPECT_NE(input.find("FrameInfo::inputOffset 40,0 + FrameInfo::extent 32x32 exceeds gbuffer.images[0]'s "
                         "extent 64x32"),
              std::string::npos)
        << input;
    EXPECT_NE(
        output.find("FrameInfo::outputOffset 0,8 + FrameInfo::extent 32x32 exceeds output's extent 64x32"),
        std::string::npos)
        << output;
    EXPECT_NE(negative.find("FrameInfo::outputOffset is -2,0: expected 0 to 65535"), std::string::npos)
        << negative;
}

} // namespace
} // namespace charcoal::testing
