#include "exr_test_files.h"

#include "cli_runner.h"
#include "offline/io/exr_channels.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfInputFile.h>
#include <ImfMultiPartOutputFile.h>
#include <ImfOutputFile.h>
#include <ImfOutputPart.h>
#include <ImfPartType.h>
#include <ImfStringAttribute.h>
#include <ImfTiledOutputFile.h>
#include <ImfTiledOutputPart.h>
#include <half.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>

namespace charcoal::testing {
namespace {

constexpr float kCenterX = 31.5f, kCenterY = 23.5f, kRadius = 18.0f;

float h(float v) {
    return float(half(v));
}

// Samples of one channel over a box, in the channel's own type.
struct Samples {
    std::vector<char> bytes;
    size_t size = 4;
};

Samples samplesOf(const TestChannel& channel, const Imath::Box2i& box) {
    Samples s;
    s.size = channel.type == Imf::HALF ? 2 : 4;
    const int width = box.max.x - box.min.x + 1, height = box.max.y - box.min.y + 1;
    s.bytes.resize(size_t(width) * size_t(height) * s.size);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            float value = channel.value(scenePixel(box.min.x + x, box.min.y + y));
            char* at = s.bytes.data() + (size_t(y) * size_t(width) + size_t(x)) * s.size;
            if (channel.type == Imf::HALF) {
                half v(value);
                std::memcpy(at, &v, 2);
            } else if (channel.type == Imf::UINT) {
                uint32_t v = uint32_t(value);
                std::memcpy(at, &v, 4);
            } else {
                std::memcpy(at, &value, 4);
            }
        }
    return s;
}

Imf::Header headerOf(const TestPart& part, bool multiPart) {
    Imath::Box2i display(Imath::V2i(0, 0), Imath::V2i(kExrWidth - 1, kExrHeight - 1));
    Imath::Box2i data = part.dataWindow.isEmpty() ? display : part.dataWindow;
    Imf::Header header(display, data, 1.0f, Imath::V2f(0, 0), 1.0f, Imf::INCREASING_Y, part.compression);
    for (const TestChannel& channel : part.channels)
        header.channels().insert(channel.name, Imf::Channel(channel.type));
    if (part.tiled) header.setTileDescription(Imf::TileDescription(16, 16, Imf::MIPMAP_LEVELS));
    if (multiPart) {
        header.setName(part.name);
        header.setType(part.tiled ? Imf::TILEDIMAGE : Imf::SCANLINEIMAGE);
    }
    if (part.attributes) part.attributes(header);
    return header;
}

// The samples stay alive in `storage` while the frame buffer points at them.
Imf::FrameBuffer frameBufferOf(const TestPart& part, const Imath::Box2i& data,
                               std::vector<Samples>& storage) {
    Imf::FrameBuffer frameBuffer;
    storage.reserve(part.channels.size());
    const int64_t width = data.max.x - data.min.x + 1;
    for (const TestChannel& channel : part.channels) {
        Samples& s = storage.emplace_back(samplesOf(channel, data));
        frameBuffer.insert(channel.name, Imf::Slice::Make(channel.type, s.bytes.data(), data, s.size,
                                                          s.size * size_t(width)));
    }
    return frameBuffer;
}

// Levels above 0 get level 0's top-left pixels: the reader only reads level 0, which is what is checked.
template <typename Output> void writeTiles(Output& out) {
    for (int level = 0; level < out.numLevels(); ++level)
        out.writeTiles(0, out.numXTiles(level) - 1, 0, out.numYTiles(level) - 1, level);
}

} // namespace

Vec3 sceneLight() {
    return Params{}.light;
}

ScenePixel scenePixel(int x, int y) {
    ScenePixel p{};
    p.x = x, p.y = y;
    float dx = (float(x) - kCenterX) / kRadius, dy = (float(y) - kCenterY) / kRadius;
    float r2 = dx * dx + dy * dy;
    p.depth = std::numeric_limits<float>::infinity();
    if (r2 >= 1.0f) return p;
    float nz = std::sqrt(1.0f - r2);
    p.normal[0] = h(dx), p.normal[1] = h(-dy), p.normal[2] = h(nz);
    p.uv[0] = h(float(x) / kExrWidth), p.uv[1] = h(float(y) / kExrHeight);
    p.coverage = 1;
    Vec3 l = sceneLight();
    float length = std::sqrt(l.x * l.x + l.y * l.y + l.z * l.z);
    float lambert = (p.normal[0] * l.x + p.normal[1] * l.y + p.normal[2] * l.z) / length;
    p.intensity = h(std::clamp(lambert, 0.0f, 1.0f));
    p.depth = 5.0f - nz;
    const float albedo[3] = {0.75f, 0.5f, 0.25f};
    for (int c = 0; c < 3; ++c)
        p.albedo[c] = albedo[c], p.beauty[c] = h(albedo[c] * p.intensity);
    p.beauty[3] = 1;
    return p;
}

render::HostGBuffer sceneGBuffer() {
    render::HostGBuffer g;
    g.width = kExrWidth;
    g.height = kExrHeight;
    g.normalCoverage.resize(size_t(kExrWidth) * kExrHeight * 4);
    g.intensityUv.resize(g.normalCoverage.size());
    for (int y = 0; y < kExrHeight; ++y)
        for (int x = 0; x < kExrWidth; ++x) {
            ScenePixel p = scenePixel(x, y);
            float* nc = &g.normalCoverage[(size_t(y) * kExrWidth + size_t(x)) * 4];
            float* iuv = &g.intensityUv[(size_t(y) * kExrWidth + size_t(x)) * 4];
            nc[0] = p.normal[0], nc[1] = p.normal[1], nc[2] = p.normal[2], nc[3] = p.coverage;
            iuv[0] = p.intensity, iuv[1] = p.uv[0], iuv[2] = p.uv[1], iuv[3] = 0;
        }
    g.hasIntensity = true;
    return g;
}

void writeTestExr(const std::filesystem::path& path, const std::vector<TestPart>& parts) {
    const bool multiPart = parts.size() > 1;
    std::vector<Imf::Header> headers;
    for (const TestPart& part : parts)
        headers.push_back(headerOf(part, multiPart));
    if (!multiPart) {
        std::vector<Samples> storage;
        Imf::FrameBuffer frameBuffer = frameBufferOf(parts[0], headers[0].dataWindow(), storage);
        if (parts[0].tiled) {
            Imf::TiledOutputFile out(path.c_str(), headers[0]);
            out.setFrameBuffer(frameBuffer);
            writeTiles(out);
        } else {
            Imf::OutputFile out(path.c_str(), headers[0]);
            out.setFrameBuffer(frameBuffer);
            out.writePixels(headers[0].dataWindow().max.y - headers[0].dataWindow().min.y + 1);
        }
        return;
    }
    Imf::MultiPartOutputFile file(path.c_str(), headers.data(), int(headers.size()));
    for (size_t i = 0; i < parts.size(); ++i) {
        std::vector<Samples> storage;
        Imf::FrameBuffer frameBuffer = frameBufferOf(parts[i], headers[i].dataWindow(), storage);
        if (parts[i].tiled) {
            Imf::TiledOutputPart out(file, int(i));
            out.setFrameBuffer(frameBuffer);
            writeTiles(out);
        } else {
            Imf::OutputPart out(file, int(i));
            out.setFrameBuffer(frameBuffer);
            out.writePixels(headers[i].dataWindow().max.y - headers[i].dataWindow().min.y + 1);
        }
    }
}

TestChannel normalChannel(const std::string& name, int c, Imf::PixelType type) {
    return {name, type, [c](const ScenePixel& p) { return p.normal[c]; }};
}
TestChannel uvChannel(const std::string& name, int c, Imf::PixelType type) {
    return {name, type, [c](const ScenePixel& p) { return p.uv[c]; }};
}
TestChannel beautyChannel(const std::string& name, int c, Imf::PixelType type) {
    return {name, type, [c](const ScenePixel& p) { return c == 3 ? p.coverage : p.beauty[c]; }};
}
TestChannel albedoChannel(const std::string& name, int c, Imf::PixelType type) {
    return {name, type, [c](const ScenePixel& p) { return p.albedo[c]; }};
}
TestChannel depthChannel(const std::string& name, Imf::PixelType type) {
    return {name, type, [](const ScenePixel& p) { return p.depth; }};
}
TestChannel coverageChannel(const std::string& name, Imf::PixelType type) {
    return {name, type, [](const ScenePixel& p) { return p.coverage; }};
}
TestChannel intensityChannel(const std::string& name, Imf::PixelType type) {
    return {name, type, [](const ScenePixel& p) { return p.intensity; }};
}

std::vector<TestChannel> blenderLayerChannels(const std::string& layer, const std::string& diffuseColorPass) {
    // Blender stores colour passes as half when "Float (Half)" is chosen and data passes always as float.
    // Film not transparent (the default): Combined shows the world (0.05 grey) with alpha 1 everywhere,
    // Normal is 0 and Depth 1e10 where no surface was hit (render_result.cc fills depth with 10e10).
    const float world = float(half(0.05f));
    std::vector<TestChannel> channels;
    const char* rgba[] = {"R", "G", "B", "A"};
    for (int c = 0; c < 4; ++c)
        channels.push_back({layer + ".Combined." + rgba[c], Imf::HALF, [c, world](const ScenePixel& p) {
                                if (c == 3) return 1.0f;
                                return p.coverage > 0 ? p.beauty[c] : world;
                            }});
    channels.push_back({layer + ".Depth.Z", Imf::FLOAT,
                        [](const ScenePixel& p) { return p.coverage > 0 ? p.depth : 1e10f; }});
    const char* xyz[] = {"X", "Y", "Z"};
    for (int c = 0; c < 3; ++c)
        channels.push_back(normalChannel(layer + ".Normal." + xyz[c], c));
    channels.push_back(uvChannel(layer + ".UV.U", 0));
    channels.push_back(uvChannel(layer + ".UV.V", 1));
    channels.push_back(coverageChannel(layer + ".UV.A", Imf::FLOAT));
    if (!diffuseColorPass.empty())
        for (int c = 0; c < 3; ++c)
            channels.push_back(albedoChannel(layer + "." + diffuseColorPass + "." + rgba[c], c));
    return channels;
}

TestPart blenderPart(const std::vector<std::string>& layers, bool composite,
                     const std::string& diffuseColorPass) {
    TestPart part;
    if (composite) {
        const char* rgba[] = {"R", "G", "B", "A"};
        for (int c = 0; c < 4; ++c)
            part.channels.push_back(beautyChannel(std::string("Composite.Combined.") + rgba[c], c));
    }
    for (const std::string& layer : layers)
        for (TestChannel& channel : blenderLayerChannels(layer, diffuseColorPass))
            part.channels.push_back(channel);
    part.attributes = [](Imf::Header& header) {
        // IMB_exr_begin_write marks multilayer files so; the stamp fields are Blender's default metadata.
        header.insert("BlenderMultiChannel", Imf::StringAttribute("Blender V2.55.1 and newer"));
        header.insert("Date", Imf::StringAttribute("2024/05/01 10:20:30"));
        header.insert("Time", Imf::StringAttribute("00:00:00:01"));
        header.insert("Frame", Imf::StringAttribute("001"));
        header.insert("Camera", Imf::StringAttribute("Camera"));
        header.insert("Scene", Imf::StringAttribute("Scene"));
        header.insert("RenderTime", Imf::StringAttribute("00:01.23"));
    };
    return part;
}

render::HostGBuffer emptyGBuffer(uint32_t width, uint32_t height) {
    render::HostGBuffer g;
    g.width = width;
    g.height = height;
    g.normalCoverage.assign(size_t(width) * height * 4, 0.0f);
    g.intensityUv.assign(size_t(width) * height * 4, 0.0f);
    return g;
}

void writeObjectsExr(const std::filesystem::path& path, const std::string& manifest) {
    enum Object { Ball, Wall, Floor };
    const auto objectAt = [](const ScenePixel& p) {
        return p.coverage > 0.5f ? Ball : p.y < kExrHeight / 2 ? Wall : Floor;
    };
    std::vector<TestChannel> channels;
    const char* n[] = {"N.X", "N.Y", "N.Z"};
    for (int c = 0; c < 3; ++c)
        channels.push_back({n[c], Imf::FLOAT, [c, objectAt](const ScenePixel& p) {
                                return objectAt(p) == Ball ? p.normal[c] : c == 2 ? 1.0f : 0.0f;
                            }});
    channels.push_back({"A", Imf::HALF, [](const ScenePixel&) { return 1.0f; }});
    channels.push_back({"intensity", Imf::HALF, [objectAt](const ScenePixel& p) {
                            const Object o = objectAt(p);
                            return o == Ball ? p.intensity : o == Wall ? 0.3f : 0.4f;
                        }});
    channels.push_back({"uv.U", Imf::FLOAT, [](const ScenePixel& p) { return float(p.x) / kExrWidth; }});
    channels.push_back({"uv.V", Imf::FLOAT, [](const ScenePixel& p) { return float(p.y) / kExrHeight; }});
    channels.push_back({"crypto_object00.r", Imf::FLOAT, [objectAt](const ScenePixel& p) {
                            const uint32_t hashes[] = {kBallHash, kWallHash, kFloorHash};
                            return std::bit_cast<float>(hashes[objectAt(p)]);
                        }});
    TestPart part{"", channels};
    part.attributes = [manifest](Imf::Header& h) {
        h.insert("cryptomatte/0123456/name", Imf::StringAttribute("crypto_object"));
        h.insert("cryptomatte/0123456/hash", Imf::StringAttribute("MurmurHash3_32"));
        h.insert("cryptomatte/0123456/manifest", Imf::StringAttribute(manifest));
    };
    writeTestExr(path, {part});
}

void makeDataWindowEmpty(const std::filesystem::path& path) {
    std::string bytes = readFile(path);
    const std::string key("dataWindow\0box2i\0", 17);
    size_t at = bytes.find(key);
    if (at == std::string::npos) throw std::runtime_error("no dataWindow attribute in " + path.string());
    char* box = bytes.data() + at + key.size() + 4; // skip the attribute size
    int32_t minX;
    std::memcpy(&minX, box, 4);
    int32_t maxX = minX - 1;
    std::memcpy(box + 8, &maxX, 4);
    writeFile(path, bytes);
}

std::vector<float> readRgba(const std::filesystem::path& path) {
    io::ExrFile file(path, 1);
    std::vector<float> rgba(size_t(file.width()) * size_t(file.height()) * 4);
    std::vector<io::ChannelTarget> targets;
    const char* names[] = {"R", "G", "B", "A"};
    for (int c = 0; c < 4; ++c)
        for (const io::ExrChannel& channel : file.channels())
            if (channel.name == names[c])
                targets.push_back({&channel, io::SampleType::Float, reinterpret_cast<char*>(rgba.data() + c),
                                   4 * sizeof(float), 4 * sizeof(float) * size_t(file.width()), 0});
    if (targets.size() != 4)
        throw std::runtime_error(path.string() + ": expected the channels R, G, B and A");
    file.read(targets);
    return rgba;
}

void rewriteExr(const std::filesystem::path& from, const std::filesystem::path& to,
                const std::function<bool(const std::string& channel)>& keep,
                const std::function<void(Imf::Header&)>& editHeader) {
    Imf::InputFile in(from.string().c_str());
    const Imath::Box2i window = in.header().dataWindow();
    const size_t width = size_t(window.max.x - window.min.x + 1),
                 height = size_t(window.max.y - window.min.y + 1);
    Imf::Header header = in.header();
    if (editHeader) editHeader(header);
    Imf::ChannelList kept;
    std::vector<std::string> names;
    for (auto it = in.header().channels().begin(); it != in.header().channels().end(); ++it)
        if (!keep || keep(it.name())) {
            kept.insert(it.name(), Imf::Channel(Imf::FLOAT));
            names.push_back(it.name());
        }
    header.channels() = kept;
    std::vector<std::vector<float>> planes(names.size(), std::vector<float>(width * height));
    Imf::FrameBuffer buffer;
    for (size_t c = 0; c < names.size(); ++c) {
        char* base =
            reinterpret_cast<char*>(planes[c].data()) -
            (ptrdiff_t(window.min.x) + ptrdiff_t(window.min.y) * ptrdiff_t(width)) * ptrdiff_t(sizeof(float));
        buffer.insert(names[c], Imf::Slice(Imf::FLOAT, base, sizeof(float), sizeof(float) * width));
    }
    in.setFrameBuffer(buffer);
    in.readPixels(window.min.y, window.max.y);
    Imf::OutputFile out(to.string().c_str(), header);
    out.setFrameBuffer(buffer);
    out.writePixels(int(height));
}

} // namespace charcoal::testing
