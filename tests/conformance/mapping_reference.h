#pragma once
// The CPU reference image of a projection-mapped mesh: per pixel, ray-cast the mesh instance,
// take the object-space hit into the material's projection frame, compute (u, v) with
// engine/reference/mapping.h and sample the texture with the independent bilinear filter.
// Pixels where the comparison says nothing about mapping are masked out: silhouettes, the
// projection axis (u undefined) and the cube's face edges (the coordinate jumps).
#include "engine/reference/mapping.h"
#include "engine/reference/sampling.h"
#include "tests/conformance/mapping_raycast.h"

#include <algorithm>
#include <string>

namespace texel::test {

inline ref::MapMode mapModeOf(Mapping m) {
    switch (m) {
    case Mapping::UV:
        return ref::MapMode::UV;
    case Mapping::Planar:
        return ref::MapMode::Planar;
    case Mapping::Cylindrical:
        return ref::MapMode::Cylindrical;
    case Mapping::Spherical:
        return ref::MapMode::Spherical;
    case Mapping::Cube:
        return ref::MapMode::Cube;
    case Mapping::Triplanar:
        return ref::MapMode::Triplanar;
    }
    return ref::MapMode::UV;
}

struct ProjectionReference {
    ImageData image; // 8-bit sRGB, flat-lit texture colour (ambient 1, no lights)
    ImageData mask;  // 255 where the pixel is compared
    uint64_t compared = 0;
};

// `linearTexture` is the material's texture as linear float RGBA; the scene's first mesh is
// `mesh` with its transform and material.
inline ProjectionReference projectionReference(const Mesh& mesh, const Scene& scene,
                                               const ImageData& linearTexture, uint32_t w,
                                               uint32_t h) {
    const MeshInstance& instance = scene.meshes.at(0);
    const Material& m = instance.material;
    const ref::MapMode mode = mapModeOf(m.mapping);
    const bool lecture = m.inverse == MappingInverse::Lecture;
    const std::vector<Hit> hits =
        MeshRaycaster(mesh, instance.transform()).castImage(scene.camera, w, h);
    const ref::Frame frame = ref::makeFrame(glm::dvec3(m.projectionAxis),
                                            glm::dvec3(m.projectionCenter), m.projectionScale);

    ProjectionReference out{ImageData::make(w, h, 4, PixelType::U8, ColorSpace::SRGB),
                            ImageData::make(w, h, 1, PixelType::U8, ColorSpace::Linear), 0};
    auto sample = [&](glm::dvec2 uv) {
        return glm::dvec3(sampleBilinear(linearTexture, glm::vec2(uv), Wrap::Repeat));
    };
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const Hit& hit = hits[y * w + x];
            glm::dvec3 color(0);
            bool compare = interiorPixel(hits, w, h, x, y);
            if (hit.hit) {
                const glm::dvec3 q = frame.point(hit.position);
                if (mode == ref::MapMode::Triplanar) {
                    const ref::TriplanarSample t =
                        ref::triplanar(q, frame.direction(hit.normal), m.triplanarSharpness);
                    for (int i = 0; i < 3; ++i)
                        color += t.weight[i] * sample(t.uv[i]);
                } else {
                    color = sample(ref::textureCoordinate(mode, lecture, q));
                }
                // Where the coordinate is discontinuous or singular, a 1e-6 difference in the
                // interpolated position flips the result.
                const double rho =
                    std::hypot(q.x, q.y) / (mode == ref::MapMode::Spherical ? glm::length(q) : 1.0);
                if ((mode == ref::MapMode::Cylindrical || mode == ref::MapMode::Spherical) &&
                    rho < 0.01)
                    compare = false;
                if (mode == ref::MapMode::Cube) {
                    glm::dvec3 a = glm::abs(q);
                    std::sort(&a[0], &a[0] + 3);
                    if (a[2] - a[1] < 1e-3 * a[2]) compare = false;
                }
            }
            storeSrgb(out.image, x, y, color);
            out.mask.data<uint8_t>()[y * w + x] = compare ? 255 : 0;
            out.compared += compare;
        }
    return out;
}

} // namespace texel::test
