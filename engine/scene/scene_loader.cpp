#include "engine/scene/scene_loader.h"

#include "engine/core/error.h"
#include "engine/core/input_file.h"
#include "engine/mesh/gltf_loader.h"
#include "engine/scene/builtin_scenes.h"
#include "engine/scene/model_scene.h"
#include "engine/scene/scene_convert.h"
#include "engine/scene/scene_overrides.h"
#include "engine/scene/toml_reader.h"

#include <toml++/toml.h>

namespace texel {

namespace {

std::string readWholeFile(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw InputError(path + ": no such scene file (built-in scenes: " +
                         joinNames(builtinSceneNames()) + ")");
    return readInputFile(path, "a scene file", kMaxSceneFileBytes);
}

} // namespace

Scene loadSceneText(std::string_view text, const std::string& label,
                    const std::filesystem::path& baseDir,
                    const std::vector<std::string>& overrides) {
    toml::table root;
    try {
        // The label becomes every node's source path, which is how errors find "file:line".
        root = toml::parse(text, std::string_view(label));
    } catch (const toml::parse_error& e) {
        throw InputError(label + ":" + std::to_string(e.source().begin.line) + ": " +
                         std::string(e.description()));
    }
    applyOverrides(root, overrides);
    return convertScene(root, label, std::filesystem::absolute(baseDir).lexically_normal());
}

Scene loadScene(const std::string& fileOrBuiltin, const std::vector<std::string>& overrides) {
    std::string_view builtin = builtinSceneText(fileOrBuiltin);
    Scene scene;
    if (!builtin.empty()) {
        // Built-ins reference no files; relative paths set by overrides resolve from the cwd.
        scene = loadSceneText(builtin, "builtin:" + fileOrBuiltin, std::filesystem::current_path(),
                              overrides);
    } else if (isGltfFile(fileOrBuiltin)) {
        return loadModelScene(fileOrBuiltin, overrides);
    } else {
        std::string text = readWholeFile(fileOrBuiltin);
        std::filesystem::path folder = std::filesystem::path(fileOrBuiltin).parent_path();
        scene = loadSceneText(text, fileOrBuiltin, folder.empty() ? "." : folder, overrides);
        scene.file = std::filesystem::absolute(fileOrBuiltin).lexically_normal();
    }
    if (scene.name.empty()) scene.name = std::filesystem::path(fileOrBuiltin).stem().string();
    return scene;
}

} // namespace texel
