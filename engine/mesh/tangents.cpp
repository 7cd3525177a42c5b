#include "engine/mesh/tangents.h"

#include <cmath>
#include <map>
#include <tuple>

namespace texel {

glm::vec3 anyOrthogonal(const glm::vec3& n) {
    // Cross with the axis least aligned with n, so the result is never near zero.
    glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return glm::normalize(glm::cross(axis, n));
}

void computeSmoothNormals(Mesh& mesh) {
    // Group vertices by exact position.
    auto key = [](const glm::vec3& p) { return std::make_tuple(p.x, p.y, p.z); };
    std::map<std::tuple<float, float, float>, glm::vec3> sums;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const glm::vec3& a = mesh.vertices[mesh.indices[t]].position;
        const glm::vec3& b = mesh.vertices[mesh.indices[t + 1]].position;
        const glm::vec3& c = mesh.vertices[mesh.indices[t + 2]].position;
        glm::vec3 n = glm::cross(b - a, c - a); // length = 2 * area: the weighting we want
        for (const glm::vec3* p : {&a, &b, &c})
            sums[key(*p)] += n;
    }
    for (Vertex& v : mesh.vertices) {
        glm::vec3 n = sums[key(v.position)];
        float len = glm::length(n);
        v.normal = len > 0.0f ? n / len : glm::vec3(0, 1, 0);
    }
}

void computeTangents(Mesh& mesh) {
    std::vector<glm::vec3> dPdu(mesh.vertices.size(), glm::vec3(0.0f));
    std::vector<glm::vec3> dPdv(mesh.vertices.size(), glm::vec3(0.0f));
    if (mesh.hasUVs) {
        for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
            uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
            const Vertex &v0 = mesh.vertices[i0], &v1 = mesh.vertices[i1], &v2 = mesh.vertices[i2];
            glm::vec3 e1 = v1.position - v0.position, e2 = v2.position - v0.position;
            glm::vec2 d1 = v1.uv - v0.uv, d2 = v2.uv - v0.uv;
            float det = d1.x * d2.y - d2.x * d1.y;
            if (std::abs(det) < 1e-12f) continue; // degenerate UVs: no gradient to contribute
            // Solve e = dPdu * du + dPdv * dv for the triangle's two edges.
            glm::vec3 tu = (e1 * d2.y - e2 * d1.y) / det;
            glm::vec3 tv = (e2 * d1.x - e1 * d2.x) / det;
            // Weight by position-space area so that a few tiny triangles don't dominate.
            float area = 0.5f * glm::length(glm::cross(e1, e2));
            float lu = glm::length(tu), lv = glm::length(tv);
            if (lu > 0.0f) tu *= area / lu;
            if (lv > 0.0f) tv *= area / lv;
            for (uint32_t i : {i0, i1, i2}) {
                dPdu[i] += tu;
                dPdv[i] += tv;
            }
        }
    }
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        Vertex& v = mesh.vertices[i];
        glm::vec3 t = dPdu[i] - v.normal * glm::dot(v.normal, dPdu[i]);
        float len = glm::length(t);
        if (len < 1e-20f) {
            v.tangent = glm::vec4(anyOrthogonal(v.normal), 1.0f);
            continue;
        }
        t /= len;
        float w = glm::dot(glm::cross(v.normal, t), dPdv[i]) < 0.0f ? -1.0f : 1.0f;
        v.tangent = glm::vec4(t, w);
    }
    mesh.hasTangents = mesh.hasUVs;
}

} // namespace texel
