#include "engine/mesh/planar_uv.h"

#include "engine/mesh/mesh_plane.h"

#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace texel {

std::optional<PlanarUv> planarUvOf(const Mesh& mesh) {
    if (!mesh.hasUVs || mesh.indices.size() < 3 || mesh.vertices.empty()) return std::nullopt;
    const MeshPlane plane = fitPlane(mesh);
    if (!plane.valid()) return std::nullopt;
    const Bounds bounds = computeBounds(mesh);
    const double size = glm::length(glm::dvec3(bounds.size()));
    if (!(double(plane.deviation) <= 1e-5 * size)) return std::nullopt;
    PlanarUv out;
    const glm::dvec3 n(plane.normal);
    // Any two orthonormal axes in the plane: from the coordinate axis least aligned with n.
    const int least = std::abs(n.x) <= std::abs(n.y) && std::abs(n.x) <= std::abs(n.z) ? 0
                      : std::abs(n.y) <= std::abs(n.z)                                ? 1
                                                                                      : 2;
    glm::dvec3 e(0.0);
    e[least] = 1.0;
    out.axisA = glm::normalize(e - n * glm::dot(n, e));
    out.axisB = glm::cross(n, out.axisA);
    out.origin = glm::dvec3(plane.point);
    // Least squares uv = L (a, b) + c over the vertices (normal equations of [a b 1]).
    glm::dmat3 normal(0.0);
    glm::dvec3 rhsU(0.0), rhsV(0.0);
    glm::dvec2 uvLo(1e300), uvHi(-1e300);
    out.lo = glm::dvec2(1e300), out.hi = glm::dvec2(-1e300);
    std::vector<glm::dvec2> coords;
    coords.reserve(mesh.vertices.size());
    for (const Vertex& v : mesh.vertices) {
        const glm::dvec3 d = glm::dvec3(v.position) - out.origin;
        const glm::dvec2 ab(glm::dot(d, out.axisA), glm::dot(d, out.axisB));
        coords.push_back(ab);
        out.lo = glm::min(out.lo, ab), out.hi = glm::max(out.hi, ab);
        const glm::dvec3 row(ab, 1.0);
        normal += glm::outerProduct(row, row);
        rhsU += row * double(v.uv.x), rhsV += row * double(v.uv.y);
        uvLo = glm::min(uvLo, glm::dvec2(v.uv)), uvHi = glm::max(uvHi, glm::dvec2(v.uv));
    }
    if (!(std::abs(glm::determinant(normal)) > 0.0)) return std::nullopt;
    const glm::dmat3 inverse = glm::inverse(normal);
    const glm::dvec3 fu = inverse * rhsU, fv = inverse * rhsV;
    const double tolerance = 1e-5 * std::max({uvHi.x - uvLo.x, uvHi.y - uvLo.y, 1e-30});
    for (size_t i = 0; i < coords.size(); ++i) {
        const glm::dvec2 uv(glm::dot(fu, glm::dvec3(coords[i], 1.0)),
                            glm::dot(fv, glm::dvec3(coords[i], 1.0)));
        const glm::dvec2 off = uv - glm::dvec2(mesh.vertices[i].uv);
        if (!(std::max(std::abs(off.x), std::abs(off.y)) <= tolerance)) return std::nullopt;
    }
    // Columns: d uv / da, d uv / db.
    out.uvPerUnit = glm::dmat2(glm::dvec2(fu.x, fv.x), glm::dvec2(fu.y, fv.y));
    if (!(std::abs(glm::determinant(out.uvPerUnit)) > 0.0)) return std::nullopt;
    return out;
}

} // namespace texel
