#include "engine/reference/solid_textures.h"

#include "engine/reference/mapping_textures.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace texel::ref {
namespace {

glm::dvec3 srgb(double r, double g, double b) {
    return {srgbByteToLinear(r), srgbByteToLinear(g), srgbByteToLinear(b)};
}

} // namespace

glm::dvec3 solidTexture(const std::string& name, glm::dvec3 q, const SolidParams& p) {
    const double amplitude = fbmAmplitude(p.noise);
    const glm::dvec3 n = q * p.frequency; // the noise's lattice coordinates
    if (name == "noise") return glm::dvec3(0.5 + 0.5 * gradientNoise(n, p.noise.seed).value);
    if (name == "fbm") return glm::dvec3(0.5 + 0.5 * fbm(n, p.noise).value / amplitude);
    if (name == "turbulence") return glm::dvec3(turbulence(n, p.noise).value / amplitude);
    if (name == "wood") {
        // Rings: the distance from the y axis in rings, shifted by fBm (in rings).
        const double r =
            p.woodRings * std::hypot(q.x, q.z) + p.woodTurbulence * fbm(n, p.noise).value;
        const double ring =
            std::pow(0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * r), p.woodSharpness);
        const double grain =
            gradientNoise(q * glm::dvec3(48.0, 3.0, 48.0), p.noise.seed + 101u).value;
        const double dark = std::clamp(ring + p.woodGrain * grain, 0.0, 1.0);
        return glm::mix(srgb(224, 176, 118), srgb(128, 72, 34), dark);
    }
    if (name == "marble") {
        const double phase =
            p.marbleFrequency * q.x + p.marbleTurbulence * turbulence(n, p.noise).value / amplitude;
        const double t = 0.5 + 0.5 * std::sin(2.0 * std::numbers::pi * phase);
        return glm::mix(srgb(58, 62, 78), srgb(236, 234, 228), std::pow(t, 0.3));
    }
    throw std::invalid_argument("not a solid texture: " + name);
}

} // namespace texel::ref
