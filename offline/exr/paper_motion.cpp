#include "offline/exr/paper_motion.h"

#include "charcoal/error.h"
#include "offline/exr/surface_position.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace charcoal::exr {
namespace {

std::string describe(Vec3 p) {
    char text[96];
    std::snprintf(text, sizeof text, "%g,%g,%g", double(p.x), double(p.y), double(p.z));
    return text;
}

} // namespace

PaperMotion paperMotionFromCamera(const io::ExrFile& file, int part, Vec3 anchor) {
    const std::string name = "'" + file.path().string().append("'");
    const auto worldToNdc = headerMatrix(file, part, "worldToNDC");
    if (!worldToNdc)
        throw Error(name + ": --dynamic-paper follows the camera, and the file has no worldToNDC attribute "
                           "(OpenEXR's standard camera matrix; Blender 3.4 writes none, our own "
                           "'charcoal gbuffer' and most renderers do)");
    // OpenEXR's row vectors: n = (x, y, z, 1) * M, the NDC (n.x, n.y) / n.w, (0, 0) the display window's
    // top-left corner and (1, 1) its bottom-right.
    const std::array<float, 16>& m = *worldToNdc;
    const double a[3] = {anchor.x, anchor.y, anchor.z};
    double n[4];
    for (int c = 0; c < 4; ++c)
        n[c] = a[0] * m[size_t(c)] + a[1] * m[size_t(4 + c)] + a[2] * m[size_t(8 + c)] + m[size_t(12 + c)];
    // The projective w grows with the distance in front of the camera: zero or less is on or behind it,
    // where the point has no place on the picture.
    if (!(n[3] > 1e-12))
        throw Error(name + ": the paper's anchor " + describe(anchor) +
                    " is behind the camera in this frame; give --paper-anchor a world point in front of "
                    "the camera in every frame of the shot (the point it looks at, say)");
    const double width = file.width(), height = file.height();
    PaperMotion motion;
    const double x = n[0] / n[3] * width - 0.5 * width, y = n[1] / n[3] * height - 0.5 * height;
    if (!(std::abs(x) <= kMaxPaperOffset && std::abs(y) <= kMaxPaperOffset))
        throw Error(name + ": the paper's anchor " + describe(anchor) + " lands " + std::to_string(x) + "," +
                    std::to_string(y) + " pixels from the centre, beyond the " +
                    std::to_string(int(kMaxPaperOffset)) +
                    " the page can slide; give --paper-anchor a point nearer the middle of the view");
    motion.offset = {float(x), float(y)};

    // The projection's derivative at the anchor, pixels per world unit along each world axis k:
    // d(n.x / n.w) / d a_k = (M[k][0] n.w - n.x M[k][3]) / n.w^2, and the same for y, restricted to steps
    // parallel to the image plane (those that keep n.w, the depth: w's gradient is the view axis), so a
    // pan, which keeps the anchor's depth, keeps the zoom wherever the anchor is on the picture. Its two
    // singular values are then the scales across the view; an orthographic camera (w constant) has no
    // depth direction to remove.
    double jx[3], jy[3], g[3], gg = 0;
    for (int k = 0; k < 3; ++k) {
        const double mx = m[size_t(4 * k)], my = m[size_t(4 * k + 1)], mw = m[size_t(4 * k + 3)];
        jx[k] = width * (mx * n[3] - n[0] * mw) / (n[3] * n[3]);
        jy[k] = height * (my * n[3] - n[1] * mw) / (n[3] * n[3]);
        g[k] = mw;
        gg += mw * mw;
    }
    if (gg > 0) {
        const double gx = (jx[0] * g[0] + jx[1] * g[1] + jx[2] * g[2]) / gg;
        const double gy = (jy[0] * g[0] + jy[1] * g[1] + jy[2] * g[2]) / gg;
        for (int k = 0; k < 3; ++k)
            jx[k] -= gx * g[k], jy[k] -= gy * g[k];
    }
    const double xx = jx[0] * jx[0] + jx[1] * jx[1] + jx[2] * jx[2];
    const double yy = jy[0] * jy[0] + jy[1] * jy[1] + jy[2] * jy[2];
    const double xy = jx[0] * jy[0] + jx[1] * jy[1] + jx[2] * jy[2];
    const double zoom = std::sqrt(std::sqrt(std::max(xx * yy - xy * xy, 0.0))) / height;
    if (!(zoom >= 1.0 / kMaxPaperZoom && zoom <= kMaxPaperZoom))
        throw Error(name + ": the camera shows the paper's anchor " + describe(anchor) + " at " +
                    std::to_string(zoom * height) +
                    " pixels per world unit, beyond the magnifications the page can follow (2^-20..2^20 of "
                    "the image height per unit); give --paper-anchor a point at the figure's distance");
    motion.zoom = float(zoom);
    return motion;
}

} // namespace charcoal::exr
