// charcoal_bench_coherence: does the grain hold still? For each grain model, side by side in one run, on a
// UV-mapped quad seen face on, a floor seen at a grazing angle and the Stanford bunny:
//   * the % of figure pixels (eroded 3 px from the silhouette) that change by more than 32/255 when the
//     camera yaws by 0.05 degrees (sub-pixel motion), and when the light turns so that the tone of the
//     flat surfaces moves by 1/255;
//   * the grain's dominant wavelength in pixels on the evenly lit quad at a distance and at five times it
//     (the spectral centroid of the high-passed interior), and their ratio;
//   * the page under a dolly and a roll: how far the bare paper around the bunny is from moving with the
//     scene when the camera comes 2 % nearer or rolls 2 degrees, fixed to the screen and with dynamic
//     paper (FrameInfo::paperMotion).
// docs/grain.md explains the figures; the goals are <= 3 % on the floor, <= 2 % under the tone change and
// a near/far ratio within 0.8-1.25 for the coherent grain.
#include "charcoal/error.h"
#include "offline/device/headless_device.h"
#include "offline/imagediff/drawing_metrics.h"
#include "offline/imagediff/grain_metrics.h"
#include "offline/render/figure_views.h"
#include "offline/render/offline_renderer.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace charcoal;

namespace {

const char* const kUsage =
    "usage: charcoal_bench_coherence [--size N] [--data DIR]\n"
    "\n"
    "Renders the coherence scenes with both grain models and prints how many figure pixels change under a\n"
    "0.05 degree camera yaw and under a light change of 1/255 in tone, and the grain's wavelength near and\n"
    "five times as far, and how far the bare page is from moving with the scene under a 2 % dolly and a 2\n"
    "degree roll, fixed to the screen and with dynamic paper. --size: the square frames' side (default\n"
    "512); --data: the folder holding quad.obj and floor.obj (default: the source tree's "
    "tests/data/meshes).\n";

constexpr float kPi = 3.14159265f;
constexpr float kTargetTone = 0.35f; // the flat surfaces' enhanced tone: well inside the grain's range

struct Scene {
    std::string name;
    std::string mesh;
    raster::CameraSettings camera;
    glm::vec3 normal; // of the flat surface the light is set against; zero: the default light (the bunny)
};

using render::figureMask;

// The tone as the article's formula sets it (the intensity keyed as lit: white 1, black 0, a linear
// curve), so the flat scenes' light gives them their target tone under every model.
Params asLit(Params p) {
    p.key = KeyMode::Manual;
    p.whitePoint = 1.0f;
    p.blackPoint = 0.0f;
    p.keyGamma = 1.0f;
    return p;
}
using render::grayOf;

imagediff::Mask both(const imagediff::Mask& a, const imagediff::Mask& b) {
    imagediff::Mask out(a.size());
    for (size_t i = 0; i < a.size(); ++i)
        out[i] = a[i] && b[i];
    return out;
}

// The angle from the surface normal that lights a flat surface to the target enhanced tone, and the turn
// of the light that moves that tone by 1/255 (from E = ((ambient + cos angle) * oversaturation)^alpha).
void lightAngles(const Params& p, float& angle, float& turn) {
    const float intensity = std::pow(kTargetTone, 1.0f / p.alpha);
    const float lambert = intensity / p.oversaturation - p.ambient;
    angle = std::acos(lambert);
    const float dToneDLambert = p.alpha * p.oversaturation * std::pow(intensity, p.alpha - 1.0f);
    turn = (1.0f / 255.0f) / dToneDLambert / std::sin(angle);
}

// A light at `angle` from `normal`, tilted towards +X (or +Z for a normal along X).
Vec3 lightAt(glm::vec3 normal, float angle) {
    glm::vec3 side = std::abs(normal.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 0, 1);
    side = glm::normalize(side - normal * glm::dot(side, normal));
    glm::vec3 l = normal * std::cos(angle) + side * std::sin(angle);
    return {l.x, l.y, l.z};
}

struct Coherence {
    double yawChanged = 0, toneChanged = 0;
    double motionPixels = 0; // the yaw's screen motion of the surface: 90th percentile over the figure
};

// How far the surface moved on screen at each figure pixel: the change of its UV over the UV's change per
// pixel (from the neighbours in x and y), the 90th percentile.
double motionPixels(const render::HostGBuffer& a, const render::HostGBuffer& b, const imagediff::Mask& mask) {
    std::vector<double> moves;
    const uint32_t w = a.width;
    auto uv = [](const render::HostGBuffer& g, size_t i) {
        return glm::vec2(g.intensityUv[i * 4 + 1], g.intensityUv[i * 4 + 2]);
    };
    for (uint32_t y = 1; y + 1 < a.height; ++y)
        for (uint32_t x = 1; x + 1 < w; ++x) {
            const size_t i = size_t(y) * w + x;
            if (!mask[i]) continue;
            const glm::vec2 dx = uv(a, i + 1) - uv(a, i), dy = uv(a, i + w) - uv(a, i),
                            d = uv(b, i) - uv(a, i);
            const float det = dx.x * dy.y - dx.y * dy.x;
            if (std::abs(det) < 1e-20f) continue;
            // d = px * dx + py * dy, solved for the pixel offset (px, py)
            const float px = (d.x * dy.y - d.y * dy.x) / det, py = (dx.x * d.y - dx.y * d.x) / det;
            moves.push_back(std::hypot(px, py));
        }
    if (moves.empty()) return 0;
    std::nth_element(moves.begin(), moves.begin() + ptrdiff_t(moves.size() * 9 / 10), moves.end());
    return moves[moves.size() * 9 / 10];
}

Coherence measure(render::OfflineRenderer& renderer, const Scene& scene, Params params, VkExtent2D extent) {
    params = asLit(params);
    float angle = 0, turn = 0;
    lightAngles(params, angle, turn);
    // A flat surface gets the light that gives it the target tone; a model keeps the default light, and
    // both then turn it by the angle that moves the flat surfaces' tone by 1/255.
    const bool flat = glm::length(scene.normal) > 0;
    const glm::vec3 axis =
        flat ? scene.normal : glm::normalize(glm::vec3(params.light.x, params.light.y, params.light.z));
    const float from = flat ? angle : 0.0f;
    params.light = lightAt(axis, from);
    render::RenderedImage base = renderer.renderMesh(extent, scene.camera, params);
    render::HostGBuffer baseBuffer = renderer.readGBuffer();
    imagediff::Mask baseMask = figureMask(baseBuffer);

    raster::CameraSettings yawed = scene.camera;
    yawed.yawDegrees += 0.05f;
    render::RenderedImage moved = renderer.renderMesh(extent, yawed, params);
    render::HostGBuffer movedBuffer = renderer.readGBuffer();
    imagediff::Mask movedMask = figureMask(movedBuffer);

    Params relit = params;
    relit.light =
        lightAt(axis, flat ? from - turn : turn); // a flat surface's light nearer its normal: lighter
    render::RenderedImage lit = renderer.renderMesh(extent, scene.camera, relit);

    Coherence c;
    c.yawChanged = imagediff::changedFraction(grayOf(base), grayOf(moved), both(baseMask, movedMask), 32);
    c.toneChanged = imagediff::changedFraction(grayOf(base), grayOf(lit), baseMask, 32);
    c.motionPixels = motionPixels(baseBuffer, movedBuffer, both(baseMask, movedMask));
    return c;
}

double wavelength(render::OfflineRenderer& renderer, const Scene& quad, Params params, float distance,
                  VkExtent2D extent) {
    params = asLit(params);
    float angle = 0, turn = 0;
    lightAngles(params, angle, turn);
    params.light = lightAt(quad.normal, angle);
    params.paperRelief = 0; // the grain alone: the paper is a texture of the screen, not of the surface
    raster::CameraSettings camera = quad.camera;
    camera.distance = distance;
    render::RenderedImage image = renderer.renderMesh(extent, camera, params);
    return imagediff::grainWavelength(grayOf(image), figureMask(renderer.readGBuffer()), 128);
}

// The bare page around the bunny from camera `first` to camera `second`: the second frame against the
// first turned by `roll` (clockwise on the screen) and magnified by `magnification` about the picture's
// centre, as the camera change turns and magnifies the orbit's centre, over the pixels that are paper in
// both (background eroded 3 px). A page that moves with the scene matches (mean near 0); one fixed to
// the screen does not turn or grow, and its texture lands elsewhere.
struct PageMismatch {
    double mean = 0;    // |difference|, 8-bit codes
    double changed = 0; // fraction differing by more than 8 codes
};

PageMismatch pageMismatch(render::OfflineRenderer& renderer, VkExtent2D extent, bool dynamic,
                          const raster::CameraSettings& first, const raster::CameraSettings& second,
                          double magnification, double roll) {
    Params params;
    params.paperEmboss = 1.0f; // the page's lit relief: the default flat page shows nothing of its motion
    auto background = [&](const render::HostGBuffer& g) {
        imagediff::Mask mask(size_t(g.width) * g.height);
        for (size_t i = 0; i < mask.size(); ++i)
            mask[i] = g.normalCoverage[i * 4 + 3] <= 0.0f;
        return imagediff::erode(mask, g.width, g.height, 3);
    };
    const imagediff::GrayImage a = grayOf(renderer.renderMesh(extent, first, params, nullptr, dynamic));
    const imagediff::Mask paperA = background(renderer.readGBuffer());
    const imagediff::GrayImage b = grayOf(renderer.renderMesh(extent, second, params, nullptr, dynamic));
    const imagediff::Mask paperB = background(renderer.readGBuffer());
    const double cx = extent.width / 2.0, cy = extent.height / 2.0;
    const double c = std::cos(roll), s = std::sin(roll);
    PageMismatch m;
    size_t count = 0;
    for (uint32_t y = 0; y < extent.height; ++y)
        for (uint32_t x = 0; x < extent.width; ++x) {
            // Where this pixel's point of the page was in the first frame (turned back, shrunk back),
            // bilinear between pixel centres.
            const double dx = (x + 0.5 - cx) / magnification, dy = (y + 0.5 - cy) / magnification;
            const double fx = cx + c * dx + s * dy - 0.5, fy = cy - s * dx + c * dy - 0.5;
            const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
            if (x0 < 0 || y0 < 0 || x0 + 1 >= int(extent.width) || y0 + 1 >= int(extent.height)) continue;
            const size_t at = size_t(y) * extent.width + x, from = size_t(y0) * extent.width + size_t(x0);
            if (!paperB[at] || !paperA[from] || !paperA[from + 1] || !paperA[from + extent.width] ||
                !paperA[from + extent.width + 1])
                continue;
            const double tx = fx - x0, ty = fy - y0;
            const auto v = [&](size_t i) { return double(a.values[i]); };
            const double was = (1 - ty) * ((1 - tx) * v(from) + tx * v(from + 1)) +
                               ty * ((1 - tx) * v(from + extent.width) + tx * v(from + extent.width + 1));
            const double d = std::abs(double(b.values[at]) - was);
            m.mean += d;
            m.changed += d > 8 ? 1 : 0;
            ++count;
        }
    if (count) m.mean /= double(count), m.changed /= double(count);
    return m;
}

// A dolly 2 % nearer: the orbit's centre is magnified by the distances' ratio.
PageMismatch dollyMismatch(render::OfflineRenderer& renderer, VkExtent2D extent, bool dynamic) {
    raster::CameraSettings first{30, 15, 3.0f, 30}, second = first;
    second.distance = 2.94f;
    return pageMismatch(renderer, extent, dynamic, first, second, double(first.distance) / second.distance,
                        0.0);
}

// A roll of 2 degrees: the picture turns about its centre, where the orbit's centre is.
PageMismatch rollMismatch(render::OfflineRenderer& renderer, VkExtent2D extent, bool dynamic) {
    raster::CameraSettings first{30, 15, 3.0f, 30}, second = first;
    second.rollDegrees = 2.0f;
    return pageMismatch(renderer, extent, dynamic, first, second, 1.0, double(kPi) / 90.0);
}

const char* modelName(GrainModel model) {
    return model == GrainModel::Classic ? "classic" : "coherent";
}

// Does the texture follow the surface or stick to the screen? The quad face on, then turned `degrees` about
// its vertical axis: each pixel of the second frame predicted from the first by following the surface
// (the first frame's pixel with the same UV, found by Newton's method on its UV field and read bilinearly,
// both frames blurred by a pixel)
// and by the picture staying put (the same pixel). The mean |residual| of each, over the pixels both
// frames cover (eroded 3 px), and their ratio: 1 for a texture that stays on the screen, near 0 for one
// that moves with the surface.
struct Following {
    double surface = 0, screen = 0;
};

Following surfaceFollowing(render::OfflineRenderer& renderer, const Scene& quad, const Params& params,
                           VkExtent2D extent, float degrees) {
    // Both frames blurred by a Gaussian of a pixel, so the bilinear reading of the first frame at a point
    // between pixels is not itself an error on strokes a few pixels wide: the prediction's error is then the
    // texture's motion, not the resampling's.
    auto blurred = [&](const render::RenderedImage& image) {
        imagediff::GrayImage g = grayOf(image);
        std::vector<float> v(g.values.begin(), g.values.end());
        v = imagediff::gaussianBlur(v, g.width, g.height, 1.0f);
        for (size_t i = 0; i < v.size(); ++i)
            g.values[i] = uint8_t(std::lround(std::clamp(v[i], 0.0f, 255.0f)));
        return g;
    };
    const imagediff::GrayImage a = blurred(renderer.renderMesh(extent, quad.camera, params));
    const render::HostGBuffer ga = renderer.readGBuffer();
    raster::CameraSettings turned = quad.camera;
    turned.yawDegrees += degrees;
    const imagediff::GrayImage b = blurred(renderer.renderMesh(extent, turned, params));
    const render::HostGBuffer gb = renderer.readGBuffer();
    const imagediff::Mask ma = figureMask(ga), mb = figureMask(gb);
    const uint32_t w = extent.width, h = extent.height;
    auto uvAt = [&](const render::HostGBuffer& g, int x, int y) {
        const size_t i = size_t(y) * w + size_t(x);
        return glm::vec2(g.intensityUv[i * 4 + 1], g.intensityUv[i * 4 + 2]);
    };
    Following f;
    size_t count = 0;
    for (uint32_t y = 2; y + 2 < h; ++y)
        for (uint32_t x = 2; x + 2 < w; ++x) {
            const size_t i = size_t(y) * w + x;
            if (!mb[i] || !ma[i]) continue;
            const glm::vec2 target = uvAt(gb, int(x), int(y));
            glm::vec2 q{float(x), float(y)};
            bool found = true;
            for (int step = 0; step < 6 && found; ++step) {
                const int qx = int(std::floor(q.x)), qy = int(std::floor(q.y));
                if (qx < 1 || qy < 1 || qx + 2 >= int(w) || qy + 2 >= int(h) ||
                    !ma[size_t(qy) * w + size_t(qx)]) {
                    found = false;
                    break;
                }
                const glm::vec2 here = uvAt(ga, qx, qy);
                const glm::vec2 dx = uvAt(ga, qx + 1, qy) - here, dy = uvAt(ga, qx, qy + 1) - here;
                const float det = dx.x * dy.y - dx.y * dy.x;
                if (std::abs(det) < 1e-20f) {
                    found = false;
                    break;
                }
                const glm::vec2 d = target - here;
                q = glm::vec2(float(qx), float(qy)) +
                    glm::vec2((d.x * dy.y - d.y * dy.x) / det, (dx.x * d.y - dx.y * d.x) / det);
            }
            const int qx = int(std::floor(q.x)), qy = int(std::floor(q.y));
            if (!found || qx < 0 || qy < 0 || qx + 1 >= int(w) || qy + 1 >= int(h)) continue;
            const size_t at = size_t(qy) * w + size_t(qx);
            if (!ma[at] || !ma[at + 1] || !ma[at + w] || !ma[at + w + 1]) continue;
            const float tx = q.x - float(qx), ty = q.y - float(qy);
            const auto v = [&](size_t j) { return double(a.values[j]); };
            const double followed = (1 - ty) * ((1 - tx) * v(at) + tx * v(at + 1)) +
                                    ty * ((1 - tx) * v(at + w) + tx * v(at + w + 1));
            f.surface += std::abs(double(b.values[i]) - followed);
            f.screen += std::abs(double(b.values[i]) - v(i));
            ++count;
        }
    if (count) f.surface /= double(count), f.screen /= double(count);
    return f;
}

// Do the lines flicker more than the rest of the drawing under a sub-pixel camera motion? The bunny under
// the 0.05 degree yaw: the lines alone (their debug view), % of the pixels either frame inks changing by
// more than 32/255; the drawing, % of the figure's pixels (eroded 3 px) changing so.
struct Flicker {
    double lines = 0, drawing = 0;
    double interiorLines = 0; // the lines 3 px or more inside the silhouette: creases, occlusions
    double grainThere = 0;    // the drawing without its lines, over the lines' pixels
};

Flicker lineFlicker(render::OfflineRenderer& renderer, const Scene& bunny, Params params, VkExtent2D extent) {
    raster::CameraSettings yawed = bunny.camera;
    yawed.yawDegrees += 0.05f;
    Flicker f;
    const imagediff::GrayImage a = grayOf(renderer.renderMesh(extent, bunny.camera, params));
    const imagediff::Mask figure = figureMask(renderer.readGBuffer());
    const imagediff::GrayImage b = grayOf(renderer.renderMesh(extent, yawed, params));
    f.drawing = imagediff::changedFraction(a, b, both(figure, figureMask(renderer.readGBuffer())), 32);
    params.debugView = DebugView::Lines;
    const imagediff::GrayImage la = grayOf(renderer.renderMesh(extent, bunny.camera, params));
    const imagediff::GrayImage lb = grayOf(renderer.renderMesh(extent, yawed, params));
    imagediff::Mask inked(la.values.size()), inside(la.values.size());
    const imagediff::Mask interior = imagediff::erode(figure, extent.width, extent.height, 3);
    for (size_t i = 0; i < inked.size(); ++i) {
        inked[i] = la.values[i] < 230 || lb.values[i] < 230;
        inside[i] = inked[i] && interior[i];
    }
    f.lines = imagediff::changedFraction(la, lb, inked, 32);
    f.interiorLines = imagediff::changedFraction(la, lb, inside, 32);
    // The drawing without its lines, over the same pixels: what the rest of the drawing does there.
    params.debugView = DebugView::None;
    params.lineWeight = 0;
    const imagediff::GrayImage ga = grayOf(renderer.renderMesh(extent, bunny.camera, params));
    const imagediff::GrayImage gb = grayOf(renderer.renderMesh(extent, yawed, params));
    f.grainThere = imagediff::changedFraction(ga, gb, inked, 32);
    return f;
}

} // namespace

int main(int argc, char** argv) {
    try {
        uint32_t size = 512;
        std::string data = CHARCOAL_TEST_MESHES;
        for (int i = 1; i < argc; ++i) {
            std::string arg = argv[i];
            if (arg == "-h" || arg == "--help") {
                std::fputs(kUsage, stdout);
                return 0;
            } else if (arg == "--size" && i + 1 < argc) {
                size = uint32_t(std::atoi(argv[++i]));
                if (size < 128 || size > 4096) throw Error("--size must be 128 to 4096");
            } else if (arg == "--data" && i + 1 < argc) {
                data = argv[++i];
            } else {
                throw Error("unknown argument '" + arg + "'\n" + kUsage);
            }
        }
        const VkExtent2D extent{size, size};
        const std::vector<Scene> scenes = {
            {"quad, face on, 1.6 radii", data + "/quad.obj", {0, 0, 1.6f, 30}, {0, 0, 1}},
            {"quad as a floor, pitch 75", data + "/quad.obj", {0, 75, 0, 30}, {0, 0, 1}},
            {"floor, 8 deg, near: 1.1 radii", data + "/floor.obj", {0, 8, 1.1f, 40}, {0, 1, 0}},
            {"bunny", "/usr/share/glmark2/models/bunny.obj", {30, 15, 0, 30}, glm::vec3(0)},
        };
        offline::HeadlessDevice device = offline::createHeadlessDevice({});
        std::printf("device: %s (%s %s), %ux%u frames\n", device.info.name.c_str(),
                    device.info.driverName.c_str(), device.info.driverInfo.c_str(), size, size);
        {
            render::OfflineRenderer renderer(device, {2 * size, 2 * size}, render::OutputEncoding::Srgb8);
            std::printf("\n%% of figure pixels (eroded 3 px) changing by more than 32/255:\n");
            std::printf("  %-30s %-9s %16s %13s %14s\n", "scene", "grain", "camera yaw 0.05", "its motion",
                        "tone +1/255");
            for (const Scene& scene : scenes) {
                renderer.setMesh(raster::loadMesh(scene.mesh));
                for (GrainModel model : {GrainModel::Classic, GrainModel::Coherent}) {
                    Params params;
                    params.grain = model;
                    Coherence c = measure(renderer, scene, params, extent);
                    std::printf("  %-30s %-9s %15.2f%% %10.2f px %13.2f%%\n", scene.name.c_str(),
                                modelName(model), 100 * c.yawChanged, c.motionPixels, 100 * c.toneChanged);
                }
            }
            std::printf("\nGrain wavelength on the evenly lit quad (px, %ux%u):\n", 2 * size, 2 * size);
            std::printf("  %-9s %12s %14s %12s\n", "grain", "1.6 radii", "8 radii (5x)", "near / far");
            renderer.setMesh(raster::loadMesh(scenes[0].mesh));
            for (GrainModel model : {GrainModel::Classic, GrainModel::Coherent}) {
                Params params;
                params.grain = model;
                const VkExtent2D large{2 * size, 2 * size};
                double near = wavelength(renderer, scenes[0], params, 1.6f, large);
                double far = wavelength(renderer, scenes[0], params, 8.0f, large);
                std::printf("  %-9s %12.2f %14.2f %12.2f\n", modelName(model), near, far,
                            far > 0 ? near / far : 0.0);
            }
            std::printf(
                "\nFollowing the surface: the quad turned 6 degrees, each pixel predicted by following the "
                "surface or by the picture staying put (mean |residual|, 8-bit codes):\n");
            std::printf("  %-9s %18s %16s %10s\n", "grain", "follow the surface", "stay put", "ratio");
            renderer.setMesh(raster::loadMesh(scenes[0].mesh));
            for (GrainModel model : {GrainModel::Classic, GrainModel::Coherent}) {
                Params params;
                params.grain = model;
                const Following f = surfaceFollowing(renderer, scenes[0], asLit(params), extent, 6.0f);
                std::printf("  %-9s %18.2f %16.2f %10.2f\n", modelName(model), f.surface, f.screen,
                            f.screen > 0 ? f.surface / f.screen : 0.0);
                if (model == GrainModel::Coherent) {
                    params.tooth = 0;
                    const Following g = surfaceFollowing(renderer, scenes[0], asLit(params), extent, 6.0f);
                    std::printf("  %-9s %18.2f %16.2f %10.2f   (--tooth 0: no part of the page's)\n",
                                modelName(model), g.surface, g.screen,
                                g.screen > 0 ? g.surface / g.screen : 0.0);
                }
            }
            std::printf(
                "\nThe lines under the 0.05 degree yaw on the bunny: %% of the inked pixels changing by "
                "more than 32/255, beside the drawing's figure:\n");
            for (uint32_t samples : {1u, 4u}) { // every Vulkan device offers both
                // The G-buffer's samples per pixel: the lines follow its coverage and depth, which one sample
                // quantizes to whole pixels; `charcoal render` takes 4.
                render::OfflineRenderer sampled(device, extent, render::OutputEncoding::Srgb8, samples);
                sampled.setMesh(raster::loadMesh(scenes[3].mesh));
                const Flicker f = lineFlicker(sampled, scenes[3], Params{}, extent);
                std::printf("  %2u sample(s) a pixel: ", samples);
                std::printf("lines %5.2f%% (inside the silhouette %5.2f%%), the drawing without lines on the "
                            "lines' pixels %5.2f%%, the drawing's figure %5.2f%%\n",
                            100 * f.lines, 100 * f.interiorLines, 100 * f.grainThere, 100 * f.drawing);
            }
            std::printf("\nThe bare page around the bunny under a dolly 2 %% nearer and a roll of 2 degrees, "
                        "against the first frame magnified or turned as the scene is:\n");
            std::printf("  %-34s %22s %24s\n", "page", "mean |difference|", "pixels changing > 8/255");
            renderer.setMesh(raster::loadMesh(scenes[3].mesh));
            for (bool roll : {false, true})
                for (bool dynamic : {false, true}) {
                    const PageMismatch m = roll ? rollMismatch(renderer, extent, dynamic)
                                                : dollyMismatch(renderer, extent, dynamic);
                    const std::string name = std::string(roll ? "roll: " : "dolly: ") +
                                             (dynamic ? "dynamic (--dynamic-paper)" : "fixed to the screen");
                    std::printf("  %-34s %18.2f/255 %23.2f%%\n", name.c_str(), m.mean, 100 * m.changed);
                }
        }
        offline::destroyHeadlessDevice(device);
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "charcoal_bench_coherence: error: %s\n", e.what());
        return 1;
    }
}
