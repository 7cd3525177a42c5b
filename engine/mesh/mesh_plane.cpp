#include "engine/mesh/mesh_plane.h"

#include <algorithm>
#include <cmath>

namespace texel {

MeshPlane fitPlane(const Mesh& mesh) {
    const size_t triangles = mesh.indices.size() / 3;
    auto position = [&](size_t t, int k) {
        return glm::dvec3(mesh.vertices.at(mesh.indices[3 * t + k]).position);
    };
    auto area = [&](size_t t) { // twice the triangle's area vector
        const glm::dvec3 a = position(t, 0);
        return glm::cross(position(t, 1) - a, position(t, 2) - a);
    };
    glm::dvec3 reference(0.0);
    for (size_t t = 0; t < triangles; ++t) {
        const glm::dvec3 c = area(t);
        if (glm::dot(c, c) > glm::dot(reference, reference)) reference = c;
    }
    glm::dvec3 sum(0.0);
    for (size_t t = 0; t < triangles; ++t) {
        const glm::dvec3 c = area(t);
        sum += glm::dot(c, reference) < 0.0 ? -c : c;
    }
    MeshPlane plane;
    const double length = glm::length(sum);
    if (!(length > 0.0) || !std::isfinite(length)) return plane;
    const glm::dvec3 n = sum / length;
    // The vertices' spread along n, from one of them: the plane goes through its middle.
    const glm::dvec3 origin = position(0, 0);
    double low = 0.0, high = 0.0;
    for (uint32_t i : mesh.indices) {
        const double d = glm::dot(glm::dvec3(mesh.vertices.at(i).position) - origin, n);
        low = std::min(low, d);
        high = std::max(high, d);
    }
    plane.normal = glm::vec3(n);
    plane.point = glm::vec3(origin + n * (0.5 * (low + high)));
    plane.deviation = float(0.5 * (high - low));
    return plane;
}

MeshPlane transformPlane(const MeshPlane& plane, const glm::mat4& model) {
    if (!plane.valid()) return {};
    const glm::dmat3 m(model);
    const glm::dmat3 cofactor(glm::cross(m[1], m[2]), glm::cross(m[2], m[0]),
                              glm::cross(m[0], m[1]));
    const double det = glm::dot(m[0], glm::cross(m[1], m[2]));
    const glm::dvec3 n = cofactor * glm::dvec3(plane.normal);
    const double length = glm::length(n);
    if (!(length > 0.0) || det == 0.0 || !std::isfinite(length)) return {};
    MeshPlane world;
    world.normal = glm::vec3(n / length);
    world.point = glm::vec3(model * glm::vec4(plane.point, 1.0f));
    world.deviation = float(double(plane.deviation) * std::abs(det) / length);
    return world;
}

} // namespace texel
