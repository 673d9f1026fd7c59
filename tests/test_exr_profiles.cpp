// Every channel profile and file layout decodes to the same G-buffer: files written here with the OpenEXR API
// in Blender's, Nuke's, Arnold's and our own naming, scanline and tiled, single- and multi-part, half and
// float, with data windows inside and beyond the display window.
#include "offline/frames/compositor.h"

#include "charcoal/error.h"
#include "cli_runner.h"
#include "error_message.h"
#include "exr_test_files.h"

#include <ImfStandardAttributes.h>
#include <ImfStringAttribute.h>
#include <ImfVecAttribute.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace charcoal::testing {
namespace {

using exr::Role;

exr::DecodedExr decode(const std::filesystem::path& path, const exr::ProfileRequest& request = {},
                       const exr::Interpretation& how = {}) {
    io::ExrFile file(path, 1);
    return exr::decodeGBuffer(file, exr::mapChannels(file, request), how);
}

// Normal, coverage and UV exactly as the scene; intensity within `tolerance` of `intensity(pixel)`.
void expectScene(const exr::DecodedExr& decoded, float tolerance = 0,
                 std::function<float(const ScenePixel&)> intensity = {}) {
    const render::HostGBuffer expected = sceneGBuffer();
    const render::HostGBuffer& g = decoded.gbuffer;
    ASSERT_EQ(g.width, expected.width);
    ASSERT_EQ(g.height, expected.height);
    // Lambert is left to the pass: the G-buffer then carries no intensity, as an engine's without lighting.
    const bool lambert = decoded.intensity == exr::IntensitySource::Lambert;
    EXPECT_EQ(g.hasIntensity, !lambert);
    EXPECT_EQ(decoded.nonFinitePixels, 0u);
    int mismatches = 0;
    for (size_t p = 0; p < size_t(g.width) * g.height && mismatches < 5; ++p) {
        ScenePixel pixel = scenePixel(int(p % g.width), int(p / g.width));
        float want = lambert                           ? 0.0f
                     : pixel.coverage > 0 && intensity ? intensity(pixel)
                                                       : expected.intensityUv[p * 4];
        bool same = std::abs(g.intensityUv[p * 4] - want) <= tolerance;
        for (int c = 0; c < 4; ++c)
            same = same && g.normalCoverage[p * 4 + c] == expected.normalCoverage[p * 4 + c];
        for (int c = 1; c < 3; ++c)
            same = same && g.intensityUv[p * 4 + c] == expected.intensityUv[p * 4 + c];
        // The view depth, where the file has one: the scene's, to the precision of a half-float file; 0 off
        // the surface.
        const float depth = g.hasViewDepth && pixel.coverage > 0 ? pixel.depth : 0.0f;
        same = same && std::abs(g.intensityUv[p * 4 + 3] - depth) <= 4e-3f * depth;
        if (!same) {
            ++mismatches;
            ADD_FAILURE() << "pixel (" << p % g.width << ", " << p / g.width << "): normal/coverage "
                          << g.normalCoverage[p * 4] << " " << g.normalCoverage[p * 4 + 1] << " "
                          << g.normalCoverage[p * 4 + 2] << " " << g.normalCoverage[p * 4 + 3] << " expected "
                          << expected.normalCoverage[p * 4] << " " << expected.normalCoverage[p * 4 + 1]
                          << " " << expected.normalCoverage[p * 4 + 2] << " "
                          << expected.normalCoverage[p * 4 + 3] << "; intensity/uv " << g.intensityUv[p * 4]
                          << " " << g.intensityUv[p * 4 + 1] << " " << g.intensityUv[p * 4 + 2]
                          << " expected " << want;
        }
    }
}

float beautyLuminance(const ScenePixel& p) {
    return 0.2126f * p.beauty[0] + 0.7152f * p.beauty[1] + 0.0722f * p.beauty[2];
}

std::vector<TestChannel> nukeChannels(Imf::PixelType type, const std::vector<std::string>& normalSuffixes) {
    std::vector<TestChannel> channels;
    for (int c = 0; c < 3; ++c)
        channels.push_back(normalChannel("N." + normalSuffixes[size_t(c)], c, type));
    channels.push_back(uvChannel("uv.U", 0, type));
    channels.push_back(uvChannel("uv.V", 1, type));
    const char* rgba[] = {"R", "G", "B", "A"};
    for (int c = 0; c < 4; ++c)
        channels.push_back(beautyChannel(rgba[c], c, type));
    channels.push_back(depthChannel("Z"));
    return channels;
}

class ExrProfiles : public ::testing::Test {
protected:
    TempDir dir;
};

TEST_F(ExrProfiles, BlenderOneViewLayerWithComposite) {
    writeTestExr(dir / "b.exr", {blenderPart({"ViewLayer"}, true)});
    io::ExrFile file(dir / "b.exr", 1);
    exr::ChannelMapping mapping = exr::mapChannels(file, {});
    EXPECT_EQ(mapping.profile->name, "blender");
    EXPECT_EQ(mapping.layer, "ViewLayer");
    EXPECT_EQ(mapping[Role::Normal][0]->name, "ViewLayer.Normal.X");
    EXPECT_EQ(mapping[Role::Uv][1]->name, "ViewLayer.UV.V");
    EXPECT_EQ(mapping[Role::Coverage][0]->name, "ViewLayer.Combined.A");
    EXPECT_EQ(mapping[Role::Depth][0]->name, "ViewLayer.Depth.Z");
    // Alpha is 1 everywhere (film not transparent): the zero normals mark the background.
    exr::DecodedExr decoded = exr::decodeGBuffer(file, mapping, {});
    EXPECT_EQ(decoded.intensity, exr::IntensitySource::Beauty);
    expectScene(decoded, 1e-6f, beautyLuminance);
}

// A renderer's antialiased silhouette: alpha fractional and the beauty premultiplied by it. The intensity
// taken from the beauty is unpremultiplied, so an edge pixel carries the surface's own tone and the pass
// blends it with the paper by the alpha alone: no dark halo from counting the coverage twice.
TEST_F(ExrProfiles, PremultipliedBeautyAtFractionalAlphaKeepsTheSurfacesTone) {
    const float alpha = 0.375f; // exact in half
    std::vector<TestChannel> channels{normalChannel("N.X", 0), normalChannel("N.Y", 1),
                                      normalChannel("N.Z", 2), uvChannel("uv.U", 0), uvChannel("uv.V", 1)};
    channels.push_back({"A", Imf::HALF, [&](const ScenePixel& p) { return p.coverage * alpha; }});
    for (int c = 0; c < 3; ++c)
        channels.push_back({std::string(1, "RGB"[c]), Imf::FLOAT,
                            [&, c](const ScenePixel& p) { return p.beauty[c] * p.coverage * alpha; }});
    writeTestExr(dir / "edge.exr", {{"", channels}});
    exr::DecodedExr decoded = decode(dir / "edge.exr");
    ASSERT_EQ(decoded.intensity, exr::IntensitySource::Beauty);
    const render::HostGBuffer& g = decoded.gbuffer;
    size_t covered = 0;
    for (size_t p = 0; p < size_t(g.width) * g.height; ++p) {
        const ScenePixel pixel = scenePixel(int(p % g.width), int(p / g.width));
        if (pixel.coverage == 0) continue;
        ++covered;
        ASSERT_FLOAT_EQ(g.normalCoverage[p * 4 + 3], alpha) << "pixel " << p;
        ASSERT_NEAR(g.intensityUv[p * 4], std::min(beautyLuminance(pixel), 1.0f), 1e-5f) << "pixel " << p;
    }
    EXPECT_GT(covered, 100u);
}

TEST_F(ExrProfiles, BlenderTwoViewLayersNeedLayer) {
    writeTestExr(dir / "b.exr", {blenderPart({"ViewLayer", "ViewLayer.001"}, true)});
    std::string message = errorOf([&] { decode(dir / "b.exr"); });
    EXPECT_NE(message.find("several view layers"), std::string::npos) << message;
    EXPECT_NE(message.find("'ViewLayer', 'ViewLayer.001'"), std::string::npos) << message;
    EXPECT_NE(message.find("--layer"), std::string::npos) << message;
    exr::ProfileRequest request;
    request.layer = "ViewLayer.001"; // a dotted layer name: the pass and channel are the last two fields
    io::ExrFile file(dir / "b.exr", 1);
    exr::ChannelMapping mapping = exr::mapChannels(file, request);
    EXPECT_EQ(mapping[Role::Normal][2]->name, "ViewLayer.001.Normal.Z");
    expectScene(exr::decodeGBuffer(file, mapping, {}), 1e-6f, beautyLuminance);
    request.layer = "Nope";
    message = errorOf([&] { decode(dir / "b.exr", request); });
    EXPECT_NE(message.find("no view layer 'Nope'"), std::string::npos) << message;
}

TEST_F(ExrProfiles, BlenderOldAndNewDiffuseColourNames) {
    for (std::string pass : {"DiffCol", "Diffuse Color"}) {
        SCOPED_TRACE(pass);
        writeTestExr(dir / "b.exr", {blenderPart({"RenderLayer"}, false, pass)});
        io::ExrFile file(dir / "b.exr", 1);
        exr::ChannelMapping mapping = exr::mapChannels(file, {});
        ASSERT_TRUE(mapping.has(Role::Albedo));
        EXPECT_EQ(mapping[Role::Albedo][0]->name, "RenderLayer." + pass + ".R");
        exr::Interpretation how;
        how.intensity = exr::IntensitySource::Lighting; // beauty / albedo: the shading alone
        expectScene(exr::decodeGBuffer(file, mapping, how), 2e-3f,
                    [](const ScenePixel& p) { return p.intensity; });
    }
}

TEST_F(ExrProfiles, NukeNamingHalfAndFloat) {
    for (Imf::PixelType type : {Imf::HALF, Imf::FLOAT}) {
        writeTestExr(dir / "n.exr", {{"", nukeChannels(type, {"red", "green", "blue"})}});
        io::ExrFile file(dir / "n.exr", 1);
        exr::ChannelMapping mapping = exr::mapChannels(file, {});
        EXPECT_EQ(mapping.profile->name, "nuke");
        EXPECT_EQ(mapping[Role::Normal][0]->name, "N.red");
        EXPECT_EQ(mapping[Role::Beauty][1]->name, "G");
        expectScene(exr::decodeGBuffer(file, mapping, {}), 1e-6f, beautyLuminance);
    }
}

TEST_F(ExrProfiles, ArnoldNamingWithLambertAndChannelOverride) {
    std::vector<TestChannel> channels = {normalChannel("N.R", 0), normalChannel("N.G", 1),
                                         normalChannel("N.B", 2), uvChannel("st.x", 0),
                                         uvChannel("st.y", 1),    depthChannel("Z")};
    writeTestExr(dir / "a.exr", {{"", channels}});
    exr::ProfileRequest request;
    request.overrides.push_back(exr::parseChannelOverride("uv=st.x,st.y"));
    // No alpha: coverage from the finite depth; no beauty: Lambert from the normals and the default light.
    exr::DecodedExr decoded = decode(dir / "a.exr", request);
    EXPECT_EQ(decoded.intensity, exr::IntensitySource::Lambert);
    EXPECT_EQ(decoded.light, Params{}.light);
    expectScene(decoded);
}

TEST_F(ExrProfiles, MultiPartChoosesPartsByName) {
    std::vector<TestChannel> rgba, normals, uv;
    const char* names[] = {"R", "G", "B", "A"};
    for (int c = 0; c < 4; ++c)
        rgba.push_back(beautyChannel(names[c], c));
    for (int c = 0; c < 3; ++c)
        normals.push_back(normalChannel(std::string("N.") + "XYZ"[c], c));
    uv = {uvChannel("uv.U", 0), uvChannel("uv.V", 1), coverageChannel("A")};
    writeTestExr(dir / "m.exr", {{"rgba", rgba}, {"N", normals}, {"uv", uv}});
    // "A" is in two parts: which one is meant cannot be guessed.
    std::string message = errorOf([&] { decode(dir / "m.exr"); });
    EXPECT_NE(message.find("channel 'A' is in parts 'rgba', 'uv'"), std::string::npos) << message;
    exr::ProfileRequest request;
    request.overrides.push_back(exr::parseChannelOverride("coverage=A"));
    request.part = "nothere";
    message = errorOf([&] { decode(dir / "m.exr", request); });
    EXPECT_NE(message.find("no part named 'nothere'; its parts are 'rgba', 'N', 'uv'"), std::string::npos)
        << message;
    // With the alpha of part "uv" renamed away, the union of parts is a whole G-buffer.
    uv[2].name = "mask";
    writeTestExr(dir / "m.exr", {{"rgba", rgba}, {"N", normals}, {"uv", uv}});
    expectScene(decode(dir / "m.exr"), 1e-6f, beautyLuminance);
}

TEST_F(ExrProfiles, TiledWithMipmaps) {
    TestPart part{"", nukeChannels(Imf::HALF, {"X", "Y", "Z"})};
    part.tiled = true;
    part.compression = Imf::PIZ_COMPRESSION;
    writeTestExr(dir / "t.exr", {part});
    expectScene(decode(dir / "t.exr"), 1e-6f, beautyLuminance);
}

TEST_F(ExrProfiles, DataWindowInsideAndBeyondTheDisplayWindow) {
    for (Imath::Box2i window : {Imath::Box2i(Imath::V2i(10, 4), Imath::V2i(52, 43)),
                                Imath::Box2i(Imath::V2i(-7, -3), Imath::V2i(70, 52))}) {
        for (bool tiled : {false, true}) {
            TestPart part{"", nukeChannels(Imf::FLOAT, {"X", "Y", "Z"})};
            part.dataWindow = window;
            part.tiled = tiled;
            writeTestExr(dir / "d.exr", {part});
            io::ExrFile file(dir / "d.exr", 1);
            EXPECT_EQ(file.width(), kExrWidth);
            EXPECT_EQ(file.height(), kExrHeight);
            exr::DecodedExr decoded = decode(dir / "d.exr");
            // Outside the data window is background; the sphere (13.5..49.5 x 5.5..41.5) is intact.
            expectScene(decoded, 1e-6f, beautyLuminance);
        }
    }
}

TEST_F(ExrProfiles, CameraSpaceNormalsGoToThePassWithWorldToCamera) {
    // A camera turned 90 degrees about +Y: world +X is camera +Z. The normals stay in camera space, as an
    // engine's view-space G-buffer, and the pass gets the matrix to turn its light into that space
    // (CompositeGpu.CameraSpaceNormalsDrawLikeWorldSpace draws both).
    Imath::M44f worldToCamera;
    worldToCamera.setEulerAngles(Imath::V3f(0, std::numbers::pi_v<float> / 2, 0));
    TestPart part{"", nukeChannels(Imf::FLOAT, {"X", "Y", "Z"})};
    for (int c = 0; c < 3; ++c)
        part.channels[size_t(c)].value = [c, worldToCamera](const ScenePixel& p) {
            Imath::V3f n(p.normal[0], p.normal[1], p.normal[2]), camera;
            worldToCamera.multDirMatrix(n, camera);
            return camera[c];
        };
    part.attributes = [worldToCamera](Imf::Header& header) { Imf::addWorldToCamera(header, worldToCamera); };
    writeTestExr(dir / "c.exr", {part});
    exr::Interpretation how;
    how.normalSpace = NormalSpace::View;
    how.intensity = exr::IntensitySource::Lambert;
    exr::DecodedExr decoded = decode(dir / "c.exr", {}, how);
    EXPECT_EQ(decoded.gbuffer.normalSpace, NormalSpace::View);
    EXPECT_FALSE(decoded.gbuffer.hasIntensity);
    for (int i = 0; i < 16;
         ++i) // OpenEXR's row-vector matrix row by row: the column-vector one, column-major
        EXPECT_EQ(decoded.gbuffer.worldToView[size_t(i)], worldToCamera[i / 4][i % 4]) << "element " << i;
    const size_t centre = (24 * kExrWidth + 40) * 4;
    ScenePixel pixel = scenePixel(40, 24);
    Imath::V3f stored;
    worldToCamera.multDirMatrix(Imath::V3f(pixel.normal[0], pixel.normal[1], pixel.normal[2]), stored);
    for (int c = 0; c < 3; ++c)
        EXPECT_EQ(decoded.gbuffer.normalCoverage[centre + size_t(c)], stored[c]) << "component " << c;
    // Without the attribute, --camera is required and says so.
    part.attributes = {};
    writeTestExr(dir / "c.exr", {part});
    std::string message = errorOf([&] { decode(dir / "c.exr", {}, how); });
    EXPECT_NE(message.find("no worldToCamera attribute"), std::string::npos) << message;
    EXPECT_NE(message.find("--camera"), std::string::npos) << message;
    how.worldToCamera.emplace();
    for (int i = 0; i < 16; ++i)
        how.worldToCamera->at(size_t(i)) = worldToCamera[i / 4][i % 4];
    decoded = decode(dir / "c.exr", {}, how);
    EXPECT_EQ(decoded.gbuffer.worldToView, *how.worldToCamera);
}

TEST_F(ExrProfiles, MissingRolesListFoundMissingAndChannels) {
    writeTestExr(dir / "x.exr", {{"",
                                  {normalChannel("N.X", 0), normalChannel("N.Y", 1), normalChannel("N.Z", 2),
                                   beautyChannel("R", 0)}}});
    std::string message = errorOf([&] { decode(dir / "x.exr"); });
    EXPECT_NE(message.find("missing uv (uv.U/V, or a position in P.X/Y/Z, or depth in Z), coverage (A, or "
                           "finite depth in Z)"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("found normal (N.X, N.Y, N.Z)"), std::string::npos) << message;
    EXPECT_NE(message.find("the file's channels are N.X, N.Y, N.Z, R"), std::string::npos) << message;
    EXPECT_NE(message.find("--channel ROLE=NAME"), std::string::npos) << message;

    // Under --part, only that part's channels were looked at, and only they are listed.
    writeTestExr(dir / "parts.exr",
                 {{"rgba", {beautyChannel("R", 0), coverageChannel("A")}},
                  {"aovs", {normalChannel("N.X", 0), normalChannel("N.Y", 1), normalChannel("N.Z", 2)}}});
    exr::ProfileRequest aovs;
    aovs.part = "aovs";
    message = errorOf([&] { decode(dir / "parts.exr", aovs); });
    EXPECT_NE(message.find("the channels of part 'aovs' are N.X, N.Y, N.Z."), std::string::npos) << message;
}

TEST_F(ExrProfiles, NonFiniteValuesBecomeBackgroundAndAreCounted) {
    TestPart part{"", nukeChannels(Imf::FLOAT, {"X", "Y", "Z"})};
    part.channels[0].value = [](const ScenePixel& p) {
        return p.coverage > 0 && p.uv[1] < 0.4f ? std::numeric_limits<float>::quiet_NaN() : p.normal[0];
    };
    part.channels[1].value = [](const ScenePixel& p) {
        return p.coverage > 0 && p.uv[1] > 0.6f ? std::numeric_limits<float>::infinity() : p.normal[1];
    };
    writeTestExr(dir / "nan.exr", {part});
    exr::DecodedExr decoded = decode(dir / "nan.exr");
    EXPECT_GT(decoded.nonFinitePixels, 100u);
    size_t bad = 0;
    for (int y = 0; y < kExrHeight; ++y)
        for (int x = 0; x < kExrWidth; ++x) {
            ScenePixel p = scenePixel(x, y);
            const float* nc = &decoded.gbuffer.normalCoverage[(size_t(y) * kExrWidth + size_t(x)) * 4];
            for (int c = 0; c < 4; ++c)
                ASSERT_TRUE(std::isfinite(nc[c]));
            if (p.coverage > 0 && (p.uv[1] < 0.4f || p.uv[1] > 0.6f)) {
                EXPECT_EQ(nc[3], 0.0f);
                ++bad;
            }
        }
    EXPECT_EQ(decoded.nonFinitePixels, bad);
}

TEST_F(ExrProfiles, CharcoalProfileIsDetectedByItsAttribute) {
    std::vector<TestChannel> channels = {
        normalChannel("N.X", 0),       normalChannel("N.Y", 1), normalChannel("N.Z", 2), coverageChannel("A"),
        intensityChannel("intensity"), uvChannel("uv.U", 0),    uvChannel("uv.V", 1)};
    TestPart part{"", channels};
    part.attributes = [](Imf::Header& header) {
        header.insert("charcoal.gbuffer", Imf::StringAttribute("1"));
        header.insert("charcoal.light", Imf::V3fAttribute(Imath::V3f(1, 2, 3)));
    };
    writeTestExr(dir / "g.exr", {part});
    exr::DecodedExr decoded = decode(dir / "g.exr");
    EXPECT_EQ(decoded.intensity, exr::IntensitySource::Channel);
    EXPECT_EQ(decoded.light, (Vec3{1, 2, 3}));
    expectScene(decoded);
}

} // namespace
} // namespace charcoal::testing
