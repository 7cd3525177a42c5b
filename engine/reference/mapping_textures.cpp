#include "engine/reference/mapping_textures.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace texel::ref {
namespace {

// Integral over [0, x] of s(t) = +1 on [2k, 2k+1), -1 on [2k+1, 2k+2).
double squareWaveIntegral(double x) {
    const double r = x - 2.0 * std::floor(x / 2.0);
    return r < 1.0 ? r : 2.0 - r;
}

// Mean of the square wave over the box [x - w/2, x + w/2]; the point value when w is ~0.
double squareWaveMean(double x, double w) {
    if (w < 1e-9) return (x - 2.0 * std::floor(x / 2.0)) < 1.0 ? 1.0 : -1.0;
    return (squareWaveIntegral(x + w / 2) - squareWaveIntegral(x - w / 2)) / w;
}

// Integral over [0, x] of the indicator [fract(t) < width].
double lineIntegral(double x, double width) {
    const double k = std::floor(x);
    return k * width + std::min(x - k, width);
}

double lineMean(double x, double w, double width) {
    if (w < 1e-9) return (x - std::floor(x)) < width ? 1.0 : 0.0;
    return (lineIntegral(x + w / 2, width) - lineIntegral(x - w / 2, width)) / w;
}

glm::dvec3 srgb(double r, double g, double b) {
    return {srgbByteToLinear(r), srgbByteToLinear(g), srgbByteToLinear(b)};
}

double gridCoverage(glm::dvec2 uv, glm::dvec2 w, double width) {
    const double ax = lineMean(uv.x * 8, w.x * 8, width), ay = lineMean(uv.y * 8, w.y * 8, width);
    return 1 - (1 - ax) * (1 - ay);
}

} // namespace

double srgbByteToLinear(double byte) {
    const double c = byte / 255.0;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

glm::dvec2 footprintWidth(glm::dvec2 dx, glm::dvec2 dy) {
    return glm::abs(dx) + glm::abs(dy);
}

glm::dvec3 functionTexture(const std::string& name, glm::dvec2 uv, glm::dvec2 w) {
    if (name == "white") return {1, 1, 1};
    if (name == "checker") {
        const double light =
            0.5 + 0.5 * squareWaveMean(uv.x * 8, w.x * 8) * squareWaveMean(uv.y * 8, w.y * 8);
        return glm::mix(srgb(40, 40, 40), srgb(230, 230, 230), light);
    }
    if (name == "stripes")
        return glm::mix(srgb(200, 60, 40), srgb(240, 210, 120),
                        0.5 + 0.5 * squareWaveMean(uv.x * 16, w.x * 16));
    if (name == "grid")
        return glm::mix(srgb(220, 220, 220), srgb(30, 30, 30), gridCoverage(uv, w, 1.0 / 32));
    if (name == "uv-grid") {
        const glm::dvec2 f = uv - glm::floor(uv);
        glm::dvec3 base = srgb(40 + 200 * f.x, 40 + 200 * f.y, f.x < 0.5 ? 200 : 60);
        if (f.x < 0.125 && f.y < 0.125 && std::abs(f.x - f.y) < 4.0 / 512) base = glm::dvec3(0);
        return glm::mix(base, glm::dvec3(1), gridCoverage(uv, w, 3.0 / 64));
    }
    throw std::invalid_argument("not a function texture: " + name);
}

} // namespace texel::ref
