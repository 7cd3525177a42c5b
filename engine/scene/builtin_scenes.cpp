#include "engine/scene/builtin_scenes.h"

#include <array>
#include <utility>

namespace texel {

namespace {

// Placement follows engine/mesh/shapes.h: every shape fits in [-1, 1]^3 around the origin
// and the plane lies in XZ facing +Y.

// A small lit room: checker floor, uv-grid sphere, striped torus and cube, sun plus a warm
// point light. Exercises every texture kind and both light types.
constexpr std::string_view defaultScene = R"(name = "default"
technique = "forward"

[camera]
position = [0.0, 2.2, 6.0]
target = [0.0, 0.6, 0.0]
fov = 45

[[light]]
type = "directional"
direction = [-0.4, -1.0, -0.6]
color = [1.0, 0.96, 0.9]
intensity = 1.0

[[light]]
type = "point"
position = [2.5, 3.0, 2.0]
color = [1.0, 0.7, 0.4]
intensity = 0.6

[[mesh]]
shape = "plane"
scale = [5.0, 1.0, 5.0]
[mesh.material]
texture = "checker"
uv_scale = [5.0, 5.0]
specular = 0.05

[[mesh]]
shape = "sphere"
translate = [-1.4, 0.7, 0.0]
scale = [0.7, 0.7, 0.7]
[mesh.material]
texture = "uv-grid"
specular = 0.5
shininess = 64

[[mesh]]
shape = "torus"
translate = [1.4, 0.7, 0.0]
rotate = [60.0, 0.0, 0.0]
scale = [0.7, 0.7, 0.7]
[mesh.material]
texture = "stripes"
color = [0.9, 0.5, 0.3]

[[mesh]]
shape = "cube"
translate = [0.0, 0.5, -1.8]
rotate = [0.0, 30.0, 0.0]
scale = [0.5, 0.5, 0.5]
[mesh.material]
texture = "stripes"
color = [0.4, 0.7, 1.0]
uv_scale = [2.0, 2.0]

[output]
width = 1280
height = 720
)";

// The 2x2 plane stood up to face the camera, filling the middle 80% of the view, flat-lit so
// its texels reach the image unchanged: the conformance tests' reference target.
constexpr std::string_view quadScene = R"(name = "quad"

[camera]
position = [0.0, 0.0, 3.0]
target = [0.0, 0.0, 0.0]
fov = 45

[[mesh]]
shape = "plane"
rotate = [90.0, 0.0, 0.0]
[mesh.material]
texture = "checker"
ambient = 1.0
specular = 0.0

[output]
width = 512
height = 512
background = [0.0, 0.0, 0.0]
)";

// A white sphere on a dark background under one light: shading without texture detail.
constexpr std::string_view sphereScene = R"(name = "sphere"

[camera]
position = [0.0, 0.0, 3.5]
target = [0.0, 0.0, 0.0]
fov = 40

[[light]]
type = "directional"
direction = [-1.0, -1.0, -1.0]

[[mesh]]
shape = "sphere"
[mesh.material]
texture = "white"

[output]
width = 512
height = 512
background = [0.02, 0.02, 0.03]
)";

constexpr std::array<std::pair<std::string_view, std::string_view>, 3> scenes{{
    {"default", defaultScene},
    {"quad", quadScene},
    {"sphere", sphereScene},
}};

} // namespace

std::vector<std::string> builtinSceneNames() {
    std::vector<std::string> names;
    for (const auto& [name, text] : scenes)
        names.emplace_back(name);
    return names;
}

std::string_view builtinSceneText(std::string_view name) {
    for (const auto& [n, text] : scenes)
        if (n == name)
            return text;
    return {};
}

} // namespace texel
