#include "engine/scene/builtin_scenes.h"

#include <algorithm>
#include <string_view>
#include <utility>

namespace texel {

namespace {

// scenes/NAME.toml, embedded at build time (cmake/EmbedScenes.cmake).
constexpr std::pair<std::string_view, std::string_view> scenes[] = {
#include "builtin_scenes.inc"
};

} // namespace

std::vector<std::string> builtinSceneNames() {
    std::vector<std::string> names;
    for (const auto& [name, text] : scenes)
        names.emplace_back(name);
    std::sort(names.begin(), names.end());
    return names;
}

std::string_view builtinSceneText(std::string_view name) {
    for (const auto& [n, text] : scenes)
        if (n == name) return text;
    return {};
}

} // namespace texel
