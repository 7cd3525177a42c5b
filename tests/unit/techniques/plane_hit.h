#pragma once
// Where a pixel sees the plane y = 0 of a plane mesh (object space), for the unit tests that
// brute-force a per-view bound over a plane's pixels (solid_magnification, footprint_anisotropy).
#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include <cmath>
#include <optional>

namespace texel::test {

// The object-space point where pixel position (px, py) sees the plane y = 0, if in front.
inline std::optional<glm::dvec3> planeHit(const glm::dmat4& inverseViewProjModel, VkExtent2D e,
                                          double px, double py) {
    const double x = px / e.width * 2 - 1, y = py / e.height * 2 - 1;
    const glm::dvec4 n = inverseViewProjModel * glm::dvec4(x, y, 0, 1);
    const glm::dvec4 f = inverseViewProjModel * glm::dvec4(x, y, 1, 1);
    const glm::dvec3 o = glm::dvec3(n) / n.w, d = glm::dvec3(f) / f.w - o;
    if (std::abs(d.y) < 1e-15) return std::nullopt;
    const double t = -o.y / d.y;
    if (t <= 0) return std::nullopt;
    return o + t * d;
}

} // namespace texel::test
