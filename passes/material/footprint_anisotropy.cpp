#include "passes/material/footprint_anisotropy.h"

#include <glm/glm.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace texel {
namespace {

constexpr double kInfinite = std::numeric_limits<double>::infinity();

// Sutherland-Hodgman against the clip-space half-space dot(plane, c) >= 0.
std::vector<glm::dvec4> clip(const std::vector<glm::dvec4>& polygon, const glm::dvec4& plane) {
    std::vector<glm::dvec4> out;
    for (size_t i = 0; i < polygon.size(); ++i) {
        const glm::dvec4 &a = polygon[i], &b = polygon[(i + 1) % polygon.size()];
        const double da = glm::dot(plane, a), db = glm::dot(plane, b);
        if (da >= 0.0) out.push_back(a);
        if ((da >= 0.0) != (db >= 0.0)) out.push_back(a + (b - a) * (da / (da - db)));
    }
    return out;
}

} // namespace

double footprintAnisotropyBound(const ViewCamera& view, VkExtent2D extent,
                                const glm::mat4& model, const PlanarUv& plane,
                                const glm::dmat2& texelsPerUv) {
    if (extent.width == 0 || extent.height == 0) return kInfinite;
    const glm::dmat4 mvp =
        glm::dmat4(view.projection) * glm::dmat4(view.view) * glm::dmat4(model);
    const glm::dvec4 c0 = mvp * glm::dvec4(plane.origin, 1.0);
    const glm::dvec4 ca = mvp * glm::dvec4(plane.axisA, 0.0);
    const glm::dvec4 cb = mvp * glm::dvec4(plane.axisB, 0.0);
    std::vector<glm::dvec4> polygon;
    for (const glm::dvec2 ab : {plane.lo, glm::dvec2(plane.hi.x, plane.lo.y), plane.hi,
                                glm::dvec2(plane.lo.x, plane.hi.y)})
        polygon.push_back(c0 + ab.x * ca + ab.y * cb);
    // One pixel beyond the viewport (a quad's helper lanes), in front of the near plane
    // (Vulkan's 0 <= z; the side planes keep w >= 0, and w > 0 just off the eye).
    const glm::dvec2 pixel(2.0 / extent.width, 2.0 / extent.height); // one pixel in NDC
    double wScale = 0.0;
    for (const glm::dvec4& c : polygon)
        wScale = std::max(wScale, std::abs(c.w));
    for (const glm::dvec4& p :
         {glm::dvec4(-1, 0, 0, 1 + pixel.x), glm::dvec4(1, 0, 0, 1 + pixel.x),
          glm::dvec4(0, -1, 0, 1 + pixel.y), glm::dvec4(0, 1, 0, 1 + pixel.y),
          glm::dvec4(0, 0, 1, 0), glm::dvec4(0, 0, 0, 1)})
        polygon = clip(polygon, p);
    for (glm::dvec4& c : polygon) // a hair above w = 0: only the eye's own direction is there
        c.w = std::max(c.w, 1e-12 * wScale);
    if (polygon.empty()) return 1.0; // nothing of the plane is drawn in this view
    // G(n) = D (Q - n w^T) T^-1, T = texels per plane unit.
    const glm::dmat2 t = texelsPerUv * plane.uvPerUnit;
    if (!(std::abs(glm::determinant(t)) > 0.0)) return kInfinite;
    const glm::dmat2 tInverse = glm::inverse(t);
    const glm::dvec2 d(0.5 * extent.width, 0.5 * extent.height);
    double worst = 1.0;
    int sign = 0;
    for (const glm::dvec4& c : polygon) {
        const glm::dvec2 n0 = glm::dvec2(c) / c.w;
        for (int corner = 0; corner < 4; ++corner) {
            // The quad's lanes: the polygon dilated by one pixel on each axis.
            const glm::dvec2 n =
                n0 + glm::dvec2(corner & 1 ? pixel.x : -pixel.x, corner & 2 ? pixel.y : -pixel.y);
            const glm::dmat2 q(d * (glm::dvec2(ca) - n * ca.w), d * (glm::dvec2(cb) - n * cb.w));
            const glm::dmat2 g = q * tInverse;
            const double det = glm::determinant(g);
            const double frobenius = glm::dot(g[0], g[0]) + glm::dot(g[1], g[1]);
            if (!(std::abs(det) > 1e-12 * frobenius)) return kInfinite; // the horizon
            const int s = det > 0.0 ? 1 : -1;
            if (sign != 0 && s != sign) return kInfinite;
            sign = s;
            // k + 1/k = F / |det|.
            const double f = frobenius / std::abs(det);
            worst = std::max(worst, 0.5 * (f + std::sqrt(std::max(f * f - 4.0, 0.0))));
        }
    }
    return worst;
}

} // namespace texel
