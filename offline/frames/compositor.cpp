#include "offline/frames/compositor.h"

#include <cstdio>

#include "charcoal/error.h"
#include "offline/exr/charcoal_profile.h"
#include "offline/exr/paper_motion.h"
#include "offline/io/atomic_file.h"
#include "offline/io/file_names.h"
#include "offline/io/png.h"
#include "offline/io/quoted.h"

#include <ImfStringAttribute.h>

#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace charcoal::frames {
namespace {

constexpr const char* kDrawingChannels[] = {"R", "G", "B", "A"};

uint16_t linearToSrgb16(float linear) {
    float v = linear <= 0 ? 0 : linear >= 1 ? 1 : linear;
    float srgb = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
    return uint16_t(std::lround(srgb * 65535.0f));
}

// A value in 0..1 stored as it is, no curve, as a PNG sample of `maximum` (255, 65535): alpha, which is
// linear in PNG (the drawing's 1, the ink layer's coverage), or a display's code value.
uint16_t unorm(float value, float maximum) {
    float v = value <= 0 ? 0 : value >= 1 ? 1 : value;
    return uint16_t(std::lround(v * maximum));
}

// A PNG through a display/view: the drawing's linear values converted to the display's code values, which
// the PNG stores untagged (its sRGB chunk would claim an encoding only the config knows); alpha as ever.
template <typename Image> Image displayPng(render::RenderedImage& drawing, const exr::OutputColour& colour) {
    using Sample = typename decltype(Image::pixels)::value_type;
    constexpr float maximum = float(std::numeric_limits<Sample>::max());
    const size_t pixels = size_t(drawing.width) * drawing.height;
    // Straight alpha: a PNG ink layer's colour is the ink's own, not multiplied by its coverage.
    colour.convert(drawing.rgbaLinear.data(), pixels, exr::OutputColour::Alpha::Straight);
    Image png{drawing.width, drawing.height, std::vector<Sample>(pixels * 4), false};
    for (size_t i = 0; i < pixels * 4; ++i)
        png.pixels[i] = Sample(unorm(drawing.rgbaLinear[i], maximum));
    return png;
}

// Every channel of the input, under a name unique in the output: the drawing's R G B A keep theirs.
std::vector<PassthroughPlane> readPassthrough(const io::ExrFile& file) {
    std::map<std::string, int> uses;
    for (const io::ExrChannel& channel : file.channels())
        ++uses[channel.name];
    std::set<std::string> taken(std::begin(kDrawingChannels), std::end(kDrawingChannels));
    std::vector<PassthroughPlane> planes;
    std::vector<io::ChannelTarget> targets;
    const size_t pixels = size_t(file.width()) * size_t(file.height());
    planes.reserve(file.channels().size());
    for (const io::ExrChannel& channel : file.channels()) {
        std::string name = channel.name;
        if (uses[name] > 1)
            name = (file.partName(channel.part).empty() ? "part" + std::to_string(channel.part)
                                                        : file.partName(channel.part)) +
                   "." + name;
        while (taken.count(name))
            name = "source." + name;
        taken.insert(name);
        const size_t bytes = io::sampleBytes(channel.type);
        planes.push_back({name, channel.type, std::vector<char>(pixels * bytes)});
        targets.push_back(
            {&channel, channel.type, planes.back().samples.data(), bytes, bytes * size_t(file.width()), 0});
    }
    file.read(targets);
    return planes;
}

std::string describe(const exr::ChannelMapping& mapping, exr::IntensitySource intensity,
                     exr::AnchorSource anchor) {
    std::string text = mapping.profile->name + " profile";
    if (!mapping.layer.empty()) text += ", view layer '" + mapping.layer + "'";
    text += ", intensity from " + std::string(exr::intensitySourceName(intensity));
    if (anchor != exr::AnchorSource::Uv) text += ", grain on " + std::string(exr::anchorSourceName(anchor));
    return text;
}

} // namespace

OutputFormat outputFormat(const std::filesystem::path& output, int bitDepth, io::SampleType exrType) {
    const std::string extension = io::lowercaseExtension(output);
    if (extension == ".png") {
        if (bitDepth != 8 && bitDepth != 16)
            throw Error("--bit-depth " + std::to_string(bitDepth) + ": PNG outputs are 8 or 16 bits");
        return bitDepth == 8 ? OutputFormat::Png8 : OutputFormat::Png16;
    }
    if (extension == ".exr")
        return exrType == io::SampleType::Float ? OutputFormat::ExrFloat : OutputFormat::ExrHalf;
    throw Error(
        "output '" + output.string() + "' has " +
        (extension.empty() ? std::string("no extension") : "the unknown extension '" + extension + "'") +
        ": expected .png (sRGB) or .exr (linear)");
}

bool isExr(OutputFormat format) {
    return format == OutputFormat::ExrHalf || format == OutputFormat::ExrFloat;
}

namespace {

// The frame's camera: the track's when there is one, else its file's attributes.
exr::CameraMatrices frameCamera(const io::ExrFile& file, const exr::ChannelMapping& mapping, int frame,
                                const CompositeSettings& settings) {
    return settings.cameraTrack ? settings.cameraTrack->at(frame)
                                : exr::headerCamera(file, mapping.primaryPart());
}

} // namespace

namespace {

// checkInput's description, of a file already open and mapped, through its frame's camera.
std::string describeInput(const io::ExrFile& file, const exr::ChannelMapping& mapping,
                          const exr::CameraMatrices& camera, const std::filesystem::path& input,
                          const CompositeSettings& settings) {
    exr::requireRoles(file, mapping, exr::requiredRoles(mapping, settings.interpretation),
                      "roles the charcoal pass needs");
    const exr::IntensitySource intensity = exr::resolveIntensity(mapping, settings.interpretation.intensity);
    std::string text = describe(mapping, intensity, exr::resolveAnchor(mapping, camera));
    if (settings.cameraTrack) text += ", camera from the track";
    if (settings.paperFollow) {
        exr::paperMotionFromCamera(file, camera, *settings.paperFollow); // fails here, not later
        text += ", dynamic paper";
    }
    if (intensity == exr::IntensitySource::Beauty || intensity == exr::IntensitySource::Lighting) {
        const Imf::Header& header = file.header(mapping[exr::Role::Beauty].front()->part);
        // Resolved here too, so a bad config or colour space fails before the GPU starts.
        const exr::BeautyColour colour =
            exr::resolveBeautyColour(header, input, settings.interpretation.colour);
        if (!colour.description().empty()) text += ", " + colour.description();
    }
    return text;
}

// decodeFrame, of a file already open and mapped, through its frame's camera.
DecodedFrame decodeMapped(const io::ExrFile& file, const exr::ChannelMapping& mapping,
                          const exr::CameraMatrices& camera, const CompositeSettings& settings,
                          io::BufferPool* pool) {
    DecodedFrame frame;
    if (settings.paperFollow)
        frame.paperMotion = exr::paperMotionFromCamera(file, camera, *settings.paperFollow);
    exr::Interpretation how = settings.interpretation;
    how.camera = camera; // resolved once: decodeGBuffer need not read the header's again
    frame.gbuffer = exr::decodeGBuffer(file, mapping, how, pool);
    if (isExr(settings.format)) {
        frame.header = file.header(mapping.primaryPart());
        if (settings.passthrough) frame.passthrough = readPassthrough(file);
    }
    return frame;
}

} // namespace

std::string checkInput(const std::filesystem::path& input, int frame, const CompositeSettings& settings) {
    io::ExrFile file(input, settings.threads);
    const exr::ChannelMapping mapping = exr::mapChannels(file, settings.profile);
    return describeInput(file, mapping, frameCamera(file, mapping, frame, settings), input, settings);
}

void checkCamera(const std::filesystem::path& input, int frame, const CompositeSettings& settings) {
    if (settings.paperFollow)
        framePaperMotion(input, frame, settings, *settings.paperFollow);
    else if (settings.cameraTrack)
        settings.cameraTrack->at(frame);
}

PaperMotion framePaperMotion(const std::filesystem::path& input, int frame, const CompositeSettings& settings,
                             const exr::PaperFollowSettings& follow) {
    io::ExrFile file(input, settings.threads);
    return exr::paperMotionFromCamera(
        file, frameCamera(file, exr::mapChannels(file, settings.profile), frame, settings), follow);
}

std::string colourWarning(const std::filesystem::path& input, const CompositeSettings& settings) {
    io::ExrFile file(input, settings.threads);
    exr::ChannelMapping mapping = exr::mapChannels(file, settings.profile);
    const exr::IntensitySource intensity = exr::resolveIntensity(mapping, settings.interpretation.intensity);
    if (intensity != exr::IntensitySource::Beauty && intensity != exr::IntensitySource::Lighting) return {};
    return exr::colourWarning(file.header(mapping[exr::Role::Beauty].front()->part), input,
                              settings.interpretation.colour);
}

std::string declaredNormalSpace(const std::filesystem::path& input, const CompositeSettings& settings) {
    io::ExrFile file(input, settings.threads);
    exr::ChannelMapping mapping = exr::mapChannels(file, settings.profile);
    const int part =
        mapping[exr::Role::Normal].empty() ? mapping.primaryPart() : mapping[exr::Role::Normal].front()->part;
    const auto* attribute =
        file.header(part).findTypedAttribute<Imf::StringAttribute>(exr::kNormalSpaceAttribute);
    return attribute ? attribute->value() : std::string();
}

DecodedFrame decodeOpenFile(const io::ExrFile& file, int frameNumber, const CompositeSettings& settings,
                            std::string* description, io::BufferPool* pool) {
    const exr::ChannelMapping mapping = exr::mapChannels(file, settings.profile);
    const exr::CameraMatrices camera = frameCamera(file, mapping, frameNumber, settings);
    if (description) *description = describeInput(file, mapping, camera, file.path(), settings);
    return decodeMapped(file, mapping, camera, settings, pool);
}

std::vector<FrameWarning> frameWarnings(const std::filesystem::path& input, const exr::DecodedExr& frame,
                                        const CompositeSettings& settings) {
    const std::string file = io::quoted(input);
    std::vector<FrameWarning> out;
    if (frame.anchor == exr::AnchorSource::DepthAndFov) {
        char fov[32];
        std::snprintf(fov, sizeof fov, "%.1f", double(settings.interpretation.fovDegrees));
        out.push_back(
            {"anchor", file +
                           " has no UV or position pass and no camera matrices: the grain is "
                           "anchored on positions from its depth seen through an assumed " +
                           fov +
                           " degree lens (--fov; Blender's default camera), so it follows the "
                           "camera; --camera-track gives the real camera (for a Blender "
                           "render, tools/blender/write_camera_track.py writes it from the .blend)"});
    }
    if (!frame.dataOutsideDisplay.empty())
        out.push_back({"", file + " holds no pixel of its picture: its " + frame.dataOutsideDisplay +
                               " do not meet, so the frame is blank paper"});
    if (uint64_t bad = frame.nonFinitePixels)
        out.push_back({"", file + ": " + std::to_string(bad) +
                               " pixel(s) with NaN or infinite values in the channels used were made "
                               "background"});
    const exr::GroundChoice& ground = settings.interpretation.ground;
    if (ground.groundIds.empty() && ground.subjectIds.empty()) return out;
    if (!frame.hasObjectIds)
        out.push_back({"ids:", file +
                                   " has no object ID pass (IndexOB, IndexMA, CryptoObject00...; "
                                   "docs/gbuffer.md): --ground-ids and --subject-ids have nothing to name"});
    for (const std::string& id : frame.unmatchedIds)
        out.push_back({"ids:" + id, file + ": no object in the frame has the ID '" + id +
                                        "' given to --ground-ids or --subject-ids (an IndexOB number, a "
                                        "Cryptomatte hash, or a name in the file's Cryptomatte manifest)"});
    return out;
}

DecodedFrame decodeFrame(const std::filesystem::path& input, int frameNumber,
                         const CompositeSettings& settings, io::BufferPool* pool) {
    return decodeOpenFile(io::ExrFile(input, settings.threads), frameNumber, settings, nullptr, pool);
}

ViewedFrame decodeViewedFrame(const std::filesystem::path& input, int frameNumber,
                              const CompositeSettings& settings, const exr::PaperFollowSettings& follow) {
    io::ExrFile file(input, settings.threads);
    const exr::ChannelMapping mapping = exr::mapChannels(file, settings.profile);
    const exr::CameraMatrices camera = frameCamera(file, mapping, frameNumber, settings);
    ViewedFrame viewed;
    viewed.description = describeInput(file, mapping, camera, input, settings);
    viewed.decoded = decodeMapped(file, mapping, camera, settings, nullptr);
    try {
        viewed.followed = exr::paperMotionFromCamera(file, camera, follow);
    } catch (const Error& e) {
        viewed.cannotFollow = e.what();
    }
    return viewed;
}

render::OutputEncoding drawingEncoding(const CompositeSettings& settings) {
    return settings.format == OutputFormat::Png8 && !settings.outputColour.displayReferred()
               ? render::OutputEncoding::Srgb8
               : render::OutputEncoding::LinearHalf;
}

FrameRenderer::FrameRenderer(offline::HeadlessDevice& device, render::OutputEncoding encoding)
    : device_(device), encoding_(encoding) {
}

FrameRenderer::~FrameRenderer() = default;

RenderedFrame FrameRenderer::render(DecodedFrame& frame, const Params& params, io::BufferPool* pool) {
    const render::HostGBuffer& g = frame.gbuffer.gbuffer;
    const uint32_t limit = device_.device.limits.maxImageDimension2D;
    if (g.width > limit || g.height > limit)
        throw Error("frame of " + std::to_string(g.width) + "x" + std::to_string(g.height) +
                    " exceeds the device's limit of " + std::to_string(limit) + " pixels per side");
    if (!renderer_ || g.width > maxExtent_.width || g.height > maxExtent_.height) {
        renderer_.reset();
        maxExtent_ = {std::max(maxExtent_.width, g.width), std::max(maxExtent_.height, g.height)};
        renderer_ = std::make_unique<render::OfflineRenderer>(device_, maxExtent_, encoding_, 1, Params{},
                                                              render::GBufferSource::Host);
    }
    Params withLight = params;
    withLight.light = frame.gbuffer.light;
    RenderedFrame out;
    out.image = renderer_->renderGBuffer(g, withLight, frame.paperMotion);
    if (pool) {
        pool->give(std::move(frame.gbuffer.gbuffer.normalCoverage));
        pool->give(std::move(frame.gbuffer.gbuffer.intensityUv));
        pool->give(std::move(frame.gbuffer.gbuffer.position));
    }
    out.header = std::move(frame.header);
    out.passthrough = std::move(frame.passthrough);
    return out;
}

void encodeFrame(const std::filesystem::path& output, RenderedFrame& frame, const CompositeSettings& settings,
                 const std::function<void()>& beforeCommit) {
    render::RenderedImage& image = frame.image;
    const size_t pixels = size_t(image.width) * image.height;
    auto write = [&](const std::filesystem::path& temp) {
        if (!isExr(settings.format) && settings.outputColour.displayReferred()) {
            if (settings.format == OutputFormat::Png8)
                io::writePng(temp, displayPng<io::ImageRgba8>(image, settings.outputColour));
            else
                io::writePng16(temp, displayPng<io::ImageRgba16>(image, settings.outputColour));
            return;
        }
        switch (settings.format) {
        case OutputFormat::Png8:
            io::writePng(temp, {image.width, image.height, std::move(image.rgba8)});
            break;
        case OutputFormat::Png16: {
            io::ImageRgba16 png{image.width, image.height, std::vector<uint16_t>(pixels * 4)};
            for (size_t i = 0; i < pixels * 4; ++i)
                png.pixels[i] =
                    i % 4 == 3 ? unorm(image.rgbaLinear[i], 65535.0f) : linearToSrgb16(image.rgbaLinear[i]);
            io::writePng16(temp, png);
            break;
        }
        default: {
            // The input's own identity as a G-buffer does not describe a drawing.
            const std::string drop[] = {exr::kProfileAttribute, exr::kLightAttribute,
                                        exr::kNormalSpaceAttribute};
            Imf::Header header = io::outputHeader(int(image.width), int(image.height), settings.compression,
                                                  frame.header ? &*frame.header : nullptr, drop);
            header.insert(exr::kVersionAttribute, Imf::StringAttribute(versionString()));
            const exr::OutputColour& colour = settings.outputColour;
            // Premultiplied: an EXR ink layer's colour is multiplied by its alpha.
            colour.convert(image.rgbaLinear.data(), pixels, exr::OutputColour::Alpha::Premultiplied);
            // A display/view's colour space is named even when the view changes nothing (Raw): the values
            // are still that display's.
            if (colour.converts() || colour.displayReferred())
                header.insert("colorspace", Imf::StringAttribute(colour.name()));
            const io::SampleType type =
                settings.format == OutputFormat::ExrFloat ? io::SampleType::Float : io::SampleType::Half;
            std::vector<io::OutputChannel> channels;
            for (int c = 0; c < 4; ++c)
                channels.push_back({kDrawingChannels[c], type, io::SampleType::Float,
                                    reinterpret_cast<const char*>(image.rgbaLinear.data() + c),
                                    4 * sizeof(float), 4 * sizeof(float) * image.width});
            for (const PassthroughPlane& plane : frame.passthrough) {
                const size_t bytes = io::sampleBytes(plane.type);
                channels.push_back(
                    {plane.name, plane.type, plane.type, plane.samples.data(), bytes, bytes * image.width});
            }
            io::writeExr(temp, header, channels, settings.threads);
            break;
        }
        }
    };
    io::writeAtomically(output, [&](const std::filesystem::path& temp) {
        write(temp);
        if (beforeCommit) beforeCommit();
    });
}

} // namespace charcoal::frames
