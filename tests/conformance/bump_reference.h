#pragma once
// CPU reference for bump mapping, written from the lecture's formula and the documented
// definitions (docs/scene.md, "bump"), not from the shader: only the height functions' VALUES
// h(s) and the shapes' POSITIONS P(u, v) are written here; every derivative (Pu, Pv, Fu, Fv) is
// a central difference in double precision, so a wrong analytic derivative, a missing chain-rule
// factor (uv_scale, the 2 pi of phi) or a wrong length of Pu, Pv on the GPU cannot be mirrored.
#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

namespace texel::test::bump {

using dvec2 = glm::dvec2;
using dvec3 = glm::dvec3;

constexpr double kPi = 3.14159265358979323846;

inline double smoothstep(double e0, double e1, double x) {
    const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}
inline double frac(double x) {
    return x - std::floor(x);
}

// h(s) in [0, 1], period 1 per axis of the tiled coordinate s = uv_scale * uv.
inline double height(const std::string& name, dvec2 s) {
    if (name == "sine") return 0.5 * (1.0 + std::sin(2 * kPi * s.x) * std::sin(2 * kPi * s.y));
    if (name == "dome") {
        const dvec2 d(frac(s.x) - 0.5, frac(s.y) - 0.5);
        const double r2 = 4.0 * glm::dot(d, d);
        return r2 < 1.0 ? (1.0 - r2) * (1.0 - r2) : 0.0;
    }
    // box
    auto b = [](double x) { return smoothstep(0.2, 0.3, x) - smoothstep(0.7, 0.8, x); };
    return b(frac(s.x)) * b(frac(s.y));
}

// A parametric surface at its built-in default size (engine/mesh/shapes.h): its points and
// unit outward normals.
struct Surface {
    std::function<dvec3(dvec2 uv)> point, normal;
};

inline Surface plane() {
    return {[](dvec2 uv) { return 2.0 * dvec3(uv.x - 0.5, 0.0, uv.y - 0.5); },
            [](dvec2) { return dvec3(0, 1, 0); }};
}
inline Surface sphere() {
    auto p = [](dvec2 uv) {
        const double phi = 2 * kPi * (uv.x - 0.5), theta = kPi * uv.y;
        return dvec3(std::sin(theta) * std::sin(phi), std::cos(theta),
                     std::sin(theta) * std::cos(phi));
    };
    return {p, p};
}

struct Normals {
    dvec3 lecture; // the lecture's N~ (F small), oriented outward, unit
    dvec3 exact;   // (P + F N)_u x (P + F N)_v, the displaced surface's true normal, unit
    dvec3 flipped; // N~ with the perturbation's sign reversed (the wrong-sign convention), unit
};

struct HeightField {
    std::string name;
    dvec2 uvScale{1, 1};
    double scale = 0.02, bias = 0.0; // F = scale * (h + bias)
    std::function<double(dvec2 s)> h; // overrides `name` (e.g. a sampled image) when set
    double at(dvec2 uv) const {
        const dvec2 s = uv * uvScale;
        return scale * ((h ? h(s) : height(name, s)) + bias);
    }
};

// Object-space normals at (u, v).
inline Normals normalsAt(const Surface& surface, const HeightField& f, dvec2 uv) {
    const double e = 1e-6;
    const dvec2 du(e, 0), dv(0, e);
    const auto& p = surface.point;
    const dvec3 pu = (p(uv + du) - p(uv - du)) / (2 * e);
    const dvec3 pv = (p(uv + dv) - p(uv - dv)) / (2 * e);
    const double fu = (f.at(uv + du) - f.at(uv - du)) / (2 * e);
    const double fv = (f.at(uv + dv) - f.at(uv - dv)) / (2 * e);
    const dvec3 n = surface.normal(uv);
    // "新表面法向量计算": N~ = Pu x Pv + Fu (N x Pv) + Fv (Pu x N); Pu x Pv points inwards
    // for the texel shapes, so orient by its side of N.
    const dvec3 base = glm::cross(pu, pv);
    const double side = glm::dot(base, n) < 0 ? -1.0 : 1.0;
    const dvec3 tilt = fu * glm::cross(n, pv) + fv * glm::cross(pu, n);
    Normals out;
    out.lecture = glm::normalize(side * (base + tilt));
    out.flipped = glm::normalize(side * (base - tilt));
    // The displaced surface P + F N itself, differentiated (keeps the F Nu, F Nv terms).
    auto displaced = [&](dvec2 w) { return p(w) + f.at(w) * surface.normal(w); };
    const dvec3 exact = glm::cross((displaced(uv + du) - displaced(uv - du)) / (2 * e),
                                   (displaced(uv + dv) - displaced(uv - dv)) / (2 * e));
    out.exact = glm::normalize(side * exact);
    return out;
}

} // namespace texel::test::bump
