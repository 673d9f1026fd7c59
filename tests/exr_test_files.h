// EXR files the tests write themselves with the OpenEXR API, in every layout and naming a renderer uses, all
// holding one synthetic G-buffer: a lit sphere on background, its values exact in half precision so half and
// float files decode to the same numbers.
#pragma once

#include "offline/render/offline_renderer.h"

#include <ImfCompression.h>
#include <ImfHeader.h>
#include <ImfPixelType.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace charcoal::testing {

inline constexpr int kExrWidth = 64;
inline constexpr int kExrHeight = 48;

// The synthetic scene at a display-window pixel (any integer coordinates; outside the image too).
struct ScenePixel {
    float normal[3]; // world space, unit; 0 on background
    float uv[2];
    float coverage;   // 1 on the sphere, 0 elsewhere
    float intensity;  // Lambert with sceneLight()
    float depth;      // camera distance; +infinity on background
    float albedo[3];  // diffuse colour
    float beauty[4];  // premultiplied RGBA: albedo * intensity, alpha = coverage
    int x = 0, y = 0; // the pixel it is of
};

ScenePixel scenePixel(int x, int y);
Vec3 sceneLight();

// The scene as the pass's host G-buffer (hasIntensity true), kExrWidth x kExrHeight.
render::HostGBuffer sceneGBuffer();

// One channel of a test file and how to compute it from the scene.
struct TestChannel {
    std::string name;
    Imf::PixelType type = Imf::FLOAT;
    std::function<float(const ScenePixel&)> value;
};

struct TestPart {
    std::string name; // multi-part files only
    std::vector<TestChannel> channels;
    bool tiled = false;
    // In display-window pixels; empty box (min > max): the display window.
    Imath::Box2i dataWindow{Imath::V2i(0, 0), Imath::V2i(-1, -1)};
    Imf::Compression compression = Imf::ZIP_COMPRESSION;
    std::function<void(Imf::Header&)> attributes; // extra header attributes
};

// Writes one part as a single-part file, several as a multi-part file; display window kExrWidth x kExrHeight.
void writeTestExr(const std::filesystem::path& path, const std::vector<TestPart>& parts);

// Channel makers for the usual roles.
TestChannel normalChannel(const std::string& name, int component, Imf::PixelType type = Imf::FLOAT);
TestChannel uvChannel(const std::string& name, int component, Imf::PixelType type = Imf::FLOAT);
TestChannel beautyChannel(const std::string& name, int component, Imf::PixelType type = Imf::HALF);
TestChannel albedoChannel(const std::string& name, int component, Imf::PixelType type = Imf::HALF);
TestChannel depthChannel(const std::string& name, Imf::PixelType type = Imf::FLOAT);
TestChannel coverageChannel(const std::string& name, Imf::PixelType type = Imf::HALF);
TestChannel intensityChannel(const std::string& name, Imf::PixelType type = Imf::HALF);

// A Cycles multilayer file as Blender writes it: <layer>.Combined.RGBA (half), .Depth.Z, .Normal.XYZ,
// .UV.UVA (float), the BlenderMultiChannel attribute, and, with `composite`, the Composite.Combined layer.
// `diffuseColorPass` is "DiffCol" (Blender 2.8-3.x) or "Diffuse Color" (4.x); empty: no diffuse colour.
std::vector<TestChannel> blenderLayerChannels(const std::string& layer,
                                              const std::string& diffuseColorPass = "");
TestPart blenderPart(const std::vector<std::string>& layers, bool composite,
                     const std::string& diffuseColorPass = "");

// The scene's sphere before a wall (the upper half of the background) and a floor (the lower half), all
// covered, Nuke-named (N, A, intensity, uv), with object IDs in a Cryptomatte layer named as Arnold and Nuke
// name it (crypto_object00.r) and that layer's manifest in the header: `manifest`, by default
// kObjectsManifest ("Ball", "Wall", "Floor"). The wall's intensity is 0.3, the floor's 0.4.
inline constexpr uint32_t kBallHash = 0x6a2fb16e, kWallHash = 0x7c388f97, kFloorHash = 0x5e1d3b2a;
inline constexpr const char* kObjectsManifest = R"({"Ball":"6a2fb16e","Wall":"7c388f97","Floor":"5e1d3b2a"})";
void writeObjectsExr(const std::filesystem::path& path, const std::string& manifest = kObjectsManifest);

// A G-buffer with nothing covered, `width` x `height`: drawn, it is the bare page.
render::HostGBuffer emptyGBuffer(uint32_t width, uint32_t height);

// Overwrites the dataWindow attribute's max.x with min.x - 1: a zero-width window OpenEXR cannot write.
void makeDataWindowEmpty(const std::filesystem::path& path);

// The R, G, B and A channels of an EXR file, interleaved as floats; throws when one of them is missing.
std::vector<float> readRgba(const std::filesystem::path& path);

// A copy of the EXR `from` at `to`, every sample widened to float, keeping the channels `keep` accepts, its
// header edited by `editHeader` (both optional): fixtures without a pass, or with an attribute added.
void rewriteExr(const std::filesystem::path& from, const std::filesystem::path& to,
                const std::function<bool(const std::string& channel)>& keep,
                const std::function<void(Imf::Header&)>& editHeader);

} // namespace charcoal::testing
