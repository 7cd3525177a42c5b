#pragma once
// How a scene's file paths (mesh files, textures, image parameters, decal patterns) become
// absolute: relative to the scene file's folder, or, written "assets:REL", inside the shared
// assets folder (engine/core/assets_folder.h), so a scene that uses the shared assets (the
// built-ins parallax-wall and relief-rockwall, docs/scenes/) runs from wherever it is.
#include <filesystem>
#include <string>

namespace texel {

inline constexpr const char* kAssetsPrefix = "assets:";

// The absolute, normalized path `path` names. InputError when it is an "assets:" path and the
// assets folder does not exist (the message says how to point TEXEL_ASSETS at it).
std::filesystem::path resolveScenePath(const std::filesystem::path& baseDir,
                                       const std::string& path);

} // namespace texel
