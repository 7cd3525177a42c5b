#pragma once
// Where the shared assets are (../shared/assets: textures, height maps, meshes made by others,
// never copied into the repository). Scenes name files in it as "assets:REL"
// (engine/scene/scene_paths.h); tests that need it skip when it is absent.
#include <filesystem>

namespace texel {

// $TEXEL_ASSETS when set (even if it names no folder: the user asked for that one), else the
// folder next to the source tree this build came from (<source>/../shared/assets). Not checked:
// callers say what is missing in their own terms.
std::filesystem::path assetsFolder();

// assetsFolder() when it is a folder, else an empty path.
std::filesystem::path existingAssetsFolder();

} // namespace texel
