#pragma once
// "Render my model" without a scene file: a .gltf/.glb named where a scene is expected becomes
// a scene of that one model (docs/scene.md, "glTF models"): a camera framing the model's bounds,
// a directional key light with a shadow, and every other setting at the scene defaults.
// --set overrides apply to that scene as to any other (e.g. material.technique=normal).
#include "engine/scene/scene.h"

#include <string>
#include <vector>

namespace texel {

// The TOML text of the model's scene (the camera and light computed from its bounds).
std::string modelSceneText(const std::filesystem::path& model);

// loadScene's path for a model file: InputError naming the file when it does not load.
Scene loadModelScene(const std::string& model, const std::vector<std::string>& overrides);

} // namespace texel
