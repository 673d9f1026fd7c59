// ContextCreateInfo::gbufferStorageFormat: the G-buffer read as storage images (imageLoad in GENERAL layout)
// where the frame's images allow it, through samplers where they do not. Both ways draw the same picture to
// the byte, in both barrier modes, through the C++ and the C interface; a format the pass cannot read so is
// refused by name. Under the validation layers, with synchronization validation.
#include "charcoal/charcoal_c.h"
#include "core/barriers.h"
#include "engine_frame.h"
#include "gpu_test.h"

#include <half.h>

#include <cstring>
#include <vector>

namespace charcoal::testing {
namespace {

constexpr VkExtent2D kExtent{64, 48};
constexpr VkImageUsageFlags kStorageInputUsage = kInputUsage | VK_IMAGE_USAGE_STORAGE_BIT;

bool sameState(const ImageState& a, const ImageState& b) {
    return a.stages == b.stages && a.access == b.access && a.layout == b.layout;
}

// The gradient G-buffer's texels widened to RGBA32F.
std::vector<uint8_t> floatTexels(const std::vector<uint8_t>& halves) {
    std::vector<uint8_t> floats(halves.size() * 2);
    for (size_t i = 0; i < halves.size() / 2; ++i) {
        half h;
        uint16_t bits;
        std::memcpy(&bits, &halves[i * 2], 2);
        h.setBits(bits);
        const float value = float(h);
        std::memcpy(&floats[i * 4], &value, 4);
    }
    return floats;
}

class EngineStorageReads : public GpuTest {
protected:
    // One frame of the gradient G-buffer in `format` with `usage`, drawn with `params` by `context` (in
    // `mode`: with BarrierMode::Caller the test moves the images into the states requirements() names);
    // the output's pixels.
    std::vector<uint8_t> draw(Context& context, VkFormat format, VkImageUsageFlags usage,
                              const Params& params, BarrierMode mode = BarrierMode::Library) {
        EngineImage gbuffer = createEngineImage(device(), format, kExtent, usage);
        EngineImage output = createEngineImage(device(), VK_FORMAT_R8G8B8A8_UNORM, kExtent, kOutputUsage);
        const std::vector<uint8_t> halves = gradientGBufferTexels(kExtent);
        uploadTexels(device(), gbuffer,
                     format == VK_FORMAT_R32G32B32A32_SFLOAT ? floatTexels(halves) : halves);
        const core::Device& d = device().device;
        offline::submitAndWait(device(), [&](VkCommandBuffer cmd) {
            FrameInfo frame = singleImageFrame(cmd, gbuffer, imageStates::copyDestination, output, kExtent);
            frame.frameIndex = frameIndex++;
            frame.params = params;
            const PassRequirements needs = context.requirements(frame.gbuffer);
            if (mode == BarrierMode::Caller) {
                VkImageMemoryBarrier2 in[2] = {
                    core::imageBarrier(gbuffer.image.image, imageStates::copyDestination, needs.gbuffer),
                    core::imageBarrier(output.image.image, imageStates::discard, needs.output)};
                core::pipelineBarrier(d, cmd, in);
            }
            context.record(frame);
            if (mode == BarrierMode::Caller) {
                VkImageMemoryBarrier2 out[2] = {
                    core::imageBarrier(gbuffer.image.image, needs.gbuffer,
                                       imageStates::fragmentShaderSampled),
                    core::imageBarrier(output.image.image, needs.output, imageStates::copySource)};
                core::pipelineBarrier(d, cmd, out);
            }
        });
        std::vector<uint8_t> pixels = readTexels(device(), output, 4);
        destroyEngineImage(device(), gbuffer);
        destroyEngineImage(device(), output);
        return pixels;
    }

    ContextCreateInfo infoFor(VkFormat storageFormat, BarrierMode mode = BarrierMode::Library) {
        ContextCreateInfo info = contextInfoFor(device(), kExtent, VK_FORMAT_R8G8B8A8_UNORM);
        info.gbufferStorageFormat = storageFormat;
        info.barrierMode = mode;
        return info;
    }

    static Params classic() {
        Params params;
        params.grain = GrainModel::Classic;
        return params;
    }

    // The state a Context reads a one-image G-buffer of `format` with `usage` in.
    ImageState readState(const Context& context, VkFormat format, VkImageUsageFlags usage) {
        GBufferInput gbuffer;
        InputImage image;
        image.format = format;
        image.usage = usage;
        gbuffer.images[0] = gbuffer.images[1] = image;
        return context.requirements(gbuffer).gbuffer;
    }

    uint32_t frameIndex = 0;
};

// The drawing (its key and tone abstraction sampling the G-buffer in GENERAL layout) and the article's
// grain, from RGBA16F and RGBA32F G-buffers: the storage reads draw what the sampled ones do.
TEST_F(EngineStorageReads, StorageAndSampledReadsDrawTheSamePicture) {
    for (VkFormat format : {VK_FORMAT_R16G16B16A16_SFLOAT, VK_FORMAT_R32G32B32A32_SFLOAT}) {
        SCOPED_TRACE(format == VK_FORMAT_R16G16B16A16_SFLOAT ? "RGBA16F" : "RGBA32F");
        Context sampled(infoFor(VK_FORMAT_UNDEFINED));
        Context storage(infoFor(format));
        EXPECT_TRUE(sameState(readState(storage, format, kStorageInputUsage),
                              imageStates::fragmentShaderReadGeneral));
        EXPECT_TRUE(
            sameState(readState(sampled, format, kStorageInputUsage), imageStates::fragmentShaderSampled));
        for (const Params& params : {Params{}, classic()}) {
            SCOPED_TRACE(params.grain == GrainModel::Classic ? "classic" : "coherent");
            const std::vector<uint8_t> expected = draw(sampled, format, kStorageInputUsage, params);
            EXPECT_EQ(draw(storage, format, kStorageInputUsage, params), expected)
                << "the storage reads drew another picture";
        }
    }
}

// Images without STORAGE usage, or of another format than the Context's, are sampled: the same picture,
// and requirements() names the sampled state.
TEST_F(EngineStorageReads, AFrameWhoseImagesDoNotAllowItIsSampled) {
    Context sampled(infoFor(VK_FORMAT_UNDEFINED));
    Context storage(infoFor(VK_FORMAT_R16G16B16A16_SFLOAT));
    EXPECT_TRUE(sameState(readState(storage, VK_FORMAT_R16G16B16A16_SFLOAT, kInputUsage),
                          imageStates::fragmentShaderSampled));
    EXPECT_TRUE(sameState(readState(storage, VK_FORMAT_R32G32B32A32_SFLOAT, kStorageInputUsage),
                          imageStates::fragmentShaderSampled));
    EXPECT_EQ(draw(storage, VK_FORMAT_R16G16B16A16_SFLOAT, kInputUsage, Params{}),
              draw(sampled, VK_FORMAT_R16G16B16A16_SFLOAT, kInputUsage, Params{}));
    EXPECT_EQ(draw(storage, VK_FORMAT_R32G32B32A32_SFLOAT, kStorageInputUsage, Params{}),
              draw(sampled, VK_FORMAT_R32G32B32A32_SFLOAT, kStorageInputUsage, Params{}));
}

// BarrierMode::Caller: the render graph leaves the images in the states requirements(gbuffer) names
// (GENERAL for the storage reads); the synchronization validation checks them.
TEST_F(EngineStorageReads, TheCallersBarriersFollowRequirements) {
    Context library(infoFor(VK_FORMAT_R16G16B16A16_SFLOAT));
    Context caller(infoFor(VK_FORMAT_R16G16B16A16_SFLOAT, BarrierMode::Caller));
    EXPECT_EQ(draw(caller, VK_FORMAT_R16G16B16A16_SFLOAT, kStorageInputUsage, Params{}, BarrierMode::Caller),
              draw(library, VK_FORMAT_R16G16B16A16_SFLOAT, kStorageInputUsage, Params{}));
}

TEST_F(EngineStorageReads, AFormatThePassCannotReadSoIsRefusedByName) {
    const std::string refused = errorMessage([&] { Context context(infoFor(VK_FORMAT_R8G8B8A8_UNORM)); });
    EXPECT_NE(refused.find("ContextCreateInfo::gbufferStorageFormat is VK_FORMAT_R8G8B8A8_UNORM"),
              std::string::npos)
        << refused;
    EXPECT_NE(refused.find("VK_FORMAT_R16G16B16A16_SFLOAT"), std::string::npos) << refused;
}

TEST_F(EngineStorageReads, TheCInterfaceNamesTheReadState) {
    charcoal_context_create_info info = cContextInfoFor(device(), kExtent, VK_FORMAT_R8G8B8A8_UNORM);
    info.gbuffer_storage_format = VK_FORMAT_R16G16B16A16_SFLOAT;
    charcoal_context context = nullptr;
    char message[256] = "";
    ASSERT_EQ(charcoal_context_create(&info, &context, message, sizeof message), CHARCOAL_SUCCESS) << message;
    charcoal_gbuffer gbuffer{};
    gbuffer.image_count = 1;
    gbuffer.images[0].format = VK_FORMAT_R16G16B16A16_SFLOAT;
    gbuffer.images[0].usage = kStorageInputUsage;
    charcoal_image_state state{};
    ASSERT_EQ(charcoal_context_gbuffer_read_state(context, &gbuffer, &state), CHARCOAL_SUCCESS)
        << charcoal_context_last_error(context);
    const charcoal_image_state general =
        charcoal_image_state_named(CHARCOAL_STATE_FRAGMENT_SHADER_READ_GENERAL);
    EXPECT_EQ(state.layout, VK_IMAGE_LAYOUT_GENERAL);
    EXPECT_EQ(state.access, general.access);
    gbuffer.images[0].usage = kInputUsage;
    ASSERT_EQ(charcoal_context_gbuffer_read_state(context, &gbuffer, &state), CHARCOAL_SUCCESS);
    EXPECT_EQ(state.layout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    EXPECT_NE(charcoal_context_gbuffer_read_state(context, nullptr, &state), CHARCOAL_SUCCESS);
    EXPECT_NE(std::strstr(charcoal_context_last_error(context), "gbuffer is NULL"), nullptr);
    charcoal_context_destroy(context);
}

} // namespace
} // namespace charcoal::testing
