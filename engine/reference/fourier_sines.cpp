#include "engine/reference/fourier_sines.h"

#include <cmath>
#include <numbers>

namespace texel::ref {

double sumOfSines(const SumOfSines& s, glm::dvec3 q) {
    double t = s.offset;
    for (const SineWave& w : s.waves)
        t += w.amplitude * std::sin(2.0 * std::numbers::pi * glm::dot(w.frequency, q) + w.phase);
    return t;
}

glm::dvec3 sumOfSinesGradient(const SumOfSines& s, glm::dvec3 q) {
    glm::dvec3 g(0.0);
    for (const SineWave& w : s.waves) {
        const double x = 2.0 * std::numbers::pi * glm::dot(w.frequency, q) + w.phase;
        g += 2.0 * std::numbers::pi * w.amplitude * std::cos(x) * w.frequency;
    }
    return g;
}

} // namespace texel::ref
