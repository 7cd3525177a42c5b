#pragma once
// Scenes compiled into the binary so tools and tests run without any asset files.
// Each is a scenes/NAME.toml file: ordinary scene TOML (docs/scene.md) using only procedural
// textures and shapes.
#include <string>
#include <string_view>
#include <vector>

namespace texel {

// The scenes in scenes/*.toml ("default", "quad", "sphere", ...), sorted by name.
std::vector<std::string> builtinSceneNames();

// The TOML text of a built-in scene, or an empty view when `name` is not one.
std::string_view builtinSceneText(std::string_view name);

} // namespace texel
