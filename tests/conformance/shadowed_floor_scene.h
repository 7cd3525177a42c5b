#pragma once
// The scene the shadow-casting tests of blended techniques share (blended_caster_test, and the
// fur's ground shadows in fur_shadow_test): one light, a white unlit-by-ambient floor and a sphere
// over it drawn by the technique under test, as scene TOML.
#include <cstdio>
#include <string>

namespace texel::test {

struct ShadowedFloorScene {
    std::string camera;      // the [camera] table's lines
    std::string light;       // the [[light]] table's lines (a shadow = true light)
    double floorScale = 3.0; // the plane's half-size in x and z
    double sphereHeight = 1.0, sphereRadius = 0.5;
    std::string material; // the sphere's [mesh.material] lines
    int size = 128;       // output width and height
};

inline std::string shadowedFloorScene(const ShadowedFloorScene& s) {
    char numbers[256];
    std::snprintf(numbers, sizeof numbers,
                  "[[mesh]]\nshape = \"plane\"\nscale = [%.6f, 1.0, %.6f]\n[mesh.material]\n"
                  "texture = \"white\"\nambient = 0.0\nspecular = 0.0\n"
                  "[[mesh]]\nshape = \"sphere\"\ntranslate = [0.0, %.6f, 0.0]\n"
                  "scale = [%.6f, %.6f, %.6f]\n[mesh.material]\n",
                  s.floorScale, s.floorScale, s.sphereHeight, s.sphereRadius, s.sphereRadius,
                  s.sphereRadius);
    char output[128];
    std::snprintf(output, sizeof output,
                  "[output]\nwidth = %d\nheight = %d\nbackground = [0.0, 0.0, 0.0]\n", s.size,
                  s.size);
    return "[camera]\n" + s.camera + "\n[[light]]\n" + s.light + "\n" + numbers + s.material +
           "\n" + output;
}

} // namespace texel::test
