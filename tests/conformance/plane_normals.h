#pragma once
// What the normal-perturbing techniques' tests (bump, normal) share: the GPU's world normal
// shown by their "normals" view, the uv of the scaled 2x2 plane under a pixel by the camera's
// own ray (camera_rays.h), the object-to-world normal, and angle statistics.
#include "tests/conformance/camera_rays.h"
#include "tests/conformance/frame_readback.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

namespace texel::test {

// The world normal a "normals" view encodes as 0.5 n + 0.5; nullopt where the background
// (or anything not of unit length) shows.
inline std::optional<glm::dvec3> gpuNormal(const ImageData& hdr, uint32_t x, uint32_t y) {
    const glm::dvec3 n = 2.0 * glm::dvec3(hdrTexel(hdr, x, y)) - 1.0;
    if (std::abs(glm::length(n) - 1.0) > 0.05) return std::nullopt;
    return glm::normalize(n);
}

inline double degreesBetween(glm::dvec3 a, glm::dvec3 b) {
    return glm::degrees(std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0)));
}

// The uv under pixel (x, y) of a size x size frame on the plane y = 0 scaled `half` in x and z
// (world x = half * 2 (u - 1/2), likewise z and v); nullopt off the plane or within 2 % of its
// edge, where a pixel may be half covered.
inline std::optional<glm::dvec2> planeUV(const Camera& camera, uint32_t size, uint32_t x,
                                         uint32_t y, double half) {
    const Ray r = pixelRay(camera, size, size, x, y);
    const double t = -double(r.origin.y) / double(r.direction.y);
    if (t <= 0) return std::nullopt;
    const glm::dvec3 p = glm::dvec3(r.origin) + t * glm::dvec3(r.direction);
    if (std::abs(p.x) > 0.98 * half || std::abs(p.z) > 0.98 * half) return std::nullopt;
    return glm::dvec2(p.x / half * 0.5 + 0.5, p.z / half * 0.5 + 0.5);
}

// World normal of an object-space normal under scale(s) (the inverse transpose: n / s).
inline glm::dvec3 toWorld(glm::dvec3 n, glm::dvec3 s) {
    return glm::normalize(n / s);
}

// Count, maximum and mean of an error.
struct ErrorStats {
    uint64_t pixels = 0;
    double max = 0, sum = 0;
    void add(double e) {
        ++pixels;
        max = std::max(max, e);
        sum += e;
    }
    double mean() const { return pixels ? sum / double(pixels) : 0.0; }
};

} // namespace texel::test
