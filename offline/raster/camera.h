// offline/raster/camera.h — the orbit camera that frames a model's bounding sphere for the raster pass.
//
// The camera orbits the sphere's centre and looks at it. Yaw turns it about world +Y, starting on +Z
// (yaw 0 looks down -Z) and moving towards +X for positive yaw; pitch raises it above the horizontal plane
// (positive pitch looks down at the model); roll then turns it about its view axis. Any pitch works, including +-90: the up vector is the orbit's own
// tangent, so world +Y stays up on screen for |pitch| < 90.
//
// Projection for Vulkan: right-handed view space, depth in [0, 1] (glm::perspectiveRH_ZO), and Y flipped so
// world +Y is up on screen with Vulkan's y-down viewport. Near and far hug the bounding sphere (2% slack), so
// the model never clips and depth precision is spent on the model only.
#pragma once

#include <glm/glm.hpp>

namespace charcoal::raster {

// The largest |yaw|, |pitch| or |roll| accepted, in degrees: past it a float's spacing exceeds a hundredth
// of a degree, so the angle asked for is no longer the angle drawn.
inline constexpr float kMaxCameraAngleDegrees = 1e5f;

struct CameraSettings {
    float yawDegrees = 30;
    float pitchDegrees = 15;
    // Distance from the centre in bounding radii: must exceed 1 (camera outside the sphere). 0 fits the whole
    // sphere in both axes with about 5% margin, for any aspect.
    float distance = 0;
    float fovYDegrees = 30; // vertical field of view, in (1, 170)
    // The camera turned about its view axis, degrees: positive turns the picture clockwise (a Dutch angle).
    float rollDegrees = 0;
};

struct Camera {
    glm::mat4 view;
    glm::mat4 projection; // clip = projection * view * world; Vulkan conventions as above
    glm::vec3 position;   // world space, for view-dependent shading
};

// Throws charcoal::Error naming the offending value when the settings or the sphere are out of range.
// `aspect` is the framebuffer's width / height.
Camera frameCamera(glm::vec3 center, float radius, const CameraSettings& settings, float aspect);

// The distance, in bounding radii, at which "fit" (distance 0) places the camera.
float fitDistance(float fovYDegrees, float aspect);

} // namespace charcoal::raster
