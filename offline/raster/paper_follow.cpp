#include "offline/raster/paper_follow.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

namespace charcoal::raster {

PaperFollow followPaper(const glm::dmat4& m, glm::dvec3 anchor, VkExtent2D extent) {
    PaperFollow out;
    const glm::dvec4 n = m * glm::dvec4(anchor, 1.0);
    // The projective w grows with the distance in front of the camera.
    if (!(n.w > 1e-12)) {
        out.problem = PaperFollowProblem::BehindCamera;
        return out;
    }
    const double width = extent.width, height = extent.height;
    const double x = n.x / n.w * width - 0.5 * width, y = n.y / n.w * height - 0.5 * height;
    if (!(std::abs(x) <= kMaxPaperOffset && std::abs(y) <= kMaxPaperOffset)) {
        out.problem = PaperFollowProblem::OffsetTooLarge;
        return out;
    }
    out.motion.offset = {float(x), float(y)};

    // The projection's derivative at the anchor, pixels per world unit along each world axis k:
    // d(n.x / n.w) / d a_k = (m[k][0] n.w - n.x m[k][3]) / n.w^2 (glm's m[column][row]), and the same for y,
    // restricted to steps parallel to the image plane (those that keep n.w, the depth: w's gradient is the
    // view axis), so a pan, which keeps the anchor's depth, keeps the zoom wherever the anchor is on the
    // picture. Its two singular values are then the scales across the view; an orthographic camera (w
    // constant) has no depth direction to remove.
    glm::dvec3 jx, jy, g;
    for (int k = 0; k < 3; ++k) {
        jx[k] = width * (m[k][0] * n.w - n.x * m[k][3]) / (n.w * n.w);
        jy[k] = height * (m[k][1] * n.w - n.y * m[k][3]) / (n.w * n.w);
        g[k] = m[k][3];
    }
    if (const double gg = glm::dot(g, g); gg > 0) {
        jx -= glm::dot(jx, g) / gg * g;
        jy -= glm::dot(jy, g) / gg * g;
    }
    const double xx = glm::dot(jx, jx), yy = glm::dot(jy, jy), xy = glm::dot(jx, jy);
    out.pixelsPerUnit = std::sqrt(std::sqrt(std::max(xx * yy - xy * xy, 0.0)));
    const double zoom = out.pixelsPerUnit / height;
    if (!(zoom >= 1.0 / kMaxPaperZoom && zoom <= kMaxPaperZoom)) {
        out.problem = PaperFollowProblem::ZoomOutOfRange;
        return out;
    }
    out.motion.zoom = float(zoom);
    return out;
}

std::optional<float> followRoll(const glm::dmat4& m, glm::dvec3 up) {
    // Rows of the map on column vectors (glm's m[column][row]): NDC x and y before the divide, and w, which
    // grows along the view. x = fx right + cx w and y = fy down + cy w in world terms, so removing their
    // part along w leaves the camera's right and down (an orthographic camera has no w to remove).
    glm::dvec3 rowX, rowY, rowW;
    for (int k = 0; k < 3; ++k)
        rowX[k] = m[k][0], rowY[k] = m[k][1], rowW[k] = m[k][3];
    if (const double ww = glm::dot(rowW, rowW); ww > 0) {
        rowX -= glm::dot(rowX, rowW) / ww * rowW;
        rowY -= glm::dot(rowY, rowW) / ww * rowW;
    }
    const double xx = glm::length(rowX), yy = glm::length(rowY), length = glm::length(up);
    if (!(xx > 0) || !(yy > 0) || !(length > 0)) return std::nullopt;
    // NDC y grows downwards (OpenEXR's and ours): the picture's up is -rowY.
    const glm::dvec2 u(glm::dot(up, rowX) / xx, -glm::dot(up, rowY) / yy);
    const double across = std::hypot(u.x, u.y);
    // sin(0.5 degrees): nearer the view axis, a tiny wobble of the camera would spin the page.
    if (!(across > 0.0087 * length)) return std::nullopt;
    const double roll = std::atan2(u.x, u.y);
    // A level camera's matrix, rounded to floats, leaves a roll of a few 1e-8: it keeps the unturned page
    // (bit for bit the page of a fixed roll of 0). 1e-6 radians turn a point 2^20 pixels out by one pixel.
    return std::abs(roll) < 1e-6 ? 0.0f : float(roll);
}

PaperFollow followOrbit(const Camera& camera, glm::vec3 anchor, VkExtent2D extent) {
    const glm::dmat4 m(worldToNdc(camera));
    PaperFollow out = followPaper(m, glm::dvec3(anchor), extent);
    out.motion.roll = followRoll(m, glm::dvec3(0, 1, 0)).value_or(0.0f);
    return out;
}

glm::mat4 worldToNdc(const Camera& camera) {
    // Vulkan clip space has x right and y down in [-1, 1] (the projection flips y); NDC here is [0, 1].
    glm::mat4 toUnit(1.0f);
    toUnit[0][0] = 0.5f;
    toUnit[1][1] = 0.5f;
    toUnit[3][0] = 0.5f;
    toUnit[3][1] = 0.5f;
    return toUnit * camera.projection * camera.view;
}

} // namespace charcoal::raster
