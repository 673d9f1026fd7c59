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

// OpenEXR's row vectors, p' = p * M, read row by row, are the column-major matrix of the same map on
// column vectors.
glm::dmat4 columnVectorMatrix(const Matrix44& m) {
    return glm::dmat4(glm::make_mat4(m.data()));
}

} // namespace

PaperMotion paperMotionFromCamera(const io::ExrFile& file, const CameraMatrices& camera,
                                  const PaperFollowSettings& follow) {
    const std::string name = "'" + file.path().string().append("'");
    const Vec3 anchor = follow.anchor;
    if (!camera.worldToNdc)
        throw Error(name + ": --dynamic-paper follows the camera, and the file has no worldToNDC attribute "
                           "(OpenEXR's standard camera matrix; our own 'charcoal gbuffer' and most renderers "
                           "write it, Blender 3.4 does not: give the shot's camera with --camera-track, "
                           "which the Blender add-on writes)");
    const glm::dmat4 m = columnVectorMatrix(*camera.worldToNdc);
    const int width = file.width(), height = file.height();
    const raster::PaperFollow followed = raster::followPaper(m, glm::dvec3(anchor.x, anchor.y, anchor.z),
                                                             VkExtent2D{uint32_t(width), uint32_t(height)});
    switch (followed.problem) {
    case raster::PaperFollowProblem::None: {
        PaperMotion motion = followed.motion;
        if (follow.up) {
            const Vec3 up = *follow.up;
            const std::optional<float> roll = raster::followRoll(m, glm::dvec3(up.x, up.y, up.z));
            if (!roll)
                throw Error(name + ": the camera looks along the paper's up " + describe(up) +
                            " in this frame, so it has no roll for the page to follow; give --paper-up a "
                            "direction across the view (a horizontal one for an overhead shot), or "
                            "--paper-up none to keep the page unturned");
            motion.roll = *roll;
        }
        return motion;
    }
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
                std::to_string(followed.pixelsPerUnit) +
                " pixels per world unit, beyond the magnifications the page can follow (2^-20..2^20 of the "
                "image height per unit); give --paper-anchor a point at the figure's distance");
}

} // namespace charcoal::exr
