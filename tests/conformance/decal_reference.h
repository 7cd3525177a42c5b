#pragma once
// What the decal conformance tests share (decal_test.cpp, decal_traced_test.cpp): camera rays
// through any point of a pixel, the analytic plane and sphere they hit, the decal frame written
// out by hand from docs/scene.md "[[decal]]", and rendering a scene with the test knobs.
#include "engine/io/color.h"
#include "engine/io/save_image.h"
#include "passes/frame/frame_renderer.h"
#include "tests/harness/gpu_test.h"

#include <glm/gtc/constants.hpp>

#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace texel::test::decal {

constexpr uint32_t kSize = 128;

// A ray through image point (px, py), pixel units from the top-left corner (camera_rays.h's
// model at any sub-pixel position).
struct Ray {
    glm::dvec3 origin, direction;
};
inline Ray rayAt(const Camera& c, double px, double py) {
    const glm::dvec3 forward = glm::normalize(glm::dvec3(c.target - c.position));
    const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(c.up)));
    const glm::dvec3 up = glm::cross(right, forward);
    const double halfH = std::tan(glm::radians(double(c.fov)) * 0.5);
    const double sx = (2.0 * px / kSize - 1.0) * halfH, sy = (1.0 - 2.0 * py / kSize) * halfH;
    return {glm::dvec3(c.position), glm::normalize(forward + sx * right + sy * up)};
}

// The analytic target: the plane y = 0 within |x|, |z| <= half, or the sphere |p| = radius.
struct Surface {
    bool sphere = false;
    double extent = 1.5; // plane half size or sphere radius
    std::optional<glm::dvec3> hit(const Ray& r) const {
        if (!sphere) {
            if (std::abs(r.direction.y) < 1e-12) return std::nullopt;
            const double t = -r.origin.y / r.direction.y;
            const glm::dvec3 p = r.origin + t * r.direction;
            if (t <= 0 || std::abs(p.x) > extent || std::abs(p.z) > extent) return std::nullopt;
            return p;
        }
        const double b = glm::dot(r.origin, r.direction);
        const double c = glm::dot(r.origin, r.origin) - extent * extent;
        const double disc = b * b - c;
        if (disc < 0) return std::nullopt;
        return r.origin + (-b - std::sqrt(disc)) * r.direction;
    }
};

// The decal frame (docs/scene.md): centre, T, B, N, size, depth.
struct Frame {
    glm::dvec3 c, t, b, n;
    glm::dvec2 size;
    double depth;
    glm::dvec3 local(glm::dvec3 p) const {
        const glm::dvec3 q = p - c;
        return {glm::dot(q, t) / size.x + 0.5, glm::dot(q, b) / size.y + 0.5, glm::dot(q, n)};
    }
};

// The frame at uv on the plane (P = 3 (u - 1/2, 0, v - 1/2): u along +X, v along +Z, N = +Y).
inline Frame planeFrame(glm::dvec2 uv, glm::dvec2 size, double rotateDeg, double depth) {
    const double a = glm::radians(rotateDeg);
    const glm::dvec3 u(1, 0, 0), v(0, 0, 1);
    return {{3 * (uv.x - 0.5), 0, 3 * (uv.y - 0.5)},
            std::cos(a) * u + std::sin(a) * v,
            -std::sin(a) * u + std::cos(a) * v,
            {0, 1, 0},
            size,
            depth};
}

// On the sphere of radius r (engine/mesh/shapes.h): phi = 2 pi (u - 1/2), theta = pi v,
// N = (sin theta sin phi, cos theta, sin theta cos phi), dP/du along (cos phi, 0, -sin phi),
// dP/dv along (cos theta sin phi, -sin theta, cos theta cos phi).
inline Frame sphereFrame(double r, glm::dvec2 uv, glm::dvec2 size, double depth) {
    const double phi = 2 * glm::pi<double>() * (uv.x - 0.5), theta = glm::pi<double>() * uv.y;
    const glm::dvec3 n(std::sin(theta) * std::sin(phi), std::cos(theta),
                       std::sin(theta) * std::cos(phi));
    return {r * n,
            {std::cos(phi), 0, -std::sin(phi)},
            {std::cos(theta) * std::sin(phi), -std::sin(theta), std::cos(theta) * std::cos(phi)},
            n,
            size,
            depth};
}

inline Camera orbit(double elevationDeg, double distance) {
    Camera c;
    const double e = glm::radians(elevationDeg);
    c.position = glm::vec3(0.0f, float(distance * std::sin(e)), float(distance * std::cos(e)));
    c.target = glm::vec3(0.0f);
    c.fov = 45;
    return c;
}

inline RenderResult render(Context& ctx, Allocator& allocator, const Scene& scene,
                           const DecalOptions& decals = {}) {
    FrameRendererOptions options;
    options.decals = decals;
    FrameRenderer renderer(ctx, allocator, scene, kDisplayFormat, options);
    RenderRequest request;
    request.readHdr = true;
    request.readDepth = true;
    return renderer.render(request);
}

inline glm::vec3 hdrPixel(const ImageData& hdr, size_t p) {
    const uint16_t* h = hdr.data<uint16_t>() + p * 4;
    return {halfToFloat(h[0]), halfToFloat(h[1]), halfToFloat(h[2])};
}

// Saves the GPU image with the CPU mask drawn over it (red: a miss, blue: a stray pixel).
inline void saveMismatch(const std::string& name, const ImageData& display,
                         const std::vector<int>& cpu, const std::function<bool(size_t)>& shows) {
    ImageData out = display;
    for (size_t p = 0; p < cpu.size(); ++p) {
        uint8_t* px = out.data<uint8_t>() + p * 4;
        if (cpu[p] == 1 && !shows(p)) px[0] = 255, px[1] = px[2] = 0;
        if (cpu[p] == 0 && shows(p)) px[2] = 255, px[0] = px[1] = 0;
    }
    saveImage(testOutputDir() / (name + ".png"), out);
}

} // namespace texel::test::decal
