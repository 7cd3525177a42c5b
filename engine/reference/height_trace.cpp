#include "engine/reference/height_trace.h"

#include "engine/core/error.h"

#include <algorithm>
#include <cmath>

namespace texel::ref {
namespace {

constexpr double kPi = 3.14159265358979323846;

double smoothstep(double e0, double e1, double x) {
    const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

// The box field's profile across a tile: up on [0.2, 0.3], down on [0.7, 0.8].
double boxProfile(double x) {
    return smoothstep(0.2, 0.3, x) - smoothstep(0.7, 0.8, x);
}

double fract(double x) {
    return x - std::floor(x);
}

// How far the ray moves in s per unit of t, from the surface's own s(x, z) (affine in every
// use, so a difference over one unit of x and z is exact).
double sPerT(const HeightSurface& surface, glm::dvec3 origin, glm::dvec3 direction) {
    const glm::dvec2 a = surface.sFromXZ({origin.x, origin.z});
    const glm::dvec2 b = surface.sFromXZ({origin.x + direction.x, origin.z + direction.z});
    return glm::length(b - a);
}

// The march step along t: an eighth of the smallest feature in s, and as fine in y (a steep
// wall crosses the slab in little s).
double marchStep(const HeightSurface& surface, glm::dvec3 origin, glm::dvec3 direction) {
    const double perT = sPerT(surface, origin, direction);
    const double inS = perT > 0.0 ? surface.featureS / 8.0 / perT : 1e30;
    const double slab = std::max(surface.top() - surface.bottom(), 1e-12);
    const double inY = std::abs(direction.y) > 0.0 ? slab / 1024.0 / std::abs(direction.y) : 1e30;
    return std::min(inS, inY);
}

} // namespace

HeightFunction builtinHeight(const std::string& name) {
    if (name == "sine")
        return [](glm::dvec2 s) {
            return 0.5 * (1.0 + std::sin(2.0 * kPi * s.x) * std::sin(2.0 * kPi * s.y));
        };
    if (name == "dome")
        return [](glm::dvec2 s) {
            const glm::dvec2 d(fract(s.x) - 0.5, fract(s.y) - 0.5);
            const double r2 = 4.0 * glm::dot(d, d);
            return r2 < 1.0 ? (1.0 - r2) * (1.0 - r2) : 0.0;
        };
    if (name == "box")
        return [](glm::dvec2 s) { return boxProfile(fract(s.x)) * boxProfile(fract(s.y)); };
    throw Error("ref::builtinHeight: no field '" + name + "'");
}

HeightFunction bilinearHeight(std::vector<float> texels, int width, int height) {
    if (width <= 0 || height <= 0 || texels.size() != size_t(width) * size_t(height))
        throw Error("ref::bilinearHeight: texel count does not match the size");
    return [texels = std::move(texels), width, height](glm::dvec2 s) {
        // Texel centres at (i + 1/2) / w: x = s w - 1/2 is in texel units from centre 0.
        const double x = s.x * width - 0.5, y = s.y * height - 0.5;
        const double x0 = std::floor(x), y0 = std::floor(y);
        const double fx = x - x0, fy = y - y0;
        auto at = [&](double i, double j) {
            const int ii = int(((long long)i % width + width) % width);
            const int jj = int(((long long)j % height + height) % height);
            return double(texels[size_t(jj) * width + ii]);
        };
        const double top = at(x0, y0) * (1 - fx) + at(x0 + 1, y0) * fx;
        const double bottom = at(x0, y0 + 1) * (1 - fx) + at(x0 + 1, y0 + 1) * fx;
        return top * (1 - fy) + bottom * fy;
    };
}

std::optional<HeightHit> traceHeight(const HeightSurface& surface, glm::dvec3 origin,
                                     glm::dvec3 direction, double maxT) {
    const double top = surface.top(), bottom = surface.bottom();
    if (origin.y > top && direction.y >= 0.0) return std::nullopt;
    double t0 = origin.y > top ? (top - origin.y) / direction.y : 0.0;
    double t1 = direction.y < 0.0 ? (bottom - origin.y) / direction.y : maxT;
    t1 = std::min(t1, maxT);
    if (t0 > t1) return std::nullopt;
    // Above the surface: f > 0; the hit is the first f <= 0.
    auto f = [&](double t) {
        const glm::dvec3 p = origin + t * direction;
        return p.y - surface.at({p.x, p.z});
    };
    const double step = marchStep(surface, origin, direction);
    double prev = t0;
    if (f(prev) <= 0.0) {
        // Entering at the top exactly where the field reaches it (h = 1): a hit there; starting
        // inside the relief: nothing to see.
        if (origin.y < top) return std::nullopt;
        HeightHit hit;
        hit.t = t0;
        hit.position = origin + t0 * direction;
        hit.s = surface.sFromXZ({hit.position.x, hit.position.z});
        return hit;
    }
    for (double t = t0 + step;; t += step) {
        const double tt = std::min(t, t1);
        // At the slab's bottom the ray is at or under the field (h >= 0): a hit, whatever the
        // round-off of f says there (a field flat at h = 0 makes f(t1) = +-1e-17).
        const bool bottomReached = tt >= t1 && direction.y < 0.0 && t1 < maxT;
        if (f(tt) <= 0.0 || bottomReached) {
            double lo = prev, hi = tt; // f(lo) > 0 >= f(hi)
            for (int i = 0; i < 80 && hi - lo > 1e-15 * std::max(1.0, hi); ++i) {
                const double mid = 0.5 * (lo + hi);
                (f(mid) > 0.0 ? lo : hi) = mid;
            }
            HeightHit hit;
            hit.t = hi;
            hit.position = origin + hi * direction;
            hit.s = surface.sFromXZ({hit.position.x, hit.position.z});
            return hit;
        }
        if (tt >= t1) return std::nullopt;
        prev = tt;
    }
}

bool heightOccluded(const HeightSurface& surface, glm::dvec3 position, glm::dvec3 toLight) {
    if (toLight.y <= 0.0) return true; // the light is below the plane
    const double top = surface.top();
    const double step = marchStep(surface, position, toLight);
    const double tEnd = (top - position.y) / toLight.y;
    // A hair above the start, so the surface it starts on does not count; the hair is far below
    // the march step and any error the tests measure.
    for (double t = 1e-4 * step; t < tEnd; t += step) {
        const glm::dvec3 p = position + t * toLight;
        if (p.y < surface.at({p.x, p.z}) - 1e-12) return true;
    }
    return false;
}

} // namespace texel::ref
