#pragma once
// Entry point for turning a scene file (or built-in scene name) plus --set overrides into a
// validated Scene. The TOML format is documented in docs/scene.md.
#include "engine/scene/scene.h"

#include <string>
#include <string_view>
#include <vector>

namespace texel {

// `fileOrBuiltin` is a built-in scene name (builtinSceneNames()), a path to a TOML file, or a
// .gltf/.glb model, rendered in a scene made for it (model_scene.h).
// `overrides` are "KEY=VALUE" strings (see scene_overrides.h), applied before validation.
// Throws InputError (one line naming file:line or the override, and the dotted key) for a
// missing file, TOML syntax error, unknown key, wrong type or out-of-range value. Built-in
// scenes are named "builtin:NAME" in messages.
Scene loadScene(const std::string& fileOrBuiltin, const std::vector<std::string>& overrides = {});

// Same, from TOML text already in memory; `label` names it in messages and relative paths
// resolve against `baseDir`.
Scene loadSceneText(std::string_view text, const std::string& label,
                    const std::filesystem::path& baseDir,
                    const std::vector<std::string>& overrides = {});

} // namespace texel
