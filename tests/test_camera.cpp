#include "offline/raster/camera.h"

#include "charcoal/error.h"
#include "error_message.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace charcoal::raster {
namespace {

// Vulkan's clip-to-NDC step: x, y in [-1, 1] (y down), depth z in [0, 1].
glm::vec3 project(const Camera& camera, glm::vec3 point) {
    const glm::vec4 clip = camera.projection * camera.view * glm::vec4(point, 1.0f);
    EXPECT_GT(clip.w, 0.0f) << "point behind the camera";
    return glm::vec3(clip) / clip.w;
}

// Evenly spread points on the sphere (a Fibonacci lattice) plus its six extremes.
std::vector<glm::vec3> spherePoints(glm::vec3 center, float radius) {
    std::vector<glm::vec3> points;
    const int count = 600;
    for (int i = 0; i < count; ++i) {
        const float y = 1.0f - 2.0f * (float(i) + 0.5f) / float(count);
        const float ring = std::sqrt(1.0f - y * y);
        const float angle = float(i) * 2.39996323f;
        points.push_back(center + radius * glm::vec3(ring * std::cos(angle), y, ring * std::sin(angle)));
    }
    for (int axis = 0; axis < 3; ++axis)
        for (float sign : {-1.0f, 1.0f}) {
            glm::vec3 offset(0);
            offset[axis] = sign * radius;
            points.push_back(center + offset);
        }
    return points;
}

const glm::vec3 center(1.0f, -2.0f, 3.0f);
const float radius = 2.5f;

TEST(Camera, FittedSphereProjectsInsideNdcWithAMargin) {
    for (float yaw : {0.0f, 30.0f, -120.0f, 200.0f})
        for (float pitch : {-60.0f, 0.0f, 15.0f, 89.0f, 90.0f})
            for (float aspect : {0.5f, 1.0f, 16.0f / 9.0f, 3.0f})
                for (float fov : {10.0f, 30.0f, 90.0f}) {
                    const CameraSettings settings{yaw, pitch, 0, fov};
                    const Camera camera = frameCamera(center, radius, settings, aspect);
                    float extent = 0;
                    for (const glm::vec3& point : spherePoints(center, radius)) {
                        const glm::vec3 ndc = project(camera, point);
                        ASSERT_LE(std::abs(ndc.x), 1.0f)
                            << yaw << " " << pitch << " " << aspect << " " << fov;
                        ASSERT_LE(std::abs(ndc.y), 1.0f)
                            << yaw << " " << pitch << " " << aspect << " " << fov;
                        ASSERT_GT(ndc.z, 0.0f);
                        ASSERT_LT(ndc.z, 1.0f);
                        extent = std::max({extent, std::abs(ndc.x), std::abs(ndc.y)});
                    }
                    // About 5% margin on the tighter axis: neither cramped nor lost in the frame.
                    EXPECT_GT(extent, 0.92f);
                    EXPECT_LT(extent, 0.97f);
                }
}

TEST(Camera, ExplicitDistanceKeepsTheSphereBetweenNearAndFar) {
    for (float distance : {1.05f, 2.0f, 40.0f})
        for (float pitch : {-30.0f, 45.0f}) {
            const Camera camera = frameCamera(center, radius, {75, pitch, distance, 30}, 1.5f);
            EXPECT_NEAR(glm::distance(camera.position, center), distance * radius, 1e-4f * distance * radius);
            for (const glm::vec3& point : spherePoints(center, radius)) {
                const glm::vec4 clip = camera.projection * camera.view * glm::vec4(point, 1.0f);
                ASSERT_GT(clip.w, 0.0f);
                ASSERT_GT(clip.z / clip.w, 0.0f) << distance;
                ASSERT_LT(clip.z / clip.w, 1.0f) << distance;
            }
        }
}

TEST(Camera, WorldUpIsUpOnScreen) {
    for (float yaw : {0.0f, 90.0f, 215.0f})
        for (float pitch : {-80.0f, 0.0f, 15.0f, 80.0f}) {
            const Camera camera = frameCamera(center, radius, {yaw, pitch, 0, 30}, 1.0f);
            // Vulkan's framebuffer y grows downwards with NDC y, so up means a smaller NDC y.
            const float middle = project(camera, center).y;
            const float above = project(camera, center + glm::vec3(0, radius * 0.5f, 0)).y;
            EXPECT_LT(above, middle) << yaw << " " << pitch;
        }
}

TEST(Camera, YawTurnsAboutYFromPlusZAndPitchRaises) {
    const Camera front = frameCamera(center, radius, {0, 0, 4, 30}, 1.0f);
    EXPECT_NEAR(front.position.x, center.x, 1e-4f);
    EXPECT_NEAR(front.position.y, center.y, 1e-4f);
    EXPECT_NEAR(front.position.z, center.z + 4 * radius, 1e-4f);
    // Right-handed: seen from +Z, world +X is to the right of the screen.
    EXPECT_GT(project(front, center + glm::vec3(1, 0, 0)).x, 0.0f);

    const Camera turned = frameCamera(center, radius, {90, 0, 4, 30}, 1.0f);
    EXPECT_NEAR(turned.position.x, center.x + 4 * radius, 1e-4f);
    const Camera raised = frameCamera(center, radius, {0, 30, 4, 30}, 1.0f);
    EXPECT_GT(raised.position.y, center.y);
}

// A positive roll turns the picture clockwise (y down on the screen): what was right of the centre goes
// down, what was above goes right; the centre stays.
TEST(Camera, RollTurnsThePictureClockwise) {
    const Camera level = frameCamera(center, radius, {0, 0, 4, 30}, 1.0f);
    const Camera rolled = frameCamera(center, radius, {0, 0, 4, 30, 90}, 1.0f);
    const glm::vec3 right = center + glm::vec3(0.5f, 0, 0), up = center + glm::vec3(0, 0.5f, 0);
    EXPECT_NEAR(project(rolled, center).x, 0.0f, 1e-5f);
    EXPECT_NEAR(project(rolled, center).y, 0.0f, 1e-5f);
    EXPECT_NEAR(project(rolled, right).y, project(level, right).x, 1e-5f); // right -> down
    EXPECT_NEAR(project(rolled, right).x, 0.0f, 1e-5f);
    EXPECT_NEAR(project(rolled, up).x, -project(level, up).y, 1e-5f); // up (negative y) -> right
    EXPECT_GT(project(rolled, up).x, 0.0f);
    EXPECT_THROW(frameCamera(center, radius, {0, 0, 4, 30, NAN}, 1.0f), Error);
}

TEST(Camera, InvalidSettingsAreRefusedWithTheValue) {
    for (float distance : {0.5f, 1.0f, -3.0f}) {
        const std::string message = errorOf([&] {
            frameCamera(center, radius, {30, 15, distance, 30}, 1.0f);
        });
        std::ostringstream value;
        value << distance;
        EXPECT_NE(message.find(value.str()), std::string::npos) << message;
    }
    EXPECT_NE(errorOf([&] {
                  frameCamera(center, radius, {30, 15, NAN, 30}, 1.0f);
              }).find("distance"),
              std::string::npos);
    for (float fov : {0.5f, 1.0f, 170.0f, 200.0f})
        EXPECT_NE(errorOf([&] {
                      frameCamera(center, radius, {30, 15, 0, fov}, 1.0f);
                  }).find("field of view"),
                  std::string::npos);
    EXPECT_THROW(frameCamera(center, 0.0f, {}, 1.0f), Error);
    EXPECT_THROW(frameCamera(center, radius, {}, 0.0f), Error);
    EXPECT_THROW(frameCamera(center, radius, {INFINITY, 15, 0, 30}, 1.0f), Error);
}

} // namespace
} // namespace charcoal::raster
