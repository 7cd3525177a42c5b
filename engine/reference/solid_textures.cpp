#include "engine/reference/solid_textures.h"

#include "engine/reference/mapping_textures.h"
#include "engine/reference/noise2d.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace texel::ref {
namespace {

glm::dvec3 srgb(double r, double g, double b) {
    return {srgbByteToLinear(r), srgbByteToLinear(g), srgbByteToLinear(b)};
}

glm::dvec3 srgb(glm::dvec3 codes) {
    return srgb(codes.r, codes.g, codes.b);
}

// The grain noise's lattice coordinates per unit of q: stretched along the y axis.
glm::dvec3 grainFrequency(const SolidParams& p) {
    const double f = p.woodGrainFrequency;
    return {f, f / p.woodGrainStretch, f};
}

} // namespace

glm::dvec3 solidTexture(const std::string& name, glm::dvec3 q, const SolidParams& p) {
    const double amplitude = fbmAmplitude(p.noise);
    const glm::dvec3 n = q * p.frequency; // the noise's lattice coordinates
    if (name == "noise") return glm::dvec3(0.5 + 0.5 * gradientNoise(n, p.noise.seed).value);
    if (name == "value-noise") return glm::dvec3(0.5 + 0.5 * valueNoise(n, p.noise.seed).value);
    if (name == "noise2d")
        return glm::dvec3(0.5 + 0.5 * gradientNoise2d(glm::dvec2(n), p.noise.seed).value);
    if (name == "fbm") return glm::dvec3(0.5 + 0.5 * fbm(n, p.noise).value / amplitude);
    if (name == "turbulence") return glm::dvec3(turbulence(n, p.noise).value / amplitude);
    if (name == "wood") {
        // Rings: the distance from the y axis in rings, shifted by fBm (in rings).
        const double r =
            p.woodRings * std::hypot(q.x, q.z) + p.woodTurbulence * fbm(n, p.noise).value;
        const double ring =
            std::pow(0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * r), p.woodSharpness);
        const double grain = gradientNoise(q * grainFrequency(p), p.noise.seed + 101u).value;
        const double dark = std::clamp(ring + p.woodGrain * grain, 0.0, 1.0);
        return glm::mix(srgb(p.woodLight), srgb(p.woodDark), dark);
    }
    if (name == "marble") {
        const double phase =
            p.marbleFrequency * q.x + p.marbleTurbulence * turbulence(n, p.noise).value / amplitude;
        const double t = 0.5 + 0.5 * std::sin(2.0 * std::numbers::pi * phase);
        return glm::mix(srgb(58, 62, 78), srgb(236, 234, 228), std::pow(t, 0.3));
    }
    if (name == "checker3d") {
        // Cubes of side 1 / frequency; the one at the origin light (the 2D checker's greys).
        const double parity = std::floor(n.x) + std::floor(n.y) + std::floor(n.z);
        const bool light = std::fmod(std::abs(parity), 2.0) == 0.0;
        return light ? srgb(230, 230, 230) : srgb(40, 40, 40);
    }
    throw std::invalid_argument("not a solid texture: " + name);
}

NoiseSample solidHeight(const std::string& name, glm::dvec3 q, const SolidParams& p) {
    constexpr double pi = std::numbers::pi;
    const double amplitude = fbmAmplitude(p.noise);
    const double f = p.frequency;
    const glm::dvec3 n = q * f;
    auto scaled = [&](NoiseSample s, double a, double b, double d) { // a + b s.value, d s.grad
        return NoiseSample{a + b * s.value, d * s.gradient};
    };
    if (name == "noise") return scaled(gradientNoise(n, p.noise.seed), 0.5, 0.5, 0.5 * f);
    if (name == "value-noise") return scaled(valueNoise(n, p.noise.seed), 0.5, 0.5, 0.5 * f);
    if (name == "noise2d") {
        const NoiseSample2d s = gradientNoise2d(glm::dvec2(n), p.noise.seed);
        return {0.5 + 0.5 * s.value, 0.5 * f * glm::dvec3(s.gradient, 0.0)};
    }
    if (name == "fbm") {
        const NoiseSample s = fbm(n, p.noise);
        return scaled(s, 0.5, 0.5 / amplitude, 0.5 * f / amplitude);
    }
    if (name == "turbulence") {
        const NoiseSample s = turbulence(n, p.noise);
        return scaled(s, 0.0, 1.0 / amplitude, f / amplitude);
    }
    if (name == "wood") {
        const NoiseSample s = fbm(n, p.noise);
        const double axis = std::hypot(q.x, q.z);
        const double r = p.woodRings * axis + p.woodTurbulence * s.value;
        const glm::dvec3 dr = p.woodRings * glm::dvec3(q.x, 0, q.z) / std::max(axis, 1e-12) +
                              p.woodTurbulence * f * s.gradient;
        const double c = 0.5 - 0.5 * std::cos(2 * pi * r);
        const double ring = std::pow(c, p.woodSharpness);
        const double dring =
            p.woodSharpness * std::pow(c, p.woodSharpness - 1) * pi * std::sin(2 * pi * r);
        const glm::dvec3 stretch = grainFrequency(p);
        const NoiseSample g = gradientNoise(q * stretch, p.noise.seed + 101u);
        const double dark = ring + p.woodGrain * g.value;
        if (dark <= 0.0 || dark >= 1.0) return {std::clamp(dark, 0.0, 1.0), glm::dvec3(0.0)};
        return {dark, dring * dr + p.woodGrain * stretch * g.gradient};
    }
    if (name == "marble") {
        const NoiseSample s = turbulence(n, p.noise);
        const double phase = p.marbleFrequency * q.x + p.marbleTurbulence * s.value / amplitude;
        const glm::dvec3 dphase =
            glm::dvec3(p.marbleFrequency, 0, 0) + p.marbleTurbulence * f / amplitude * s.gradient;
        return {0.5 + 0.5 * std::sin(2 * pi * phase), pi * std::cos(2 * pi * phase) * dphase};
    }
    throw std::invalid_argument("not a solid texture: " + name);
}

} // namespace texel::ref
