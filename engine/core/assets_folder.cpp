#include "engine/core/assets_folder.h"

#include <cstdlib>

// Set by engine/CMakeLists.txt: <source>/../shared/assets, normalized.
#ifndef TEXEL_DEFAULT_ASSETS_FOLDER
#error "TEXEL_DEFAULT_ASSETS_FOLDER must be defined by the build"
#endif

namespace texel {

std::filesystem::path assetsFolder() {
    if (const char* dir = std::getenv("TEXEL_ASSETS"); dir && *dir) return dir;
    return TEXEL_DEFAULT_ASSETS_FOLDER;
}

std::filesystem::path existingAssetsFolder() {
    std::filesystem::path folder = assetsFolder();
    std::error_code ec;
    return std::filesystem::is_directory(folder, ec) ? folder : std::filesystem::path();
}

} // namespace texel
