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

Vec2 paperOffsetFromCamera(const io::ExrFile& file, int part, Vec3 anchor) {
    const std::string name = "'" + file.path().string() + "'";
    const auto worldToNdc = headerMatrix(file, part, "worldToNDC");
    if (!worldToNdc)
        throw Error(name + ": --dynamic-paper follows the camera, and the file has no worldToNDC attribute "
                           "(OpenEXR's standard camera matrix; Blender 3.4 writes none, our own "
                           "'charcoal gbuffer' and most renderers do)");
    // OpenEXR's row vectors: (x, y, z, 1) * M, then divided by w; NDC (0, 0) is the display window's
    // top-left corner and (1, 1) its bottom-right.
    const std::array<float, 16>& m = *worldToNdc;
    double ndc[4];
    for (int c = 0; c < 4; ++c)
        ndc[c] = double(anchor.x) * m[size_t(c)] + double(anchor.y) * m[size_t(4 + c)] +
                 double(anchor.z) * m[size_t(8 + c)] + m[size_t(12 + c)];
    // The projective w grows with the distance in front of the camera: zero or less is on or behind it,
    // where the point has no place on the picture.
    if (!(ndc[3] > 1e-12))
        throw Error(name + ": the paper's anchor " + describe(anchor) +
                    " is behind the camera in this frame; give --paper-anchor a world point in front of "
                    "the camera in every frame of the shot (the point it looks at, say)");
    const double width = file.width(), height = file.height();
    const double x = ndc[0] / ndc[3] * width - 0.5 * width;
    const double y = ndc[1] / ndc[3] * height - 0.5 * height;
    if (!(std::abs(x) <= kMaxPaperOffset && std::abs(y) <= kMaxPaperOffset))
        throw Error(name + ": the paper's anchor " + describe(anchor) + " lands " + std::to_string(x) + "," +
                    std::to_string(y) + " pixels from the centre, beyond the " +
                    std::to_string(int(kMaxPaperOffset)) +
                    " the page can slide; give --paper-anchor a point nearer the middle of the view");
    return {float(x), float(y)};
}

} // namespace charcoal::exr
