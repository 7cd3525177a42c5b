#include "engine/mesh/teapot.h"

#include <cstdint>

namespace texel {
namespace {

// Newell's teapot patch data as published by Frank Crow ("The Origins of the Teapot",
// IEEE CG&A 7(1), 1987) and distributed in Steve Baker's teaset archive
// (sjbaker.org/teapot/teaset.tgz, "teapot" file: 32 patches, 306 vertices), indices made
// 0-based. The rim, body, lid and bottom are 4 patches each around the axis, handle and spout
// 4 each, 32 in all.
#include "engine/mesh/teapot_data.inc"

// Centre of the control points' bounding box (x in [-3, 3.525], y in [-2, 2], z in [0, 3.15])
// and 2 / its largest extent.
constexpr glm::vec3 kCentre(0.2625f, 0.0f, 1.575f);
constexpr float kScale = 2.0f / 6.525f;

glm::vec3 toTexel(glm::vec3 p) {
    return glm::vec3(p.x, p.z, -p.y);
} // z-up -> y-up

void bernstein(float t, float b[4], float d[4]) {
    const float s = 1.0f - t;
    b[0] = s * s * s, b[1] = 3 * t * s * s, b[2] = 3 * t * t * s, b[3] = t * t * t;
    d[0] = -3 * s * s, d[1] = 3 * s * s - 6 * t * s, d[2] = 6 * t * s - 3 * t * t, d[3] = 3 * t * t;
}

} // namespace

std::vector<glm::vec4> teapotControlPoints() {
    std::vector<glm::vec4> points;
    for (int patch = 0; patch < kTeapotPatchCount; ++patch)
        for (int k = 0; k < 16; ++k) {
            const float* c = kControlPoints[kPatches[patch][k]];
            points.emplace_back(toTexel(glm::vec3(c[0], c[1], c[2]) - kCentre) * kScale, 1.0f);
        }
    return points;
}

PatchSample evalTeapotPatch(int patch, float u, float v) {
    float bu[4], du[4], bv[4], dv[4];
    bernstein(u, bu, du);
    bernstein(v, bv, dv);
    glm::vec3 p(0), pu(0), pv(0);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            const float* c = kControlPoints[kPatches[patch][i * 4 + j]];
            const glm::vec3 cp = toTexel(glm::vec3(c[0], c[1], c[2]) - kCentre) * kScale;
            p += bv[i] * bu[j] * cp;
            pu += bv[i] * du[j] * cp;
            pv += dv[i] * bu[j] * cp;
        }
    return {p, pu, pv};
}

Mesh makeTeapot(int segments, bool keepUVs) {
    Mesh mesh;
    mesh.name = "teapot";
    mesh.hasUVs = keepUVs;
    mesh.hasTangents = true;
    const int n = segments;
    for (int patch = 0; patch < kTeapotPatchCount; ++patch) {
        const uint32_t base = uint32_t(mesh.vertices.size());
        for (int i = 0; i <= n; ++i)
            for (int j = 0; j <= n; ++j) {
                const float u = float(j) / float(n), v = float(i) / float(n);
                const PatchSample s = evalTeapotPatch(patch, u, v);
                glm::vec3 normal = glm::cross(s.du, s.dv);
                glm::vec3 tangent = s.du;
                if (glm::length(normal) < 1e-6f * glm::length(s.dv) * glm::length(s.dv)) {
                    // A collapsed row: take the frame just inside the patch.
                    const PatchSample t =
                        evalTeapotPatch(patch, u, v < 0.5f ? 1e-3f : 1.0f - 1e-3f);
                    normal = glm::cross(t.du, t.dv);
                    tangent = t.du;
                }
                Vertex vert;
                vert.position = s.position;
                vert.normal = glm::normalize(normal);
                tangent -= glm::dot(tangent, vert.normal) * vert.normal;
                // bitangent = w cross(N, T) lies along +Pv (N = Pu x Pv): w = +1.
                vert.tangent = glm::vec4(glm::normalize(tangent), 1.0f);
                vert.uv = keepUVs ? glm::vec2(u, v) : glm::vec2(0.0f);
                mesh.vertices.push_back(vert);
            }
        auto at = [&](int i, int j) { return base + uint32_t(i * (n + 1) + j); };
        auto emit = [&](uint32_t a, uint32_t b, uint32_t c) {
            const glm::vec3 e = glm::cross(mesh.vertices[b].position - mesh.vertices[a].position,
                                           mesh.vertices[c].position - mesh.vertices[a].position);
            if (glm::length(e) < 1e-7f)
                return; // collapsed rows: zero area up to rounding (real ones ~1e-3)
            mesh.indices.insert(mesh.indices.end(), {a, b, c});
        };
        // (i, j) -> (i, j+1) is +Pu, (i, j) -> (i+1, j) is +Pv: CCW about Pu x Pv.
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                emit(at(i, j), at(i, j + 1), at(i + 1, j));
                emit(at(i, j + 1), at(i + 1, j + 1), at(i + 1, j));
            }
    }
    return mesh;
}

} // namespace texel
