#pragma once
// What the fur tests share (fur_coverage_test, fur_shells_test, fur_shading_test,
// fur_shadow_test, fur_changes_test): the suite's fixture, its scenes as TOML and the image
// measures they read. The references are in fur_reference.h.
#include "tests/conformance/shadowed_floor_scene.h"
#include "tests/harness/gpu_test.h"
#include "tests/harness/scene_render.h"

#include <glm/glm.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace texel::test {

// One fixture for the suite across its files (gtest asks every Fur.* test for the same class).
class Fur : public GpuTest {};

inline Scene furScene(const std::string& text, const std::string& label,
                      const std::vector<std::string>& overrides = {}) {
    return sceneFromText(text, label, overrides);
}

// A white fur material with neither ambient occlusion nor self-shadowing (fur_ao and
// fur_self_shadow 0, which the references leave out), `keys` its own; with ambient 1 and
// specular 0 and no light, a pixel's red is the shells' coverage there.
inline std::string furMaterial(const std::string& ambient, const std::string& specular,
                               const std::string& keys) {
    return "[mesh.material]\ntechnique = \"fur\"\ntexture = \"white\"\nambient = " + ambient +
           "\nspecular = " + specular + "\nfur_ao = 0.0\nfur_self_shadow = 0.0\n" + keys;
}

inline std::string unlitFurMaterial(const std::string& keys) {
    return furMaterial("1.0", "0.0", keys);
}

// A furry sphere at height 2 over a floor, seen from straight above, under `light`: the
// 45-degree sun by default, whose shadow falls 2 units away from the sphere's image.
inline constexpr const char* kSun =
    "type = \"directional\"\ndirection = [0.0, -1.0, -1.0]\nshadow = true\n"
    "shadow_map_size = 1024";

inline std::string shadowScene(const std::string& light = kSun) {
    ShadowedFloorScene scene;
    scene.camera = "position = [0.0, 6.0, -1.0]\ntarget = [0.0, 0.0, -1.0]\nup = [0.0, 0.0, "
                   "-1.0]\nfov = 50";
    scene.light = light;
    scene.floorScale = 4.0, scene.sphereHeight = 2.0, scene.sphereRadius = 0.5;
    scene.material = "technique = \"fur\"\ntexture = \"white\"\nfur_length = 0.3\n"
                     "fur_density = 48";
    scene.size = 192;
    return shadowedFloorScene(scene);
}

// A sphere of radius 0.5 with fur 0.15 long (object 0.3), seen from 6 units with a narrow
// field of view, unlit: its pixels are the fur's coverage over black. No gravity, every strand
// full length (variation 0), so the outermost shell is the sphere of radius 0.65.
inline std::string lengthMapScene(const std::string& map) {
    return R"(
[camera]
position = [0.0, 0.0, 6.0]
target = [0.0, 0.0, 0.0]
fov = 15
[[mesh]]
shape = "sphere"
scale = [0.5, 0.5, 0.5]
)" +
           unlitFurMaterial(R"(shells = 32
fur_length = 0.3
fur_density = 64
fur_thickness = 0.8
fur_taper = 0.5
fur_length_variation = 0.0
fur_length_map = ")" + map + "\"\n") +
           blackOutput(160, 160);
}

inline double meanRed(const ImageData& hdr) {
    double sum = 0;
    for (uint32_t y = 0; y < hdr.height; ++y)
        for (uint32_t x = 0; x < hdr.width; ++x)
            sum += hdrTexel(hdr, x, y).r;
    return sum / (double(hdr.width) * hdr.height);
}

} // namespace texel::test
