#include "offline/exr/gbuffer_from_exr.h"

#include "charcoal/error.h"
#include "offline/exr/charcoal_profile.h"
#include "offline/exr/cryptomatte.h"
#include "offline/exr/surface_position.h"

#include <ImfStandardAttributes.h>
#include <ImfVecAttribute.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace charcoal::exr {
namespace {

std::string windowText(const Imath::Box2i& box) {
    // Appended, not concatenated: GCC 12 warns falsely (-Wrestrict) on "(" + std::to_string(...).
    std::string text = "(";
    text += std::to_string(box.min.x);
    text += ", ";
    text += std::to_string(box.min.y);
    text += ")-(";
    text += std::to_string(box.max.x);
    text += ", ";
    text += std::to_string(box.max.y);
    text += ")";
    return text;
}

// The windows, when no part's data window meets the display window (a render's crop region set outside its
// frame, a header written wrong): the frame holds no pixel of the picture. Empty otherwise.
std::string dataOutsideDisplay(const io::ExrFile& file) {
    const Imath::Box2i display = file.header(0).displayWindow();
    std::string windows;
    for (int part = 0; part < file.partCount(); ++part) {
        const Imath::Box2i data = file.header(part).dataWindow();
        if (data.max.x >= display.min.x && data.min.x <= display.max.x && data.max.y >= display.min.y &&
            data.min.y <= display.max.y)
            return {};
        windows += windows.empty() ? "data window " : ", ";
        windows += windowText(data);
    }
    windows += ", display window ";
    windows += windowText(display);
    return windows;
}

// Depth at or beyond this is "no surface": Blender initialises its depth pass to 10e10, and Cycles writes
// exactly 1e10 where no sample hit (tests/data/blender/cycles_multilayer.exr).
constexpr float kBackgroundDepth = 1e10f;

struct Scratch {
    std::vector<float> beauty; // RGB
    std::vector<float> albedo; // RGB
    std::vector<float> depth;
    std::vector<float> ids;
};

bool finite3(const float* v) {
    return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

Matrix44 cameraMatrix(const io::ExrFile& file, int part, const Interpretation& how) {
    if (how.worldToCamera) return *how.worldToCamera;
    if (how.camera && how.camera->worldToCamera) return *how.camera->worldToCamera;
    const Imf::Header& header = file.header(part);
    if (!Imf::hasWorldToCamera(header))
        throw Error(
            "input '" + file.path().string() +
            "': --normal-space camera needs the camera: the file has no worldToCamera attribute, give "
            "its 16 values with --camera M00,M01,...,M33 or the shot's camera with --camera-track FILE");
    const Imath::M44f& m = Imf::worldToCamera(header);
    Matrix44 out;
    for (int row = 0; row < 4; ++row)
        for (int column = 0; column < 4; ++column)
            out[size_t(row * 4 + column)] = m[row][column];
    return out;
}

// Adds targets that scatter a role's components into interleaved floats.
void addTargets(std::vector<io::ChannelTarget>& targets, const std::vector<const io::ExrChannel*>& channels,
                float* base, size_t components, size_t width, double fill) {
    for (size_t i = 0; i < channels.size(); ++i)
        targets.push_back({channels[i], io::SampleType::Float, reinterpret_cast<char*>(base + i),
                           components * sizeof(float), components * sizeof(float) * width, fill});
}

// Whether the UV read into `g` is one value wherever the coverage (or, without it, the depth) says a surface
// is: a UV pass that maps nothing.
bool uvIsConstant(const render::HostGBuffer& g, const float* depthCoverage, size_t pixels) {
    bool first = true;
    float u0 = 0, v0 = 0;
    for (size_t p = 0; p < pixels; ++p) {
        const float* iuv = &g.intensityUv[p * 4];
        const bool covered = depthCoverage ? std::isfinite(depthCoverage[p]) && depthCoverage[p] > 0 &&
                                                 depthCoverage[p] < kBackgroundDepth
                                           : g.normalCoverage[p * 4 + 3] > 0.0f;
        if (!covered) continue;
        if (first) {
            u0 = iuv[1], v0 = iuv[2], first = false;
        } else if (iuv[1] != u0 || iuv[2] != v0) {
            return false;
        }
    }
    return true;
}

} // namespace

const char* intensitySourceName(IntensitySource source) {
    switch (source) {
    case IntensitySource::Auto:
        return "auto";
    case IntensitySource::Channel:
        return "channel";
    case IntensitySource::Beauty:
        return "beauty";
    case IntensitySource::Lighting:
        return "lighting";
    case IntensitySource::Lambert:
        return "lambert";
    }
    return "?";
}

IntensitySource parseIntensitySource(const std::string& name) {
    for (IntensitySource s : {IntensitySource::Auto, IntensitySource::Channel, IntensitySource::Beauty,
                              IntensitySource::Lighting, IntensitySource::Lambert})
        if (name == intensitySourceName(s)) return s;
    throw Error("--intensity '" + name + "': expected auto, channel, beauty, lighting or lambert");
}

NormalSpace parseNormalSpace(const std::string& name) {
    if (name == "world") return NormalSpace::World;
    if (name == "camera") return NormalSpace::View;
    throw Error("--normal-space '" + name + "': expected world or camera");
}

IntensitySource resolveIntensity(const ChannelMapping& mapping, IntensitySource requested) {
    if (requested != IntensitySource::Auto) return requested;
    if (mapping.has(Role::Intensity)) return IntensitySource::Channel;
    if (mapping.has(Role::Beauty)) return IntensitySource::Beauty;
    return IntensitySource::Lambert;
}

std::vector<Role> requiredRoles(const ChannelMapping& mapping, const Interpretation& how) {
    std::vector<Role> roles;
    // The grain's anchor: the UV, else a position, else depth to reconstruct one (surface_position.h).
    if (!mapping.has(Role::Uv) && !mapping.has(Role::Position) && !mapping.has(Role::Depth))
        roles.push_back(Role::Uv);
    // Coverage comes from alpha, else from depth: ask for alpha only when neither is there.
    if (!mapping.has(Role::Depth)) roles.push_back(Role::Coverage);
    switch (resolveIntensity(mapping, how.intensity)) {
    case IntensitySource::Channel:
        roles.push_back(Role::Intensity);
        break;
    case IntensitySource::Beauty:
        roles.push_back(Role::Beauty);
        break;
    case IntensitySource::Lighting:
        roles.insert(roles.end(), {Role::Beauty, Role::Albedo});
        break;
    default:
        roles.push_back(Role::Normal);
        break;
    }
    return roles;
}

std::optional<Vec3> fileLight(const io::ExrFile& file) {
    const auto* light = file.header(0).findTypedAttribute<Imf::V3fAttribute>(kLightAttribute);
    if (!light) return std::nullopt;
    return Vec3{light->value().x, light->value().y, light->value().z};
}

// The choice with object names (not numbers or hashes) turned into their hashes through the ID pass's
// Cryptomatte manifest; a name the manifest lacks is kept, matches nothing, and is reported unmatched.
GroundChoice resolveObjectNames(const io::ExrFile& file, const io::ExrChannel& ids, GroundChoice choice) {
    std::map<std::string, std::string> manifest;
    bool read = false;
    for (auto* names : {&choice.groundIds, &choice.subjectIds})
        for (std::string& id : *names) {
            if (!isObjectName(id)) continue;
            if (!read) manifest = cryptomatteManifest(file, ids), read = true;
            if (auto it = manifest.find(id); it != manifest.end()) id = hashName(it->second);
        }
    return choice;
}

DecodedExr decodeGBuffer(const io::ExrFile& file, const ChannelMapping& mapping, const Interpretation& how,
                         io::BufferPool* pool) {
    std::vector<Role> required = requiredRoles(mapping, how);
    requireRoles(file, mapping, required, "roles the charcoal pass needs");
    DecodedExr out;
    out.dataOutsideDisplay = dataOutsideDisplay(file);
    out.intensity = resolveIntensity(mapping, how.intensity);
    const int anchorPart = mapping.primaryPart();
    const CameraMatrices camera = how.camera ? *how.camera : headerCamera(file, anchorPart);
    out.anchor = resolveAnchor(mapping, camera);
    out.light = how.light ? *how.light : fileLight(file).value_or(Params{}.light);
    const size_t width = size_t(file.width()), height = size_t(file.height()), pixels = width * height;
    io::BufferPool local(0);
    io::BufferPool& buffers = pool ? *pool : local;
    render::HostGBuffer& g = out.gbuffer;
    g.width = uint32_t(width);
    g.height = uint32_t(height);
    // Recycled buffers hold the previous frame: every sample is written below, by the read or the loop.
    g.normalCoverage = buffers.take(pixels * 4);
    g.intensityUv = buffers.take(pixels * 4);
    // Lambert is the pass's own (from the normals and the light), as an engine's G-buffer without lighting.
    g.hasIntensity = out.intensity != IntensitySource::Lambert;

    const bool useBeauty =
        out.intensity == IntensitySource::Beauty || out.intensity == IntensitySource::Lighting;
    const bool useAlbedo = out.intensity == IntensitySource::Lighting;
    bool depthAnchor = out.anchor == AnchorSource::DepthAndCamera || out.anchor == AnchorSource::DepthAndFov;
    const bool coverageFromDepth = !mapping.has(Role::Coverage);
    const bool useDepth = coverageFromDepth || depthAnchor || mapping.has(Role::Depth);
    const bool useIds = mapping.has(Role::ObjectId);
    g.hasViewDepth = mapping.has(Role::Depth);
    const bool useNormal = mapping.has(Role::Normal);
    bool useUv = mapping.has(Role::Uv);
    bool usePosition = out.anchor == AnchorSource::Position;
    if (usePosition) g.position = buffers.take(pixels * 4);
    Scratch scratch;
    std::vector<io::ChannelTarget> targets;
    addTargets(targets, mapping[Role::Normal], g.normalCoverage.data(), 4, width, 0);
    addTargets(targets, mapping[Role::Coverage], g.normalCoverage.data() + 3, 4, width, 0);
    addTargets(targets, mapping[Role::Uv], g.intensityUv.data() + 1, 4, width, 0);
    if (usePosition) addTargets(targets, mapping[Role::Position], g.position.data(), 4, width, 0);
    if (out.intensity == IntensitySource::Channel)
        addTargets(targets, mapping[Role::Intensity], g.intensityUv.data(), 4, width, 0);
    if (useBeauty) {
        scratch.beauty = buffers.take(pixels * 3);
        addTargets(targets, mapping[Role::Beauty], scratch.beauty.data(), 3, width, 0);
    }
    if (useAlbedo) {
        scratch.albedo = buffers.take(pixels * 3);
        addTargets(targets, mapping[Role::Albedo], scratch.albedo.data(), 3, width, 0);
    }
    if (useDepth) {
        scratch.depth = buffers.take(pixels);
        addTargets(targets, mapping[Role::Depth], scratch.depth.data(), 1, width,
                   std::numeric_limits<float>::infinity());
    }
    if (useIds) {
        scratch.ids = buffers.take(pixels);
        addTargets(targets, mapping[Role::ObjectId], scratch.ids.data(), 1, width, 0);
    }
    file.read(targets);
    // A UV pass of one value over the whole surface (Blender writes zeros for a mesh without a UV map)
    // anchors nothing: the grain and marks would stand still on the screen. The position, or the depth,
    // anchors them instead.
    if (out.anchor == AnchorSource::Uv && (mapping.has(Role::Position) || mapping.has(Role::Depth)) &&
        uvIsConstant(g, coverageFromDepth ? scratch.depth.data() : nullptr, pixels)) {
        out.emptyUv = true;
        useUv = false;
        if (mapping.has(Role::Position)) {
            out.anchor = AnchorSource::Position;
            usePosition = true;
            g.position = buffers.take(pixels * 4);
            std::vector<io::ChannelTarget> positions;
            addTargets(positions, mapping[Role::Position], g.position.data(), 4, width, 0);
            file.read(positions);
        } else {
            out.anchor = camera.worldToCamera && camera.worldToNdc ? AnchorSource::DepthAndCamera
                                                                   : AnchorSource::DepthAndFov;
            depthAnchor = true;
        }
    }
    // The luminance is a luminance only in the space its coefficients are for: the config's reference.
    BeautyColour colour;
    if (useBeauty) {
        colour =
            resolveBeautyColour(file.header(mapping[Role::Beauty].front()->part), file.path(), how.colour);
        colour.toReference(scratch.beauty.data(), pixels);
        if (useAlbedo) colour.toReference(scratch.albedo.data(), pixels);
    }

    // Camera-space normals stay as they are: the pass lights them with the light turned into camera space.
    // OpenEXR's row-vector worldToCamera, read row by row, is the column-major matrix of the column-vector
    // map the pass takes (charcoal::GBufferInput::worldToView).
    if (how.normalSpace == NormalSpace::View && useNormal) {
        g.normalSpace = NormalSpace::View;
        g.worldToView = cameraMatrix(file, mapping[Role::Normal].front()->part, how);
    }
    for (size_t p = 0; p < pixels; ++p) {
        float* nc = &g.normalCoverage[p * 4];
        float* iuv = &g.intensityUv[p * 4];
        if (!useNormal) nc[0] = nc[1] = nc[2] = 0;
        if (!useUv) iuv[1] = iuv[2] = 0;
        iuv[3] = 0;
        float* position = usePosition ? &g.position[p * 4] : nullptr;
        if (position) position[3] = 0;
        if (out.intensity != IntensitySource::Channel) iuv[0] = 0;
        bool finite = finite3(nc) && std::isfinite(nc[3]) && std::isfinite(iuv[0]) && std::isfinite(iuv[1]) &&
                      std::isfinite(iuv[2]);
        if (position) finite = finite && finite3(position);
        if (useDepth) {
            const float depth = scratch.depth[p];
            finite = finite && !std::isnan(depth);
            const bool surface = std::isfinite(depth) && depth > 0 && depth < kBackgroundDepth;
            if (coverageFromDepth) nc[3] = surface ? 1.0f : 0.0f;
            if (g.hasViewDepth) iuv[3] = surface ? depth : 0.0f;
        }
        const float* beauty = useBeauty ? &scratch.beauty[p * 3] : nullptr;
        const float* albedo = useAlbedo ? &scratch.albedo[p * 3] : nullptr;
        if (beauty) finite = finite && finite3(beauty);
        if (albedo) finite = finite && finite3(albedo);
        if (!finite) ++out.nonFinitePixels;
        if (!finite || (useNormal && nc[0] == 0 && nc[1] == 0 && nc[2] == 0)) {
            std::fill(nc, nc + 4, 0.0f);
            std::fill(iuv, iuv + 4, 0.0f);
            if (position) std::fill(position, position + 4, 0.0f);
            if (useDepth) scratch.depth[p] = 0; // no position is reconstructed for it either
            continue;
        }
        switch (out.intensity) {
        case IntensitySource::Channel:
            break;
        case IntensitySource::Beauty: {
            float y = colour.luminance(beauty);
            if (mapping.has(Role::Coverage) && nc[3] > 0) y /= nc[3];
            iuv[0] = std::max(y, 0.0f);
            break;
        }
        case IntensitySource::Lighting: {
            float a = colour.luminance(albedo);
            iuv[0] = std::max(colour.luminance(beauty) / (a > 1e-6f ? a : 1.0f), 0.0f);
            break;
        }
        default: // Lambert: the pass's
            break;
        }
    }
    if (useIds) {
        std::vector<uint8_t> covered(pixels);
        for (size_t p = 0; p < pixels; ++p)
            covered[p] = g.normalCoverage[p * 4 + 3] > 0.0f;
        FigureGround fg = figureGround(scratch.ids, covered, g.width, g.height,
                                       resolveObjectNames(file, *mapping[Role::ObjectId].front(), how.ground),
                                       g.normalCoverage);
        g.objects = buffers.take(pixels * 4);
        for (size_t p = 0; p < pixels; ++p) {
            float* o = &g.objects[p * 4];
            o[0] = fg.ids[p];
            o[1] = fg.ground[p];
            o[2] = o[3] = 0.0f;
        }
        out.objects = fg.objects;
        out.groundObjects = fg.groundObjects;
        out.hasObjectIds = true;
        out.unmatchedIds = std::move(fg.unmatched);
    }
    if (depthAnchor)
        g.position = positionsFromDepth(
            scratch.depth, int(width), int(height),
            out.anchor == AnchorSource::DepthAndCamera ? camera : CameraMatrices{}, how.fovDegrees);
    buffers.give(std::move(scratch.beauty));
    buffers.give(std::move(scratch.albedo));
    buffers.give(std::move(scratch.depth));
    buffers.give(std::move(scratch.ids));
    return out;
}

} // namespace charcoal::exr
