#include "passes/envmap/background_level.h"

#include <algorithm>
#include <cmath>

namespace texel {

float backgroundTexelsPerPixel(const glm::mat4& viewProj, VkExtent2D extent, uint32_t faceSize,
                               glm::vec2 rotation) {
    if (extent.width == 0 || extent.height == 0 || faceSize == 0) return 0.0f;
    // Rows x, y, w of the projection of directions: clip = viewProj * (d, 0).
    const glm::mat4 t = glm::transpose(viewProj);
    const glm::vec3 rx(t[0]), ry(t[1]), rw(t[3]);
    // The cube is sampled at c = envCubeVector(envRotate(d)) (shaders/common/environment.glsl):
    // the rotation about +y, then z flipped. Both are orthogonal, so only which axis is major
    // and the two others' ratios to it matter; their signs and order do not change the lengths.
    const float cs = rotation.x, sn = rotation.y;
    const glm::mat3 toCube(glm::vec3(cs, 0, -sn), glm::vec3(0, 1, 0), glm::vec3(-sn, 0, -cs));
    const float w = float(extent.width), h = float(extent.height);
    const uint32_t step = std::max<uint32_t>(
        1, uint32_t(std::ceil(std::sqrt(double(extent.width) * extent.height / 4096.0))));
    const float half = 0.5f * float(faceSize); // texels per unit of the face's [-1, 1]
    float most = 0.0f;
    // The direction through pixel position (px, py) in the cube's frame: the one d with
    // (rx - x rw) . d = 0 and (ry - y rw) . d = 0 (x, y its NDC), in front (rw . d > 0).
    auto direction = [&](float px, float py) {
        const float x = px / w * 2.0f - 1.0f, y = py / h * 2.0f - 1.0f;
        const glm::vec3 d = glm::cross(rx - x * rw, ry - y * rw);
        return toCube * (glm::dot(rw, d) < 0.0f ? -d : d);
    };
    // Face coordinates (texels) of c on the face of major axis k.
    auto texel = [&](glm::vec3 c, int k) {
        const int i = (k + 1) % 3, j = (k + 2) % 3;
        return half * glm::vec2(c[i] / c[k], c[j] / c[k]);
    };
    // The rasterizer's screen derivatives are one-pixel differences of the face's interpolants
    // (the face's plane extended past its edge, as its triangles' are): the same here.
    auto at = [&](uint32_t px, uint32_t py) {
        const float x = float(px) + 0.5f, y = float(py) + 0.5f;
        const glm::vec3 c = direction(x, y), m = glm::abs(c);
        const int k = m.x >= m.y && m.x >= m.z ? 0 : (m.y >= m.z ? 1 : 2);
        const glm::vec2 t = texel(c, k);
        most = std::max(most, std::max(glm::length(texel(direction(x + 1.0f, y), k) - t),
                                       glm::length(texel(direction(x, y + 1.0f), k) - t)));
    };
    for (uint32_t py = 0;; py = std::min(py + step, extent.height - 1)) {
        for (uint32_t px = 0;; px = std::min(px + step, extent.width - 1)) {
            at(px, py);
            if (px == extent.width - 1) break;
        }
        if (py == extent.height - 1) break;
    }
    return most;
}

} // namespace texel
