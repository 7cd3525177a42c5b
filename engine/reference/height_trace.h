#pragma once
// CPU reference for parallax and relief mapping: the exact intersection of a ray with a height
// field over a plane, y = H(x, z), and whether a point on it is shadowed by the field. Written
// from the geometry alone (a surface displaced along +y), not from any shader: the ray is
// marched in steps much finer than the field's features, and the first sign change of
// ray.y - H is bisected to convergence (double precision), so a thin ridge between two samples
// of a coarse march — the error every GPU variant is measured for — is not missed here.
//
// The height surfaces a test needs are built from the documented fields (the tiled built-in
// functions, or an image read as the bilinear surface through its texel centres, repeating),
// independently of shaders/common/height_fields.glsl.
#include <glm/glm.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace texel::ref {

// h(s) in [0, 1] over the tiled coordinate s (period 1 for the functions; one image per unit).
using HeightFunction = std::function<double(glm::dvec2 s)>;

// The documented built-in fields (docs/scene.md, "height"): sine, dome, box.
HeightFunction builtinHeight(const std::string& name);

// An image's exact bilinear surface: texel (i, j) holds h at s = ((i + 1/2) / w, (j + 1/2) / h)
// (j = 0 the top row, v = 0), bilinear in between, wrapping around (repeat).
HeightFunction bilinearHeight(std::vector<float> texels, int width, int height);

// The displaced plane y = H(x, z): H = scale * (h(s) + bias), s = sFromXZ(x, z).
struct HeightSurface {
    HeightFunction h;
    double scale = 0.0, bias = 0.0;
    std::function<glm::dvec2(glm::dvec2 xz)> sFromXZ;
    // The smallest feature to resolve, in units of s (the march step is a fraction of it,
    // converted along the ray).
    double featureS = 1.0 / 256.0;

    double at(glm::dvec2 xz) const { return scale * (h(sFromXZ(xz)) + bias); }
    double top() const { return scale * (1.0 + bias); }
    double bottom() const { return scale * bias; }
};

struct HeightHit {
    double t = 0.0;        // along the ray, origin + t * direction
    glm::dvec3 position{}; // on the surface
    glm::dvec2 s{};        // the field's coordinate there
};

// The first point where the ray (direction need not be unit) meets the surface from above,
// or nullopt when it passes the slab [bottom, top] without meeting it (or points away).
// `maxT` bounds the march (beyond it: no hit).
std::optional<HeightHit> traceHeight(const HeightSurface& surface, glm::dvec3 origin,
                                     glm::dvec3 direction, double maxT = 1e9);

// Whether the segment from `position` (on the surface) toward a light in direction `toLight`
// (unit, pointing at the light; y > 0 to leave the slab) passes below the surface before it
// leaves the slab's top: the field shadows itself there. Points a hair above the start so the
// surface it starts on does not count.
bool heightOccluded(const HeightSurface& surface, glm::dvec3 position, glm::dvec3 toLight);

} // namespace texel::ref
