#pragma once
// CPU reference images for the filter tests: the lecture's exact footprint filter on the
// built-in `filter-plane` scene (and any scene of textured planes lying in y = 0 or facing the
// camera), computed from the scene description alone -- camera rays through the pixel's four
// corners, the plane's documented parametrization (shapes.h: P(u, v) = size (u - 1/2, 0, v - 1/2)),
// and exact polygon clipping against the texels (engine/reference/exact_footprint.h).
#include "engine/core/image_data.h"
#include "engine/io/color.h"
#include "engine/reference/exact_footprint.h"
#include "engine/scene/scene.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace texel::test {

// A ray through a real pixel position (0, 0 = the top-left corner of the image), double precision.
inline void cornerRay(const Camera& c, uint32_t width, uint32_t height, double px, double py,
                      glm::dvec3& origin, glm::dvec3& direction) {
    const glm::dvec3 forward = glm::normalize(glm::dvec3(c.target) - glm::dvec3(c.position));
    const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(c.up)));
    const glm::dvec3 up = glm::cross(right, forward);
    const double halfH = std::tan(glm::radians(double(c.fov)) * 0.5);
    const double halfW = halfH * double(width) / double(height);
    const double sx = (2.0 * px / width - 1.0) * halfW, sy = (1.0 - 2.0 * py / height) * halfH;
    origin = glm::dvec3(c.position);
    direction = forward + sx * right + sy * up; // depth-normalized: t is the view depth
}

// The material's texture-coordinate transform, uv' = R(uv_rotate) (uv_scale * uv), in double
// (the forward pass's draw.uvTransform, engine/render/frame_data.cpp).
inline glm::dmat2 uvTransformOf(const Material& m) {
    const double a = glm::radians(double(m.uvRotate)), c = std::cos(a), s = std::sin(a);
    return glm::dmat2(glm::dvec2(c, s) * double(m.uvScale.x),
                      glm::dvec2(-s, c) * double(m.uvScale.y));
}

// A `plane` mesh of the scene lying in y = translate.y (rotate = 0): its texture as texels and
// the map from a world point to texel coordinates.
struct GroundPlane {
    glm::dvec3 translate, scale;
    glm::dmat2 uvTransform; // uvTransformOf(material)
    ref::PeriodicTexels texels;

    // Texel coordinates of world point p, or nothing off the plane (with a margin in uv).
    std::optional<glm::dvec2> texelAt(glm::dvec3 p, double margin = 0.0) const {
        const glm::dvec2 uv(((p.x - translate.x) / scale.x + 1.0) / 2.0,
                            ((p.z - translate.z) / scale.z + 1.0) / 2.0);
        if (uv.x < margin || uv.x > 1 - margin || uv.y < margin || uv.y > 1 - margin)
            return std::nullopt;
        return (uvTransform * uv) * texels.texelsPerUv;
    }
};

struct FootprintReference {
    ImageData display; // 8-bit sRGB RGBA, the exact filter's result (background elsewhere)
    std::vector<ImageData> masks; // per plane: 255 where all four corners are on it and the
                                  // footprint is at most maxTexels texels
    std::vector<double> texels;   // per pixel: its footprint's area in texels (0 off the planes)
};

// `textures[i]` are the texels of the scene's mesh i (all `plane` meshes with rotate = 0).
inline FootprintReference exactFootprintImage(const Scene& scene, const Camera& camera,
                                              const std::vector<ref::PeriodicTexels>& textures,
                                              double maxTexels) {
    const uint32_t w = scene.output.width, h = scene.output.height;
    std::vector<GroundPlane> planes;
    for (size_t i = 0; i < scene.meshes.size(); ++i) {
        const MeshInstance& m = scene.meshes[i];
        planes.push_back(
            {glm::dvec3(m.translate), glm::dvec3(m.scale), uvTransformOf(m.material), textures[i]});
    }
    FootprintReference out;
    out.display = ImageData::make(w, h, 4, PixelType::U8, ColorSpace::SRGB);
    for (size_t i = 0; i < planes.size(); ++i)
        out.masks.push_back(ImageData::make(w, h, 1, PixelType::U8, ColorSpace::Linear));
    std::fill(out.display.bytes.begin(), out.display.bytes.end(), std::byte{0});
    out.texels.assign(size_t(w) * h, 0.0);
    // Corner rays' hits with the ground, shared by neighbouring pixels.
    std::vector<std::optional<glm::dvec3>> hits(size_t(w + 1) * (h + 1));
    for (uint32_t y = 0; y <= h; ++y)
        for (uint32_t x = 0; x <= w; ++x) {
            glm::dvec3 o, d;
            cornerRay(camera, w, h, x, y, o, d);
            const double groundY = planes.empty() ? 0.0 : planes[0].translate.y;
            const double t = (groundY - o.y) / d.y;
            if (d.y < 0 && t > 0 && t < camera.far) hits[size_t(y) * (w + 1) + x] = o + t * d;
        }
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const size_t c[4] = {size_t(y) * (w + 1) + x, size_t(y) * (w + 1) + x + 1,
                                 size_t(y + 1) * (w + 1) + x + 1, size_t(y + 1) * (w + 1) + x};
            for (size_t pi = 0; pi < planes.size(); ++pi) {
                glm::dvec2 quad[4];
                bool inside = true;
                for (int k = 0; k < 4 && inside; ++k) {
                    const auto p =
                        hits[c[k]] ? planes[pi].texelAt(*hits[c[k]], 1e-3) : std::nullopt;
                    inside = p.has_value();
                    if (inside) quad[k] = *p;
                }
                const double area = inside ? ref::polygonArea(quad) : 0.0;
                if (!inside || area > maxTexels) continue;
                out.texels[size_t(y) * w + x] = area;
                const glm::dvec3 linear = ref::polygonAverage(planes[pi].texels, quad);
                uint8_t* px = out.display.data<uint8_t>() + (size_t(y) * w + x) * 4;
                for (int k = 0; k < 3; ++k)
                    px[k] = uint8_t(std::lround(
                        std::clamp(linearToSrgb(float(linear[k])), 0.0f, 1.0f) * 255.0f));
                px[3] = 255;
                out.masks[pi].data<uint8_t>()[size_t(y) * w + x] = 255;
            }
        }
    return out;
}

} // namespace texel::test
