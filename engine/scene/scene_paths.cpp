#include "engine/scene/scene_paths.h"

#include "engine/core/assets_folder.h"
#include "engine/core/error.h"

namespace texel {

std::filesystem::path resolveScenePath(const std::filesystem::path& baseDir,
                                       const std::string& path) {
    const std::string prefix = kAssetsPrefix;
    if (path.compare(0, prefix.size(), prefix) != 0) return (baseDir / path).lexically_normal();
    const std::filesystem::path folder = assetsFolder();
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec))
        throw InputError("'" + path +
                         "' names the shared assets, but there is no "
                         "assets folder at '" +
                         folder.string() + "' (set TEXEL_ASSETS to the folder holding them)");
    return (std::filesystem::absolute(folder) / path.substr(prefix.size())).lexically_normal();
}

} // namespace texel
