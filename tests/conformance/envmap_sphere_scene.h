#pragma once
// The mirror-sphere scene the environment-map tests draw (envmap_sphere_test,
// envmap_dynamic_test): the unit sphere at the origin, technique "envmap", seen from (0, 0, 3.5)
// with fov 40 in a lat-long environment file, size^2 on black. Their CPU references reflect
// each pixel's ray off the analytic sphere (envmap_reference.h, camera_rays.h).
#include <cstdio>
#include <filesystem>
#include <string>

namespace texel::test {

struct EnvSphereScene {
    std::filesystem::path environment; // the lat-long file
    float rotation = 0, intensity = 1; // [environment]'s turn (degrees) and scale
    bool background = false;           // the environment drawn behind the sphere
    std::string material;              // [mesh.material] keys besides technique = "envmap"
    unsigned size = 128;
};

inline std::string envSphereScene(const EnvSphereScene& s) {
    char head[1024];
    std::snprintf(head, sizeof head,
                  "[camera]\nposition = [0, 0, 3.5]\ntarget = [0, 0, 0]\nfov = 40\n"
                  "[environment]\nfile = \"%s\"\nrotation = %g\nintensity = %g\nbackground = %s\n"
                  "[[mesh]]\nshape = \"sphere\"\n[mesh.material]\ntechnique = \"envmap\"\n",
                  s.environment.string().c_str(), s.rotation, s.intensity,
                  s.background ? "true" : "false");
    char output[128];
    std::snprintf(output, sizeof output,
                  "[output]\nwidth = %u\nheight = %u\nbackground = [0, 0, 0]\n", s.size, s.size);
    return head + s.material + "\n" + output;
}

} // namespace texel::test
