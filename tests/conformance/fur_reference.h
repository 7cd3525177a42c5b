#pragma once
// Independent CPU references for the fur technique (passes/fur), from its documented model
// rather than its shaders: the expected coverage of one shell from the strand statistics
// (every cell holds one disc whose radius tapers with height and whose length is uniform in
// [1 - variation, 1]; where in the cell the disc sits does not change its area), and the
// Kajiya-Kay terms for a strand tangent, light and eye.
#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace texel::test {

struct FurStrandModel {
    double thickness = 0.7, taper = 0.8, variation = 0.3;
};

// Mean and variance over cells of the area (in cell areas) that the strands cover at
// height h (fraction of fur_length): E over xi ~ U[0, 1) of 1{L >= h} pi r^2,
// L = 1 - variation xi, r = thickness / 2 (1 - taper h / L). Midpoint rule in xi.
struct CoverageStats {
    double mean = 0, variance = 0;
};
inline CoverageStats expectedShellCoverage(const FurStrandModel& m, double h) {
    const int n = 200000;
    double sum = 0, sum2 = 0;
    for (int i = 0; i < n; ++i) {
        const double xi = (i + 0.5) / n;
        const double len = 1.0 - m.variation * xi;
        if (h > len || len <= 0) continue;
        const double r = 0.5 * m.thickness * (1.0 - m.taper * h / len);
        const double a = M_PI * r * r;
        sum += a;
        sum2 += a * a;
    }
    const double mean = sum / n;
    return {mean, sum2 / n - mean * mean};
}

// Kajiya & Kay 1989 with unit tangent t and unit l, e toward the light and the eye: the
// diffuse factor sin(t, l) and the specular cosine between e and the cone t.r = -t.l that a
// thin mirror cylinder reflects the light into, cos(theta_e - (pi - theta_l)).
inline double kajiyaKayDiffuse(glm::dvec3 t, glm::dvec3 l) {
    const double c = glm::dot(t, l);
    return std::sqrt(std::max(0.0, 1.0 - c * c));
}
inline double kajiyaKaySpecular(glm::dvec3 t, glm::dvec3 l, glm::dvec3 e, double shininess) {
    const double thetaL = std::acos(std::clamp(glm::dot(t, l), -1.0, 1.0));
    const double thetaE = std::acos(std::clamp(glm::dot(t, e), -1.0, 1.0));
    return std::pow(std::max(0.0, std::cos(thetaE - (M_PI - thetaL))), shininess);
}

} // namespace texel::test
