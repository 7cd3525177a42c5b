#pragma once
// What the parallax conformance tests share: a plane carrying a height field seen by a camera at
// a stated angle from its normal, the GPU's debug views of it, and the CPU reference's answer
// per pixel (engine/reference/height_trace.h: the exact ray-heightfield hit of the pixel's
// ray, from the scene's description alone).
#include "engine/io/color.h"
#include "engine/reference/height_trace.h"
#include "engine/reference/mapping_textures.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/conformance/camera_rays.h"
#include "tests/conformance/frame_readback.h"
#include "tests/harness/gpu_test.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace texel::test::parallax {

constexpr uint32_t kSize = 128;

// The plane (object = world: no scale) spans x, z in [-1, 1] with uv = xz / 2 + 1/2 and
// s = uvScale * uv; the camera looks at the origin from `degrees` off the normal (+y), from
// +z, 3 units away.
struct View {
    double degrees = 0.0;
    double uvScale = 2.0;
    std::string height = "sine"; // a built-in field or an image path
    double heightScale = 0.1, heightBias = -0.5;
    glm::dvec3 lightDirection{-0.4, -1.0, -0.5}; // the direction the light travels
};

inline std::string planeScene(const View& v, const std::string& technique,
                              const std::string& material) {
    const double a = v.degrees * 3.14159265358979323846 / 180.0;
    char camera[128];
    std::snprintf(camera, sizeof camera, "[%.9f, %.9f, %.9f]", 0.0, 3.0 * std::cos(a),
                  3.0 * std::sin(a));
    char field[256];
    std::snprintf(field, sizeof field, "height_scale = %.9g\nheight_bias = %.9g\n", v.heightScale,
                  v.heightBias);
    return "technique = \"" + technique + "\"\n[camera]\nposition = " + camera +
           "\ntarget = [0.0, 0.0, 0.0]\nfov = 40\n[[light]]\ntype = \"directional\"\n"
           "direction = [" +
           std::to_string(v.lightDirection.x) + ", " + std::to_string(v.lightDirection.y) + ", " +
           std::to_string(v.lightDirection.z) +
           "]\n[[mesh]]\nshape = \"plane\"\n[mesh.material]\n"
           "texture = \"checker\"\nambient = 0.0\nspecular = 0.0\nuv_scale = [" +
           std::to_string(v.uvScale) + ", " + std::to_string(v.uvScale) + "]\nheight = \"" +
           v.height + "\"\n" + field + material +
           "\n[output]\nwidth = 128\nheight = 128\nbackground = [0.0, 0.0, 0.0]\n";
}

// Distance along the camera's forward axis of a depth-buffer value, by the documented
// perspective: depth = far (z - near) / (z (far - near)).
inline double viewDistance(const Camera& c, double depth) {
    const double n = c.near, f = c.far;
    return f * n / (f - depth * (f - n));
}

inline glm::dvec4 texelOf(const ImageData& hdr, uint32_t x, uint32_t y) {
    const uint16_t* p = hdr.data<uint16_t>() + (y * kSize + x) * 4;
    return {halfToFloat(p[0]), halfToFloat(p[1]), halfToFloat(p[2]), halfToFloat(p[3])};
}

// The reference's answer at one pixel.
struct PixelRef {
    uint32_t x = 0, y = 0;
    glm::dvec2 s0{};     // where the pixel's ray meets the mesh (the plane y = 0)
    ref::HeightHit hit;  // where it meets the height field
    glm::dvec3 albedo{}; // the base texture at the hit, box-filtered over s0's footprint
};

// Every pixel whose ray meets the plane inside 95 % of its extent, with its reference hit.
inline std::vector<PixelRef> referencePixels(const Scene& scene, const ref::HeightSurface& surface,
                                             double uvScale) {
    auto s0Of = [&](uint32_t x, uint32_t y) -> std::optional<glm::dvec2> {
        const Ray r = pixelRay(scene.camera, kSize, kSize, x, y);
        if (r.direction.y >= 0.0f) return std::nullopt;
        const double t = -double(r.origin.y) / double(r.direction.y);
        const glm::dvec3 p = glm::dvec3(r.origin) + t * glm::dvec3(r.direction);
        if (std::abs(p.x) > 0.95 || std::abs(p.z) > 0.95) return std::nullopt;
        return uvScale * (glm::dvec2(p.x, p.z) * 0.5 + 0.5);
    };
    std::vector<PixelRef> out;
    for (uint32_t y = 0; y + 1 < kSize; ++y)
        for (uint32_t x = 0; x + 1 < kSize; ++x) {
            const std::optional<glm::dvec2> s0 = s0Of(x, y), sx = s0Of(x + 1, y),
                                            sy = s0Of(x, y + 1);
            if (!s0 || !sx || !sy) continue;
            const Ray r = pixelRay(scene.camera, kSize, kSize, x, y);
            const std::optional<ref::HeightHit> hit =
                ref::traceHeight(surface, glm::dvec3(r.origin), glm::dvec3(r.direction));
            if (!hit) continue;
            PixelRef p;
            p.x = x, p.y = y, p.s0 = *s0, p.hit = *hit;
            p.albedo =
                ref::functionTexture("checker", hit->s, ref::footprintWidth(*sx - *s0, *sy - *s0));
            out.push_back(p);
        }
    return out;
}

// The surface the scene describes: y = height_scale * (h(s) + height_bias) over the plane.
inline ref::HeightSurface surfaceOf(const View& v, ref::HeightFunction h, double featureS) {
    ref::HeightSurface s;
    s.h = std::move(h);
    s.scale = v.heightScale;
    s.bias = v.heightBias;
    const double k = v.uvScale;
    s.sFromXZ = [k](glm::dvec2 xz) { return k * (xz * 0.5 + 0.5); };
    s.featureS = featureS;
    return s;
}

struct Errors {
    double meanTexels = 0, p95Texels = 0, rmse = 0, depthMean = 0;
    size_t pixels = 0;
};

inline double percentile(std::vector<double> v, double q) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, size_t(q * double(v.size())))];
}

// The texture-coordinate error (the GPU's hit view: s - s0 in rg, height in b) in texels of
// `texelsPerTile`, its height error (object units), and the albedo view's RMSE against the
// reference's texture at the hit.
inline Errors measure(const std::vector<PixelRef>& pixels, const ImageData& hitView,
                      const ImageData& albedoView, double texelsPerTile) {
    Errors e;
    std::vector<double> texels;
    double sq = 0, depth = 0;
    for (const PixelRef& p : pixels) {
        const glm::dvec4 h = texelOf(hitView, p.x, p.y);
        if (h.a != 1.0) continue; // not drawn
        const glm::dvec2 offset = p.hit.s - p.s0;
        texels.push_back(glm::length(glm::dvec2(h.x, h.y) - offset) * texelsPerTile);
        depth += std::abs(h.z - p.hit.position.y);
        const glm::dvec3 c = glm::dvec3(texelOf(albedoView, p.x, p.y)) - p.albedo;
        sq += glm::dot(c, c) / 3.0;
    }
    e.pixels = texels.size();
    if (texels.empty()) return e;
    double sum = 0;
    for (double t : texels)
        sum += t;
    e.meanTexels = sum / double(texels.size());
    e.p95Texels = percentile(texels, 0.95);
    e.rmse = std::sqrt(sq / double(texels.size()));
    e.depthMean = depth / double(texels.size());
    return e;
}

} // namespace texel::test::parallax
