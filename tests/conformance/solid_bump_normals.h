#pragma once
// A solid height's bump normals on the sphere against the lecture's formula (bump's height =
// "solid"; solid_texture_test, fourier_sines_test). At every interior pixel away from the poles
// the GPU's "normals" view is compared with N~ = Pu x Pv + Fu (N x Pv) + Fv (Pu x N)
// (bump_reference.h) for F = height_scale h(P), h the CPU's height at the rasterized (chordal)
// point the GPU evaluates, moved into the solid frame; its uv derivatives by central
// differences.
#include "engine/mesh/shapes.h"
#include "engine/scene/solid_texture.h"
#include "tests/conformance/bump_reference.h"
#include "tests/conformance/mapping_raycast.h"
#include "tests/conformance/plane_normals.h"

#include <cmath>
#include <functional>
#include <optional>
#include <vector>

namespace texel::test {

struct SolidBumpErrors {
    ErrorStats lecture; // degrees between the GPU's normal and N~
    ErrorStats flipped; // ... and N~ with the perturbation's sign flipped
    ErrorStats tilt;    // between N~ and the sphere's own normal
    uint64_t over = 0;  // pixels off N~ by more than 0.25 degrees
};

// `hdr`: the size^2 frame of mesh 0 of `scene`, a sphere scaled by `scale`; `height`: h at a
// point of the solid frame. With `gradient` (a height whose gradient is not its own derivative:
// a baked volume's central differences), h is linearized about each pixel's point q0, h(q0) +
// gradient(q0) . (q - q0), so its uv derivatives are that gradient . Pu, Pv.
inline SolidBumpErrors solidBumpErrors(const Scene& scene, const ImageData& hdr, uint32_t size,
                                       glm::dvec3 scale,
                                       const std::function<double(glm::dvec3)>& height,
                                       const std::function<glm::dvec3(glm::dvec3)>& gradient = {}) {
    const Material& m = scene.meshes[0].material;
    const glm::dmat4 toFrame = glm::inverse(glm::dmat4(solidFrameToObject(m)));
    const bump::Surface sphere = bump::sphere();
    const std::vector<Hit> hits = MeshRaycaster(makeSphere(), scene.meshes[0].transform())
                                      .castImage(scene.camera, size, size);
    SolidBumpErrors e;
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x) {
            const Hit& hit = hits[y * size + x];
            if (!interiorPixel(hits, size, size, x, y)) continue;
            if (std::abs(std::cos(bump::kPi * hit.uv.y)) > 0.95) continue; // the poles
            const std::optional<glm::dvec3> got = gpuNormal(hdr, x, y);
            if (!got) continue;
            // h near the hit as a function of uv, moved from the sphere to the rasterized
            // (chordal) point the GPU evaluates: its uv derivatives are grad h there . Pu, Pv.
            const glm::dvec3 offset = hit.position - sphere.point(hit.uv);
            bump::HeightField field{"solid", {1.0, 1.0}, m.params.number("height_scale"), 0.0};
            const glm::dvec3 q0(toFrame * glm::dvec4(hit.position, 1.0));
            const double h0 = gradient ? height(q0) : 0.0;
            const glm::dvec3 g0 = gradient ? gradient(q0) : glm::dvec3(0.0);
            field.h = [&](glm::dvec2 uv) {
                const glm::dvec3 p = sphere.point(uv) + offset;
                const glm::dvec3 q(toFrame * glm::dvec4(p, 1.0));
                return gradient ? h0 + glm::dot(g0, q - q0) : height(q);
            };
            const bump::Normals want = bump::normalsAt(sphere, field, hit.uv);
            const double off = degreesBetween(*got, toWorld(want.lecture, scale));
            e.lecture.add(off);
            e.over += off > 0.25;
            e.flipped.add(degreesBetween(*got, toWorld(want.flipped, scale)));
            e.tilt.add(degreesBetween(toWorld(want.lecture, scale),
                                      toWorld(sphere.normal(hit.uv), scale)));
        }
    return e;
}

} // namespace texel::test
