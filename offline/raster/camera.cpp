#include "offline/raster/camera.h"

#include "charcoal/error.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>

namespace charcoal::raster {
namespace {

// Fraction of the half field of view the fitted sphere fills: about 5% margin on the tighter axis.
constexpr double fitFill = 1.0 / 1.05;
// Near and far planes sit this fraction outside the sphere so rounding never clips its surface.
constexpr double depthSlack = 0.02;

std::string show(double value) {
    std::ostringstream out;
    out << value;
    return out.str();
}

bool finite(glm::vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

void validate(glm::vec3 center, float radius, const CameraSettings& settings, float aspect) {
    if (!finite(center)) throw Error("camera: the model's bounding-sphere centre is not finite");
    if (!std::isfinite(radius) || !(radius > 0))
        throw Error("camera: bounding radius " + show(radius) + " is invalid, expected a finite value > 0");
    if (!std::isfinite(aspect) || !(aspect > 0))
        throw Error("camera: aspect ratio " + show(aspect) + " is invalid, expected width / height > 0");
    if (!std::isfinite(settings.yawDegrees))
        throw Error("camera: yaw " + show(settings.yawDegrees) + " degrees is not finite");
    if (!std::isfinite(settings.pitchDegrees))
        throw Error("camera: pitch " + show(settings.pitchDegrees) + " degrees is not finite");
    if (!std::isfinite(settings.rollDegrees))
        throw Error("camera: roll " + show(settings.rollDegrees) + " degrees is not finite");
    for (auto [name, degrees] :
         {std::pair{"yaw", settings.yawDegrees}, std::pair{"pitch", settings.pitchDegrees},
          std::pair{"roll", settings.rollDegrees}})
        if (std::abs(degrees) > kMaxCameraAngleDegrees)
            throw Error(std::string("camera: ") + name + " " + show(degrees) +
                        " degrees is out of range, expected " + "at most " + show(kMaxCameraAngleDegrees) +
                        " in magnitude");
    if (!(settings.fovYDegrees > 1 && settings.fovYDegrees < 170))
        throw Error("camera: vertical field of view " + show(settings.fovYDegrees) +
                    " degrees is out of range, expected between 1 and 170 exclusive");
    if (settings.distance != 0 && !(settings.distance > 1 && std::isfinite(settings.distance)))
        throw Error(
            "camera: distance " + show(settings.distance) +
            " bounding radii puts the camera inside the model's bounding sphere or nowhere, expected 0 "
            "(fit) or a finite value > 1");
}

} // namespace

float fitDistance(float fovYDegrees, float aspect) {
    const double halfY = glm::radians(double(fovYDegrees)) * 0.5;
    const double halfX = std::atan(double(aspect) * std::tan(halfY));
    // Seen from distance d (in radii), the sphere subtends a cone of half-angle asin(1 / d); pick d so the
    // cone's tangent is fitFill of the tighter half field of view's tangent.
    const double sphereHalfAngle = std::atan(std::tan(std::min(halfX, halfY)) * fitFill);
    return static_cast<float>(1.0 / std::sin(sphereHalfAngle));
}

Camera frameCamera(glm::vec3 center, float radius, const CameraSettings& settings, float aspect) {
    validate(center, radius, settings, aspect);
    const double distance =
        (settings.distance == 0 ? fitDistance(settings.fovYDegrees, aspect) : settings.distance) *
        double(radius);

    const float yaw = glm::radians(settings.yawDegrees);
    const float pitch = glm::radians(settings.pitchDegrees);
    const glm::vec3 outward(std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                            std::cos(pitch) * std::cos(yaw));
    // d(outward)/d(pitch): perpendicular to the view direction at every pitch, so lookAt never degenerates.
    const glm::vec3 up(-std::sin(pitch) * std::sin(yaw), std::cos(pitch), -std::sin(pitch) * std::cos(yaw));

    Camera camera;
    camera.position = center + outward * static_cast<float>(distance);
    camera.view = glm::lookAtRH(camera.position, center, up);
    // Turning the camera anticlockwise about its view axis (-z in view space) turns the picture clockwise.
    if (settings.rollDegrees != 0)
        camera.view = glm::rotate(glm::mat4(1.0f), glm::radians(-settings.rollDegrees), glm::vec3(0, 0, 1)) *
                      camera.view;
    // Computed in double: for a camera just outside the sphere, distance - radius is a small difference.
    const float nearPlane = static_cast<float>((distance - radius) * (1 - depthSlack));
    const float farPlane = static_cast<float>((distance + radius) * (1 + depthSlack));
    camera.projection =
        glm::perspectiveRH_ZO(glm::radians(settings.fovYDegrees), aspect, nearPlane, farPlane);
    camera.projection[1][1] *= -1; // Vulkan's viewport has y down; keep world +Y up on screen
    return camera;
}

} // namespace charcoal::raster
