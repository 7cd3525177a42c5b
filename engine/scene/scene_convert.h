#pragma once
// Turns a parsed TOML scene tree into a validated Scene (strict keys, types and ranges).
// Kept apart from file reading and --set handling so each stays small and testable.
#include "engine/scene/scene.h"

#include <toml++/toml.h>

#include <filesystem>
#include <string>

namespace texel {

// `label` names the source for nodes that carry no location (usually the file name).
// Relative texture and OBJ paths are resolved against `baseDir`, which must be absolute.
Scene convertScene(const toml::table& root, const std::string& label,
                   const std::filesystem::path& baseDir);

} // namespace texel
