#pragma once
// texel-view's shader hot reload: the shaders under a source folder (the source tree's shaders/,
// or --shaders DIR) are watched, and when a file changes every shader in use that is or includes
// it is compiled again with the glslang library, with the build's options (Vulkan 1.3, the
// variant's defines, common/ as the include folder). All compile: they replace the build-time
// SPIR-V (engine/render/shader_substitute.h) and the caller makes its pipelines again. One fails:
// nothing is replaced, the previous pipelines keep rendering and error() says why.
//
// A shader is known by what the build's glslangValidator -g wrote into its SPIR-V: the source
// file's path (OpSource's OpString; the part after "shaders/"), the -D defines
// (OpModuleProcessed "define-macro ...") and the stage (OpEntryPoint). Until a file changes the
// build-time SPIR-V is what runs.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <vector>

namespace texel {

// A shader as the build compiled it.
struct ShaderKey {
    std::string file;                 // relative to the shader folder: "forward/mesh.frag.glsl"
    std::vector<std::string> defines; // "A=1", "B" in the build's order
    int stage = -1;                   // SPIR-V ExecutionModel
    auto operator<=>(const ShaderKey&) const = default;
};
// The key of build-time SPIR-V compiled with -g, or nullopt (no source path in it).
std::optional<ShaderKey> shaderKeyOf(std::span<const uint32_t> spirv);

// Compiles `key` from `folder` with glslang (the build's options). Returns the SPIR-V, or
// throws InputError with glslang's log on one line. `files` receives every file read (the
// source and its includes).
std::vector<uint32_t> compileShader(const std::filesystem::path& folder, const ShaderKey& key,
                                    std::set<std::filesystem::path>* files = nullptr);

class ShaderReload {
  public:
    // Installs the substitute; `folder` is the shader source folder.
    explicit ShaderReload(std::filesystem::path folder);
    ~ShaderReload(); // removes it
    ShaderReload(const ShaderReload&) = delete;
    ShaderReload& operator=(const ShaderReload&) = delete;

    enum class Outcome { None, Reloaded, Failed };
    // Looks at the files' times (at most every 250 ms unless `now`): a change compiles the
    // shaders in use that read the file. Reloaded: make the pipelines again (their shader
    // modules then take the new SPIR-V). Failed: error() has the message.
    Outcome poll(bool now = false);
    const std::string& error() const { return error_; }
    // The last reload's shaders compiled but their pipelines were refused: the SPIR-V before it
    // is used again, and error() is `error`.
    void revert(const std::string& error);
    // The shaders of the last reload ("forward/mesh.frag.glsl [DEFINES]"), for the log.
    const std::vector<std::string>& reloaded() const { return reloaded_; }
    const std::filesystem::path& folder() const { return folder_; }

  private:
    std::map<std::filesystem::path, std::filesystem::file_time_type> scan() const;

    std::filesystem::path folder_;
    std::set<ShaderKey> used_; // every shader a module was created for
    std::map<ShaderKey, std::vector<uint32_t>> replaced_, previous_;
    std::map<ShaderKey, std::set<std::filesystem::path>> reads_; // files, from its last compile
    std::map<std::filesystem::path, std::filesystem::file_time_type> times_;
    std::chrono::steady_clock::time_point lastScan_{};
    std::string error_;
    std::vector<std::string> reloaded_;
};

} // namespace texel
