#pragma once
// CPU reference of Gardner's sum of sinusoids (texture = "sines"; GPU: shaders/common/
// fourier_sines.glsl), in double: t(q) = t_0 + sum_i a_i sin(2 pi f_i . q + phi_i) and its
// gradient sum_i 2 pi a_i cos(2 pi f_i . q + phi_i) f_i, at a point q already in the solid frame.
#include <glm/glm.hpp>

#include <vector>

namespace texel::ref {

struct SineWave {
    glm::dvec3 frequency{0.0};
    double amplitude = 0.0, phase = 0.0; // phase in radians
};

struct SumOfSines {
    std::vector<SineWave> waves;
    double offset = 0.0; // t_0
};

double sumOfSines(const SumOfSines& s, glm::dvec3 q);
glm::dvec3 sumOfSinesGradient(const SumOfSines& s, glm::dvec3 q);

} // namespace texel::ref
