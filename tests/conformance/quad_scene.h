#pragma once
// The flat-lit textured quad several conformance tests render: a unit plane stood up to face a
// camera 2 units away (fov 45), ambient 1 and no lights so texels reach the image unchanged,
// 128x128 on black. `material` adds keys to [mesh.material] (filter, uv_scale, ...).
#include <string>

namespace texel::test {

inline std::string facingQuadScene(const std::string& texturePath, const std::string& material) {
    return R"(
[camera]
position = [0.0, 0.0, 2.0]
target = [0.0, 0.0, 0.0]
fov = 45
[[mesh]]
shape = "plane"
rotate = [90.0, 0.0, 0.0]
scale = [0.5, 0.5, 0.5]
[mesh.material]
texture = ")" +
           texturePath + "\"\n" + material + R"(
ambient = 1.0
specular = 0.0
[output]
width = 128
height = 128
background = [0.0, 0.0, 0.0]
)";
}

} // namespace texel::test
