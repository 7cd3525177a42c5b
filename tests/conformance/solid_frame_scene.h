#pragma once
// The scene the solid-texture tests draw (solid_texture_test, fourier_sines_test,
// fourier_sweep_test): one shape turned (10, 25, 0) before a camera at (1.2, 1.4, 2.8), lit by
// ambient 1 alone (radiance = albedo), its solid frame moved, turned and scaled, on black.
// `material` holds the case's own [mesh.material] keys (technique, texture and its parameters).
// The scene comes back checked: the defaults a CPU reference reads are filled in.
#include "tests/harness/scene_render.h"

#include <string>

namespace texel::test {

inline Scene solidFrameScene(const std::string& shape, const std::string& material,
                             const std::string& label, uint32_t size = 128) {
    const std::string text = R"(
[camera]
position = [1.2, 1.4, 2.8]
target = [0.0, 0.0, 0.0]
fov = 42
[[mesh]]
shape = ")" + shape + R"("
rotate = [10.0, 25.0, 0.0]
[mesh.material]
ambient = 1.0
specular = 0.0
solid_translate = [0.1, -0.2, 0.05]
solid_rotate = [20.0, 0.0, 35.0]
solid_scale = [1.2, 0.9, 1.0]
)" + material + "\n" + blackOutput(size, size);
    return checkedSceneFromText(text, label);
}

} // namespace texel::test
