// The CPU references' reading of a material's checked solid-texture and sum-of-sines parameters
// (TechniqueParams), not the GPU upload's readers (solid_texture.h, sineTermsOf), so a test
// compares the shader against the keys as the scene file states them.
#pragma once

#include "engine/reference/fourier_sines.h"
#include "engine/reference/solid_textures.h"
#include "engine/scene/scene.h"

namespace texel::test {

inline ref::SolidParams solidParams(const Material& m) {
    const TechniqueParams& p = m.params;
    ref::SolidParams s;
    s.noise = {p.integer("solid_octaves"), p.number("solid_lacunarity"), p.number("solid_gain"),
               uint32_t(p.integer("solid_seed"))};
    s.frequency = p.number("solid_frequency");
    s.woodRings = p.number("wood_rings");
    s.woodTurbulence = p.number("wood_turbulence");
    s.woodSharpness = p.number("wood_sharpness");
    s.woodGrain = p.number("wood_grain");
    s.woodGrainFrequency = p.number("wood_grain_frequency");
    s.woodGrainStretch = p.number("wood_grain_stretch");
    auto codes = [&](const char* key) {
        const NumberList& c = p.numbers(key);
        return c.items() == 1 ? glm::dvec3(c.values[0])
                              : glm::dvec3(c.values[0], c.values[1], c.values[2]);
    };
    s.woodLight = codes("wood_light");
    s.woodDark = codes("wood_dark");
    s.marbleFrequency = p.number("marble_frequency");
    s.marbleTurbulence = p.number("marble_turbulence");
    return s;
}

inline ref::SumOfSines cpuSines(const Material& m) {
    const NumberList& f = m.params.numbers("sines_frequencies");
    const NumberList& a = m.params.numbers("sines_amplitudes");
    const NumberList& phi = m.params.numbers("sines_phases");
    ref::SumOfSines s;
    s.offset = m.params.number("sines_offset");
    for (size_t i = 0; i < f.items(); ++i)
        s.waves.push_back({{f.values[3 * i], f.values[3 * i + 1], f.values[3 * i + 2]},
                           a.values[i],
                           phi.values[i]});
    return s;
}

} // namespace texel::test
