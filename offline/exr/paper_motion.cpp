#include "offline/exr/paper_motion.h"

#include "charcoal/error.h"
#include "offline/exr/surface_position.h"
#include "offline/raster/paper_follow.h"

#include <glm/gtc/type_ptr.hpp>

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
    // OpenEXR's row vectors, p' = p * M, read row by row, are the column-major matrix of the same map on
    // column vectors.
    const glm::dmat4 m = glm::dmat4(glm::make_mat4(worldToNdc->data()));
    const int width = file.width(), height = file.height();
    const raster::PaperFollow follow = raster::followPaper(m, glm::dvec3(anchor.x, anchor.y, anchor.z),
                                                           VkExtent2D{uint32_t(width), uint32_t(height)});
    switch (follow.problem) {
    case raster::PaperFollowProblem::None:
        return follow.motion;
    case raster::PaperFollowProblem::BehindCamera:
        throw Error(name + ": the paper's anchor " + describe(anchor) +
                    " is behind the camera in this frame; give --paper-anchor a world point in front of "
                    "the camera in every frame of the shot (the point it looks at, say)");
    case raster::PaperFollowProblem::OffsetTooLarge:
        throw Error(name + ": the paper's anchor " + describe(anchor) + " lands more than " +
                    std::to_string(int(kMaxPaperOffset)) +
                    " pixels from the centre, beyond what the page can slide; give --paper-anchor a point "
                    "nearer the middle of the view");
    case raster::PaperFollowProblem::ZoomOutOfRange:
        break;
    }
    throw Error(name + ": the camera shows the paper's anchor " + describe(anchor) + " at " +
                std::to_string(follow.pixelsPerUnit) +
                " pixels per world unit, beyond the magnifications the page can follow (2^-20..2^20 of the "
                "image height per unit); give --paper-anchor a point at the figure's distance");
}

} // namespace charcoal::exr
