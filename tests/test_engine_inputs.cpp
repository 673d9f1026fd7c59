// What engines hand over: every supported G-buffer encoding and output format, through the public API
// only, against the reference evaluation; and the refusals for what the pass cannot use.
#include "engine_frame.h"
#include "gpu_test.h"
#include "passes/input_formats.h"
#include "reference_charcoal.h"
#include "srgb_curve.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/packing.hpp>
#include <glm/mat3x3.hpp>

#include <cmath>
#include <cstring>

namespace charcoal::testing {
namespace {

constexpr uint32_t kSize = 32;

// --- texel packing, as an engine's shaders would store the values --------------------------------------

struct TexelFormat {
    VkFormat format;
    uint32_t channels;
    uint32_t bytes;
};

std::vector<TexelFormat> texelFormats() {
    return {{VK_FORMAT_R32G32B32A32_SFLOAT, 4, 16},
            {VK_FORMAT_R16G16B16A16_SFLOAT, 4, 8},
            {VK_FORMAT_R16G16_SFLOAT, 2, 4},
            {VK_FORMAT_R32G32_SFLOAT, 2, 8},
            {VK_FORMAT_R8G8B8A8_UNORM, 4, 4},
            {VK_FORMAT_R8G8B8A8_SNORM, 4, 4},
            {VK_FORMAT_A2B10G10R10_UNORM_PACK32, 4, 4},
            {VK_FORMAT_R8G8_UNORM, 2, 2},
            {VK_FORMAT_R16G16_SNORM, 2, 4},
            {VK_FORMAT_R8_UNORM, 1, 1}};
}

TexelFormat texelFormat(VkFormat format) {
    for (const TexelFormat& f : texelFormats())
        if (f.format == format) return f;
    throw std::runtime_error("test has no packing for this format");
}

// Stores v (channels values) into `out` and returns what the GPU will read back from it.
std::vector<float> packTexel(VkFormat format, const float* v, uint8_t* out) {
    TexelFormat f = texelFormat(format);
    std::vector<float> stored(f.channels);
    auto unorm = [](float x, float levels) { return std::round(std::clamp(x, 0.0f, 1.0f) * levels); };
    auto snorm = [](float x, float levels) { return std::round(std::clamp(x, -1.0f, 1.0f) * levels); };
    switch (format) {
    case VK_FORMAT_R32G32B32A32_SFLOAT:
    case VK_FORMAT_R32G32_SFLOAT:
        std::memcpy(out, v, f.bytes);
        for (uint32_t i = 0; i < f.channels; ++i)
            stored[i] = v[i];
        break;
    case VK_FORMAT_R16G16B16A16_SFLOAT:
    case VK_FORMAT_R16G16_SFLOAT:
        for (uint32_t i = 0; i < f.channels; ++i) {
            uint16_t h = glm::packHalf1x16(v[i]);
            std::memcpy(out + 2 * i, &h, 2);
            stored[i] = glm::unpackHalf1x16(h);
        }
        break;
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_R8G8_UNORM:
    case VK_FORMAT_R8_UNORM:
        for (uint32_t i = 0; i < f.channels; ++i)
            out[i] = uint8_t(unorm(v[i], 255)), stored[i] = out[i] / 255.0f;
        break;
    case VK_FORMAT_R8G8B8A8_SNORM:
        for (uint32_t i = 0; i < f.channels; ++i) {
            auto q = int8_t(snorm(v[i], 127));
            out[i] = uint8_t(q);
            stored[i] = std::max(q / 127.0f, -1.0f);
        }
        break;
    case VK_FORMAT_R16G16_SNORM:
        for (uint32_t i = 0; i < f.channels; ++i) {
            auto q = int16_t(snorm(v[i], 32767));
            std::memcpy(out + 2 * i, &q, 2);
            stored[i] = std::max(q / 32767.0f, -1.0f);
        }
        break;
    case VK_FORMAT_A2B10G10R10_UNORM_PACK32: {
        uint32_t r = uint32_t(unorm(v[0], 1023)), g = uint32_t(unorm(v[1], 1023)),
                 b = uint32_t(unorm(v[2], 1023));
        uint32_t a = uint32_t(unorm(v[3], 3));
        uint32_t packed = r | (g << 10) | (b << 20) | (a << 30);
        std::memcpy(out, &packed, 4);
        stored = {r / 1023.0f, g / 1023.0f, b / 1023.0f, a / 3.0f};
        break;
    }
    default:
        throw std::runtime_error("unreachable");
    }
    return stored;
}

glm::vec2 encodeOctahedral(glm::vec3 n) {
    n /= std::abs(n.x) + std::abs(n.y) + std::abs(n.z);
    glm::vec2 e(n.x, n.y);
    if (n.z < 0) e = (1.0f - glm::abs(glm::vec2(n.y, n.x))) * glm::vec2(n.x >= 0 ? 1 : -1, n.y >= 0 ? 1 : -1);
    return e;
}

glm::vec3 decodeOctahedral(glm::vec2 e) {
    glm::vec3 n(e, 1.0f - std::abs(e.x) - std::abs(e.y));
    if (n.z < 0) {
        glm::vec2 xy =
            (1.0f - glm::abs(glm::vec2(n.y, n.x))) * glm::vec2(n.x >= 0 ? 1 : -1, n.y >= 0 ? 1 : -1);
        n.x = xy.x, n.y = xy.y;
    }
    return n;
}

// --- an engine G-buffer layout, built from the canonical synthetic one ---------------------------------

struct Layout {
    const char* name;
    VkFormat normalFormat;
    NormalEncoding encoding;
    NormalSpace space = NormalSpace::World;
    CoverageSource coverage = CoverageSource::Channel; // Channel: the normal image's alpha, or image 3
    VkFormat depthFormat = VK_FORMAT_UNDEFINED;
    bool separateIntensity = false; // intensity in its own R8 image, UV in RG32F
};

struct EngineGBuffer {
    std::vector<EngineImage> images;
    EngineImage depth;
    GBufferInput input;
    render::HostGBuffer decoded; // what the GPU reads, decoded to the canonical encoding, for the reference
};

glm::mat4 worldToView() {
    return glm::lookAt(glm::vec3(2, 1, 3), glm::vec3(0), glm::vec3(0, 1, 0));
}

EngineGBuffer buildGBuffer(offline::HeadlessDevice& device, const Layout& layout,
                           const render::HostGBuffer& g) {
    bool octahedral = layout.encoding == NormalEncoding::SignedOctahedral ||
                      layout.encoding == NormalEncoding::UnormOctahedral;
    bool unormEncoding =
        layout.encoding == NormalEncoding::UnormXyz || layout.encoding == NormalEncoding::UnormOctahedral;
    TexelFormat normalFormat = texelFormat(layout.normalFormat);
    bool coverageInNormal = layout.coverage == CoverageSource::Channel && normalFormat.channels == 4;
    glm::mat3 toView(worldToView());

    EngineGBuffer e;
    e.decoded = g;
    size_t pixels = size_t(kSize) * kSize;
    std::vector<VkFormat> formats = {layout.normalFormat};
    formats.push_back(layout.separateIntensity ? VK_FORMAT_R8_UNORM : VK_FORMAT_R16G16B16A16_SFLOAT);
    if (layout.separateIntensity) formats.push_back(VK_FORMAT_R32G32_SFLOAT);
    if (layout.coverage == CoverageSource::Channel && !coverageInNormal)
        formats.push_back(VK_FORMAT_R8_UNORM);
    std::vector<std::vector<uint8_t>> texels(formats.size());
    for (size_t i = 0; i < formats.size(); ++i)
        texels[i].resize(pixels * texelFormat(formats[i]).bytes);
    std::vector<uint8_t> depthTexels(pixels * 4);

    for (size_t p = 0; p < pixels; ++p) {
        const float* n = &g.normalCoverage[p * 4];
        const float* s = &g.intensityUv[p * 4];
        glm::vec3 normal(n[0], n[1], n[2]);
        if (layout.space == NormalSpace::View) normal = toView * normal;
        float values[4] = {normal.x, normal.y, normal.z, n[3]};
        if (octahedral) {
            glm::vec2 oct = encodeOctahedral(normal);
            values[0] = oct.x, values[1] = oct.y;
        }
        if (unormEncoding)
            for (int c = 0; c < (octahedral ? 2 : 3); ++c)
                values[c] = values[c] * 0.5f + 0.5f;
        std::vector<float> stored =
            packTexel(layout.normalFormat, values, &texels[0][p * normalFormat.bytes]);
        glm::vec3 read(stored[0], stored[1], octahedral ? 0.0f : stored[2]);
        if (unormEncoding) read = read * 2.0f - 1.0f;
        glm::vec3 decoded = octahedral ? decodeOctahedral(glm::vec2(read)) : read;
        if (layout.space == NormalSpace::View) decoded = glm::transpose(toView) * decoded;
        float* out = &e.decoded.normalCoverage[p * 4];
        out[0] = decoded.x, out[1] = decoded.y, out[2] = decoded.z;

        float covered = n[3] > 0.0f ? 1.0f : 0.0f;
        if (coverageInNormal) out[3] = stored[3];
        if (layout.coverage == CoverageSource::Channel && !coverageInNormal) {
            float c = n[3];
            out[3] = packTexel(VK_FORMAT_R8_UNORM, &c, &texels.back()[p])[0];
        }
        if (layout.coverage != CoverageSource::Channel) {
            out[3] = covered;
            float background = layout.coverage == CoverageSource::Depth ? 1.0f : 0.0f;
            float depth = covered ? 0.5f : background;
            if (layout.depthFormat == VK_FORMAT_D32_SFLOAT) {
                std::memcpy(&depthTexels[p * 4], &depth, 4);
            } else { // D24: depth in the low 24 bits of a 32-bit texel
                uint32_t d24 = uint32_t(std::round(depth * 16777215.0f));
                std::memcpy(&depthTexels[p * 4], &d24, 4);
            }
        }

        float* surface = &e.decoded.intensityUv[p * 4];
        if (layout.separateIntensity) {
            surface[0] = packTexel(VK_FORMAT_R8_UNORM, &s[0], &texels[1][p])[0];
            packTexel(VK_FORMAT_R32G32_SFLOAT, &s[1], &texels[2][p * 8]);
        } else {
            std::vector<float> kept = packTexel(VK_FORMAT_R16G16B16A16_SFLOAT, s, &texels[1][p * 8]);
            surface[0] = kept[0], surface[1] = kept[1], surface[2] = kept[2];
        }
    }

    GBufferInput& in = e.input;
    in.imageCount = uint32_t(formats.size());
    for (size_t i = 0; i < formats.size(); ++i) {
        e.images.push_back(createEngineImage(device, formats[i], {kSize, kSize}, kInputUsage));
        uploadTexels(device, e.images.back(), texels[i]);
        in.images[i] = asInput(e.images.back(), imageStates::copyDestination);
    }
    in.normal = {0, 0};
    in.normalEncoding = layout.encoding;
    in.normalSpace = layout.space;
    glm::mat4 view = worldToView();
    std::memcpy(in.worldToView, &view[0][0], sizeof(in.worldToView));
    in.hasIntensity = g.hasIntensity;
    in.intensity = {1, 0};
    in.uv = layout.separateIntensity ? ChannelRef{2, 0} : ChannelRef{1, 1};
    in.coverageSource = layout.coverage;
    in.coverage = coverageInNormal ? ChannelRef{0, 3} : ChannelRef{in.imageCount - 1, 0};
    if (layout.coverage != CoverageSource::Channel) {
        e.depth = createEngineImage(device, layout.depthFormat, {kSize, kSize}, kInputUsage);
        uploadTexels(device, e.depth, depthTexels);
        in.depth = asInput(e.depth, imageStates::copyDestination);
    }
    return e;
}

void destroyGBuffer(offline::HeadlessDevice& device, EngineGBuffer& e) {
    for (EngineImage& image : e.images)
        destroyEngineImage(device, image);
    if (e.depth.image.image) destroyEngineImage(device, e.depth);
}

// The output's texels as display-referred 8-bit RGB, whatever its format.
std::vector<int> displayBytes(VkFormat format, const std::vector<uint8_t>& texels) {
    std::vector<int> rgb;
    size_t pixels = size_t(kSize) * kSize;
    auto encodeSrgb = [](float linear) {
        return int(std::lround(std::clamp(srgbFromLinear(linear), 0.0, 1.0) * 255.0));
    };
    for (size_t p = 0; p < pixels; ++p) {
        switch (format) {
        case VK_FORMAT_R8G8B8A8_UNORM:
        case VK_FORMAT_R8G8B8A8_SRGB:
            for (int c = 0; c < 3; ++c)
                rgb.push_back(texels[p * 4 + c]);
            break;
        case VK_FORMAT_B8G8R8A8_UNORM:
        case VK_FORMAT_B8G8R8A8_SRGB:
            for (int c = 2; c >= 0; --c)
                rgb.push_back(texels[p * 4 + c]);
            break;
        case VK_FORMAT_A2B10G10R10_UNORM_PACK32: {
            uint32_t packed;
            std::memcpy(&packed, &texels[p * 4], 4);
            for (int c = 0; c < 3; ++c)
                rgb.push_back(int(std::lround(((packed >> (10 * c)) & 1023) / 1023.0f * 255.0f)));
            break;
        }
        case VK_FORMAT_R16G16B16A16_SFLOAT:
            for (int c = 0; c < 3; ++c) {
                uint16_t h;
                std::memcpy(&h, &texels[p * 8 + 2 * c], 2);
                rgb.push_back(encodeSrgb(glm::unpackHalf1x16(h)));
            }
            break;
        default:
            throw std::runtime_error("no readback conversion");
        }
    }
    return rgb;
}

size_t outputBytesPerTexel(VkFormat format) {
    return format == VK_FORMAT_R16G16B16A16_SFLOAT ? 8 : 4;
}

class EngineInputs : public GpuTest {
protected:
    // Renders the layout into `outputFormat` and returns the worst difference from the reference, in levels.
    int worstDifference(const Layout& layout, VkFormat outputFormat, bool hasIntensity) {
        Params params;
        params.grain = GrainModel::Classic;        // the reference evaluates the article's grain
        params.paperScale = float(kSize) / 512.0f; // one paper texel per pixel (see reference_charcoal.h)
        render::HostGBuffer canonical = syntheticGBuffer(kSize, params, hasIntensity, 11);
        EngineGBuffer g = buildGBuffer(device(), layout, canonical);
        EngineImage output = createEngineImage(device(), outputFormat, {kSize, kSize}, kOutputUsage);
        Context context(contextInfoFor(device(), {kSize, kSize}, outputFormat));
        offline::submitAndWait(device(), [&](VkCommandBuffer cmd) {
            FrameInfo frame;
            frame.commandBuffer = cmd;
            frame.gbuffer = g.input;
            frame.output = asReadbackOutput(output);
            frame.extent = {kSize, kSize};
            frame.params = params;
            context.record(frame);
        });
        std::vector<int> got =
            displayBytes(outputFormat, readTexels(device(), output, outputBytesPerTexel(outputFormat)));
        ReferenceTextures textures = makeReferenceTextures(params);
        int worst = 0;
        for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = 0; x < kSize; ++x) {
                std::array<float, 3> want = referencePixel(g.decoded, params, textures, x, y);
                for (int c = 0; c < 3; ++c)
                    worst = std::max(
                        worst, std::abs(int(std::lround(want[c] * 255.0f)) - got[(y * kSize + x) * 3 + c]));
            }
        destroyEngineImage(device(), output);
        destroyGBuffer(device(), g);
        return worst;
    }
};

TEST_F(EngineInputs, EveryNormalEncodingMatchesTheReference) {
    const Layout layouts[] = {
        {"RGBA16F signed xyz", VK_FORMAT_R16G16B16A16_SFLOAT, NormalEncoding::SignedXyz},
        {"RGBA32F signed xyz", VK_FORMAT_R32G32B32A32_SFLOAT, NormalEncoding::SignedXyz},
        {"RGBA8 unorm xyz", VK_FORMAT_R8G8B8A8_UNORM, NormalEncoding::UnormXyz},
        {"RGB10A2 unorm xyz", VK_FORMAT_A2B10G10R10_UNORM_PACK32, NormalEncoding::UnormXyz},
        {"RGBA8 snorm xyz", VK_FORMAT_R8G8B8A8_SNORM, NormalEncoding::SignedXyz},
        {"RG16F octahedral", VK_FORMAT_R16G16_SFLOAT, NormalEncoding::SignedOctahedral},
        {"RG8 unorm octahedral", VK_FORMAT_R8G8_UNORM, NormalEncoding::UnormOctahedral},
        {"RG16 snorm octahedral, view space", VK_FORMAT_R16G16_SNORM, NormalEncoding::SignedOctahedral,
         NormalSpace::View},
        {"RGBA16F, view space, separate intensity and UV", VK_FORMAT_R16G16B16A16_SFLOAT,
         NormalEncoding::SignedXyz, NormalSpace::View, CoverageSource::Channel, VK_FORMAT_UNDEFINED, true},
    };
    for (const Layout& layout : layouts) {
        for (bool hasIntensity : {true, false}) {
            SCOPED_TRACE(std::string(layout.name) +
                         (hasIntensity ? ", intensity given" : ", Lambert from normals"));
            EXPECT_LE(worstDifference(layout, VK_FORMAT_R8G8B8A8_SRGB, hasIntensity), 2);
        }
    }
}

TEST_F(EngineInputs, CoverageFromDepthInEveryDepthConvention) {
    const Layout layouts[] = {
        {"D32 standard Z", VK_FORMAT_R16G16_SFLOAT, NormalEncoding::SignedOctahedral, NormalSpace::World,
         CoverageSource::Depth, VK_FORMAT_D32_SFLOAT},
        {"D32 reversed Z", VK_FORMAT_R16G16_SFLOAT, NormalEncoding::SignedOctahedral, NormalSpace::World,
         CoverageSource::DepthReversed, VK_FORMAT_D32_SFLOAT},
        {"D24S8 standard Z", VK_FORMAT_R8G8B8A8_UNORM, NormalEncoding::UnormXyz, NormalSpace::World,
         CoverageSource::Depth, VK_FORMAT_D24_UNORM_S8_UINT},
        {"D24S8 reversed Z", VK_FORMAT_R16G16B16A16_SFLOAT, NormalEncoding::SignedXyz, NormalSpace::View,
         CoverageSource::DepthReversed, VK_FORMAT_D24_UNORM_S8_UINT},
    };
    for (const Layout& layout : layouts) {
        SCOPED_TRACE(layout.name);
        EXPECT_LE(worstDifference(layout, VK_FORMAT_R8G8B8A8_SRGB, false), 2);
    }
}

TEST_F(EngineInputs, EveryOutputFormatShowsTheSameDrawing) {
    Layout layout{"RGBA16F", VK_FORMAT_R16G16B16A16_SFLOAT, NormalEncoding::SignedXyz};
    for (VkFormat format : Context::supportedOutputFormats()) {
        SCOPED_TRACE(passes::formatName(format));
        EXPECT_LE(worstDifference(layout, format, true), 2);
    }
}

} // namespace
} // namespace charcoal::testing
