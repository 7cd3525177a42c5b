#pragma once
// CPU side of the mapping conformance tests: ray-casts a mesh instance per pixel (brute force
// over the triangles, with a bounding box per run of 64 triangles), so the reference knows the
// object-space hit point and the barycentric normal without any rasterizer. The GPU draws the
// same triangles, so differences come from the mapping and sampling code, not tessellation.
#include "engine/core/image_data.h"
#include "engine/io/color.h"
#include "engine/mesh/mesh.h"
#include "engine/scene/scene.h"
#include "tests/conformance/camera_rays.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace texel::test {

struct Hit {
    bool hit = false;
    float t = 0;                       // along the world ray
    glm::dvec3 position{0}, normal{0}; // object space; normal interpolated, faces the ray
    glm::dvec2 uv{0};                  // the mesh's texture coordinate, interpolated
};

class MeshRaycaster {
  public:
    MeshRaycaster(const Mesh& mesh, const glm::mat4& model)
        : mesh_(mesh), model_(model), inverse_(glm::inverse(model)) {
        for (size_t first = 0; first < mesh.indices.size(); first += 3 * kRun) {
            Box b;
            const size_t last = std::min(mesh.indices.size(), first + 3 * kRun);
            for (size_t i = first; i < last; ++i) {
                b.lo = glm::min(b.lo, mesh.vertices[mesh.indices[i]].position);
                b.hi = glm::max(b.hi, mesh.vertices[mesh.indices[i]].position);
            }
            boxes_.push_back(b);
        }
    }

    Hit cast(const Ray& world) const {
        // Object-space ray: t stays the world parameter because the direction is not renormalized.
        const glm::vec3 o = glm::vec3(inverse_ * glm::vec4(world.origin, 1.0f));
        const glm::vec3 d = glm::vec3(inverse_ * glm::vec4(world.direction, 0.0f));
        Hit best;
        float bestT = std::numeric_limits<float>::max();
        size_t bestTri = 0;
        double bestB1 = 0, bestB2 = 0;
        for (size_t run = 0; run < boxes_.size(); ++run) {
            if (!boxes_[run].hit(o, d, bestT)) continue;
            const size_t first = run * 3 * kRun,
                         last = std::min(mesh_.indices.size(), first + 3 * kRun);
            for (size_t i = first; i < last; i += 3) {
                // Moller-Trumbore in double.
                const glm::dvec3 a = mesh_.vertices[mesh_.indices[i]].position;
                const glm::dvec3 e1 = glm::dvec3(mesh_.vertices[mesh_.indices[i + 1]].position) - a;
                const glm::dvec3 e2 = glm::dvec3(mesh_.vertices[mesh_.indices[i + 2]].position) - a;
                const glm::dvec3 p = glm::cross(glm::dvec3(d), e2);
                const double det = glm::dot(e1, p);
                if (std::abs(det) < 1e-14) continue;
                const glm::dvec3 s = glm::dvec3(o) - a;
                const double b1 = glm::dot(s, p) / det;
                if (b1 < 0 || b1 > 1) continue;
                const glm::dvec3 qv = glm::cross(s, e1);
                const double b2 = glm::dot(glm::dvec3(d), qv) / det;
                if (b2 < 0 || b1 + b2 > 1) continue;
                const double t = glm::dot(e2, qv) / det;
                if (t <= 1e-4 || t >= bestT) continue;
                bestT = float(t), bestTri = i, bestB1 = b1, bestB2 = b2, best.hit = true;
            }
        }
        if (!best.hit) return best;
        const Vertex& a = mesh_.vertices[mesh_.indices[bestTri]];
        const Vertex& b = mesh_.vertices[mesh_.indices[bestTri + 1]];
        const Vertex& c = mesh_.vertices[mesh_.indices[bestTri + 2]];
        const double b0 = 1 - bestB1 - bestB2;
        best.t = bestT;
        best.position = b0 * glm::dvec3(a.position) + bestB1 * glm::dvec3(b.position) +
                        bestB2 * glm::dvec3(c.position);
        best.normal = b0 * glm::dvec3(a.normal) + bestB1 * glm::dvec3(b.normal) +
                      bestB2 * glm::dvec3(c.normal);
        best.uv = b0 * glm::dvec2(a.uv) + bestB1 * glm::dvec2(b.uv) + bestB2 * glm::dvec2(c.uv);
        // Back faces (by winding, as gl_FrontFacing decides) get the flipped normal.
        const glm::dvec3 geometric =
            glm::cross(glm::dvec3(b.position - a.position), glm::dvec3(c.position - a.position));
        if (glm::dot(geometric, glm::dvec3(d)) > 0) best.normal = -best.normal;
        return best;
    }

    // Hits of every pixel centre of a width x height image.
    std::vector<Hit> castImage(const Camera& camera, uint32_t width, uint32_t height) const {
        std::vector<Hit> hits(size_t(width) * height);
        for (uint32_t y = 0; y < height; ++y)
            for (uint32_t x = 0; x < width; ++x)
                hits[y * width + x] = cast(pixelRay(camera, width, height, x, y));
        return hits;
    }

  private:
    static constexpr size_t kRun = 64;
    struct Box {
        glm::vec3 lo{std::numeric_limits<float>::max()}, hi{-std::numeric_limits<float>::max()};
        bool hit(glm::vec3 o, glm::vec3 d, float tMax) const { // slab test, slightly inflated
            float t0 = 0, t1 = tMax;
            for (int k = 0; k < 3; ++k) {
                const float inv = 1.0f / d[k];
                float ta = (lo[k] - 1e-4f - o[k]) * inv, tb = (hi[k] + 1e-4f - o[k]) * inv;
                if (ta > tb) std::swap(ta, tb);
                t0 = std::max(t0, ta), t1 = std::min(t1, tb);
                if (t0 > t1) return false;
            }
            return true;
        }
    };
    const Mesh& mesh_;
    glm::mat4 model_, inverse_;
    std::vector<Box> boxes_;
};

// Pixels whose 4-neighbours all hit at about the same depth: away from silhouettes and
// occlusion edges, where coverage (not texturing) decides the colour.
inline bool interiorPixel(const std::vector<Hit>& hits, uint32_t w, uint32_t h, uint32_t x,
                          uint32_t y) {
    if (x == 0 || y == 0 || x + 1 >= w || y + 1 >= h || !hits[y * w + x].hit) return false;
    const float t = hits[y * w + x].t;
    for (auto [dx, dy] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
        const Hit& n = hits[(y + dy) * w + (x + dx)];
        if (!n.hit || std::abs(n.t - t) > 0.02f * t) return false;
    }
    return true;
}

// Linear RGB -> the display image's 8-bit sRGB bytes (alpha 255).
inline void storeSrgb(ImageData& image, uint32_t x, uint32_t y, glm::dvec3 linear) {
    uint8_t* out = image.data<uint8_t>() + (size_t(y) * image.width + x) * 4;
    for (int i = 0; i < 3; ++i)
        out[i] =
            uint8_t(std::lround(std::clamp(linearToSrgb(float(linear[i])), 0.0f, 1.0f) * 255.0f));
    out[3] = 255;
}

} // namespace texel::test
