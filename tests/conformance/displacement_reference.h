#pragma once
// CPU reference for displacement, written from the documented definitions (docs/scene.md,
// "displacement"; engine/mesh/shapes.h), not from the shaders: the displaced surface
// P~ = P + F(u, v) N of the built-in shapes, and a ray march of it for silhouettes and shadows.
// The height values and the plane and sphere come from bump_reference.h (also independent).
#include "tests/conformance/bump_reference.h"
#include "tests/conformance/camera_rays.h"

#include <glm/glm.hpp>

#include <cmath>
#include <optional>

namespace texel::test::displace {

using bump::dvec2;
using bump::dvec3;
using bump::kPi;

// Torus, R = 0.7, r = 0.3, theta = 2 pi v:
//   P = ((R + r cos th) sin phi, -r sin th, (R + r cos th) cos phi), N = (cos th sin phi,
//   -sin th, cos th cos phi).
inline bump::Surface torus() {
    auto frame = [](dvec2 uv, bool normal) {
        const double phi = 2 * kPi * (uv.x - 0.5), theta = 2 * kPi * uv.y;
        const dvec3 around(std::sin(phi), 0.0, std::cos(phi));
        if (normal) return std::cos(theta) * around - dvec3(0, std::sin(theta), 0);
        return (0.7 + 0.3 * std::cos(theta)) * around - dvec3(0, 0.3 * std::sin(theta), 0);
    };
    return {[=](dvec2 uv) { return frame(uv, false); }, [=](dvec2 uv) { return frame(uv, true); }};
}

inline dvec3 displaced(const bump::Surface& s, const bump::HeightField& f, dvec2 uv) {
    return s.point(uv) + f.at(uv) * s.normal(uv);
}

// The first t in [t, tEnd] where `inside` (signed, <= 0 inside) turns non-positive, marched in
// steps of `step` and bisected to convergence between the last two samples.
template <class Inside>
std::optional<double> marchInto(const Inside& inside, glm::dvec3 origin, glm::dvec3 dir, double t,
                                double tEnd, double step) {
    double prev = t;
    for (; t <= tEnd; t += step) {
        if (inside(origin + t * dir) <= 0) {
            double lo = prev, hi = t;
            for (int i = 0; i < 40; ++i) {
                const double mid = 0.5 * (lo + hi);
                (inside(origin + mid * dir) <= 0 ? hi : lo) = mid;
            }
            return hi;
        }
        prev = t;
    }
    return std::nullopt;
}

// The sphere's and the cylinder's phi = atan2(x, z) as u = phi / 2 pi + 1/2 (engine/mesh/shapes.h).
inline double aroundU(glm::dvec3 d) {
    return std::atan2(d.x, d.z) / (2 * kPi) + 0.5;
}

// A unit sphere at `centre` displaced by f: radius 1 + F(u, v) in the direction d from the
// centre, whose parameters are those of the sphere's point d (theta = acos d.y, phi =
// atan2(d.x, d.z), u = phi / 2 pi + 1/2, v = theta / pi).
struct DisplacedSphere {
    glm::dvec3 centre{0.0};
    bump::HeightField field;
    double maxOffset() const {
        return std::abs(field.scale) * std::max(std::abs(field.bias), std::abs(1 + field.bias));
    }
    // The parameters (u, v) of the sphere's point in the direction of x from the centre.
    dvec2 uvAt(glm::dvec3 x) const {
        const dvec3 d = x - centre;
        const double r = glm::length(d);
        return {aroundU(d), std::acos(std::clamp(d.y / std::max(r, 1e-300), -1.0, 1.0)) / kPi};
    }
    // Signed: negative inside.
    double inside(glm::dvec3 x) const {
        const double r = glm::length(x - centre);
        if (r < 1e-12) return -1.0;
        return r - (1.0 + field.at(uvAt(x)));
    }
    // First hit along the ray (t > tMin): marched in steps of `step` inside the bounding sphere
    // of radius 1 + max |F|, then refined by bisection.
    std::optional<double> hit(glm::dvec3 origin, glm::dvec3 dir, double step = 1e-3,
                              double tMin = 1e-4) const {
        const double bound = 1.0 + maxOffset() + 1e-3;
        const dvec3 o = origin - centre;
        const double b = glm::dot(o, dir), c = glm::dot(o, o) - bound * bound;
        const double disc = b * b - c;
        if (disc < 0) return std::nullopt;
        const double t = std::max(tMin, -b - std::sqrt(disc));
        const double tEnd = -b + std::sqrt(disc);
        return marchInto([this](glm::dvec3 x) { return inside(x); }, origin, dir, t, tEnd, step);
    }
};

// The built-in torus (R = 0.7, r = 0.3, torus() above) displaced by f: tube radius 0.3 + F(u, v)
// about the centre circle, u from phi, v = theta / 2 pi with (|xz| - R, y) = |q| (cos theta,
// -sin theta).
struct DisplacedTorus {
    bump::HeightField field;
    double maxOffset() const {
        return std::abs(field.scale) * std::max(std::abs(field.bias), std::abs(1 + field.bias));
    }
    dvec2 uvAt(glm::dvec3 x) const {
        const glm::dvec2 q(std::hypot(x.x, x.z) - 0.7, x.y);
        const double v = std::atan2(-q.y, q.x) / (2 * kPi);
        return {aroundU(x), v < 0 ? v + 1 : v};
    }
    double inside(glm::dvec3 x) const {
        const glm::dvec2 q(std::hypot(x.x, x.z) - 0.7, x.y);
        return glm::length(q) - (0.3 + field.at(uvAt(x)));
    }
    // First hit along the ray: marched inside the bounding sphere of radius 1 + max |F|.
    std::optional<double> hit(glm::dvec3 origin, glm::dvec3 dir, double step = 1e-3) const {
        const double bound = 1.0 + maxOffset() + 1e-3;
        const double b = glm::dot(origin, dir), c = glm::dot(origin, origin) - bound * bound;
        const double disc = b * b - c;
        if (disc < 0) return std::nullopt;
        const double t = std::max(0.0, -b - std::sqrt(disc)), tEnd = -b + std::sqrt(disc);
        return marchInto([this](glm::dvec3 x) { return inside(x); }, origin, dir, t, tEnd, step);
    }
};

// The built-in cylinder's side (radius 1 around +Y, y in [-1, 1]: P = (sin phi, 1 - 2 v,
// cos phi)) displaced by f: radius 1 + F(u, v) at height y, u from phi, v = (1 - y) / 2; the
// solid ends at |y| = 1 (its caps not displaced: a ray is outside there).
struct DisplacedCylinder {
    bump::HeightField field;
    double maxOffset() const {
        return std::abs(field.scale) * std::max(std::abs(field.bias), std::abs(1 + field.bias));
    }
    dvec2 uvAt(glm::dvec3 x) const { return {aroundU(x), 0.5 - 0.5 * x.y}; }
    double inside(glm::dvec3 x) const {
        if (std::abs(x.y) > 1.0) return 1.0;
        return std::hypot(x.x, x.z) - (1.0 + field.at(uvAt(x)));
    }
    // First hit along the ray: marched inside the bounding cylinder of radius 1 + max |F|.
    std::optional<double> hit(glm::dvec3 origin, glm::dvec3 dir, double step = 1e-3) const {
        const double bound = 1.0 + maxOffset() + 1e-3;
        const glm::dvec2 o(origin.x, origin.z), e(dir.x, dir.z);
        const double a = glm::dot(e, e), b = glm::dot(o, e), c = glm::dot(o, o) - bound * bound;
        const double disc = b * b - a * c;
        if (a < 1e-18 || disc < 0) return std::nullopt;
        const double t = std::max(0.0, (-b - std::sqrt(disc)) / a);
        const double tEnd = (-b + std::sqrt(disc)) / a;
        return marchInto([this](glm::dvec3 x) { return inside(x); }, origin, dir, t, tEnd, step);
    }
};

} // namespace texel::test::displace
