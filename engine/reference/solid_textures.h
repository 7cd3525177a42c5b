#pragma once
// CPU reference of the solid textures (GPU: shaders/common/solid_textures.glsl; formulas in
// engine/scene/solid_texture.h), in double, from the CPU noise (noise.h). Results are linear RGB
// at a point q already in the solid frame.
#include "engine/reference/noise.h"

#include <glm/glm.hpp>

#include <string>

namespace texel::ref {

struct SolidParams {
    FbmParams noise;        // octaves, lacunarity, gain, seed
    double frequency = 2.0; // solid_frequency
    double woodRings = 8.0, woodTurbulence = 0.5, woodSharpness = 2.0, woodGrain = 0.15;
    // The grain noise's cells per unit across the axis, and how much longer along it.
    double woodGrainFrequency = 48.0, woodGrainStretch = 16.0;
    // sRGB codes 0-255 of ring darkness 0 and 1.
    glm::dvec3 woodLight{224, 176, 118}, woodDark{128, 72, 34};
    double marbleFrequency = 2.0, marbleTurbulence = 2.0;
};

// `name` is one of noise, noise2d, value-noise, fbm, turbulence, wood, marble, checker3d.
glm::dvec3 solidTexture(const std::string& name, glm::dvec3 q, const SolidParams& params);

// The solid texture as a height (height = "solid"): noise, value-noise, fbm, turbulence their
// grey value;
// wood the ring darkness (its colour's mix factor, clamped to [0, 1]); marble the vein ramp's
// input 1/2 + 1/2 sin(2 pi phase). The gradient is d/dq, by the chain rule.
NoiseSample solidHeight(const std::string& name, glm::dvec3 q, const SolidParams& params);

} // namespace texel::ref
