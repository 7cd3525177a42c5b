#include "tools/texel-view/shader_reload.h"

#include "engine/core/error.h"
#include "engine/render/shader_substitute.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>

namespace texel {
namespace fs = std::filesystem;
namespace {

// SPIR-V opcodes and execution models (SPIR-V spec, 3.3 and 3.32).
constexpr uint32_t kOpString = 7, kOpSource = 3, kOpEntryPoint = 15, kOpModuleProcessed = 330;

std::string literalString(std::span<const uint32_t> words) {
    std::string s;
    for (uint32_t w : words)
        for (int b = 0; b < 4; ++b) {
            const char c = char((w >> (8 * b)) & 0xff);
            if (c == 0) return s;
            s += c;
        }
    return s;
}

EShLanguage languageOf(int model) {
    switch (model) {
    case 0:
        return EShLangVertex;
    case 1:
        return EShLangTessControl;
    case 2:
        return EShLangTessEvaluation;
    case 3:
        return EShLangGeometry;
    case 4:
        return EShLangFragment;
    default:
        return EShLangCompute;
    }
}

std::string readText(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError("shader reload: cannot read " + file.string());
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// #include "name": next to the including file, then in common/ (the build's -I).
class Includer : public glslang::TShader::Includer {
  public:
    Includer(fs::path common, std::set<fs::path>* files)
        : common_(std::move(common)), files_(files) {}
    IncludeResult* includeLocal(const char* header, const char* includer, size_t) override {
        for (const fs::path& dir : {fs::path(includer).parent_path(), common_}) {
            const fs::path file = dir / header;
            if (!fs::is_regular_file(file)) continue;
            auto text = std::make_unique<std::string>(readText(file));
            if (files_) files_->insert(file.lexically_normal());
            auto* result = new IncludeResult(file.string(), text->data(), text->size(), text.get());
            text.release();
            return result;
        }
        return nullptr;
    }
    IncludeResult* includeSystem(const char* header, const char* includer, size_t depth) override {
        return includeLocal(header, includer, depth);
    }
    void releaseInclude(IncludeResult* result) override {
        if (!result) return;
        delete static_cast<std::string*>(result->userData);
        delete result;
    }

  private:
    fs::path common_;
    std::set<fs::path>* files_;
};

std::string oneLine(std::string text) {
    for (char& c : text)
        if (c == '\n' || c == '\r') c = ' ';
    while (!text.empty() && text.back() == ' ')
        text.pop_back();
    return text;
}

std::string keyText(const ShaderKey& key) {
    std::string s = key.file;
    for (const std::string& d : key.defines)
        s += " -D" + d;
    return s;
}

} // namespace

std::optional<ShaderKey> shaderKeyOf(std::span<const uint32_t> spirv) {
    if (spirv.size() < 5 || spirv[0] != 0x07230203u) return std::nullopt;
    std::map<uint32_t, std::string> strings;
    ShaderKey key;
    uint32_t sourceId = 0;
    for (size_t at = 5; at < spirv.size();) {
        const uint32_t count = spirv[at] >> 16, op = spirv[at] & 0xffff;
        if (count == 0 || at + count > spirv.size()) return std::nullopt;
        const std::span<const uint32_t> operands = spirv.subspan(at + 1, count - 1);
        if (op == kOpString && !operands.empty())
            strings[operands[0]] = literalString(operands.subspan(1));
        else if (op == kOpSource && operands.size() >= 3 && sourceId == 0)
            sourceId = operands[2];
        else if (op == kOpEntryPoint && !operands.empty() && key.stage < 0)
            key.stage = int(operands[0]);
        else if (op == kOpModuleProcessed) {
            const std::string p = literalString(operands);
            if (p.rfind("define-macro ", 0) == 0) key.defines.push_back(p.substr(13));
        } else if (op == 54) // OpFunction: the debug and annotation sections are behind us
            break;
        at += count;
    }
    const auto source = strings.find(sourceId);
    if (source == strings.end() || key.stage < 0) return std::nullopt;
    const size_t shaders = source->second.rfind("shaders/");
    if (shaders == std::string::npos) return std::nullopt;
    key.file = source->second.substr(shaders + 8);
    return key;
}

std::vector<uint32_t> compileShader(const fs::path& folder, const ShaderKey& key,
                                    std::set<fs::path>* files) {
    static const bool initialized = glslang::InitializeProcess();
    (void)initialized;
    const fs::path source = folder / key.file;
    const std::string text = readText(source);
    if (files) files->insert(source.lexically_normal());
    // -DA=1 as glslangValidator makes it: "#define A 1"; -DB: "#define B".
    std::string preamble;
    std::vector<std::string> processes;
    for (std::string d : key.defines) {
        processes.push_back("define-macro " + d);
        if (const size_t eq = d.find('='); eq != std::string::npos) d[eq] = ' ';
        preamble += "#define " + d + "\n";
    }
    const EShLanguage stage = languageOf(key.stage);
    glslang::TShader shader(stage);
    const char* strings[] = {text.c_str()};
    const std::string name = source.string();
    const char* names[] = {name.c_str()};
    shader.setStringsWithLengthsAndNames(strings, nullptr, names, 1);
    shader.setPreamble(preamble.c_str());
    shader.addProcesses(processes);
    shader.setEnvInput(glslang::EShSourceGlsl, stage, glslang::EShClientVulkan, 100);
    shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_3);
    shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_6);
    Includer includer(folder / "common", files);
    const EShMessages messages = EShMessages(EShMsgSpvRules | EShMsgVulkanRules);
    if (!shader.parse(GetDefaultResources(), 100, false, messages, includer))
        throw InputError("shader " + keyText(key) + ": " + oneLine(shader.getInfoLog()));
    glslang::TProgram program;
    program.addShader(&shader);
    if (!program.link(messages))
        throw InputError("shader " + keyText(key) + ": " + oneLine(program.getInfoLog()));
    std::vector<uint32_t> spirv;
    // No debug info: a reloaded shader is found by its build-time twin's, and glslang 12's
    // -g output for a string with includes made modules the validator refused ("Id is 0").
    glslang::GlslangToSpv(*program.getIntermediate(stage), spirv);
    return spirv;
}

// The folder made absolute and free of links once, so the paths under it need no resolving at
// each scan (a scan is one stat per file, every 250 ms: ~90 files here).
ShaderReload::ShaderReload(fs::path folder) : folder_(fs::weakly_canonical(folder)) {
    times_ = scan();
    setShaderSubstitute([this](std::span<const uint32_t> builtIn) -> std::vector<uint32_t> {
        const std::optional<ShaderKey> key = shaderKeyOf(builtIn);
        if (!key) return {};
        used_.insert(*key);
        const auto it = replaced_.find(*key);
        return it == replaced_.end() ? std::vector<uint32_t>{} : it->second;
    });
}

ShaderReload::~ShaderReload() {
    setShaderSubstitute({});
}

void ShaderReload::revert(const std::string& error) {
    replaced_ = previous_;
    error_ = error;
}

std::map<fs::path, fs::file_time_type> ShaderReload::scan() const {
    std::map<fs::path, fs::file_time_type> times;
    std::error_code ec;
    for (fs::recursive_directory_iterator it(folder_, ec), end; !ec && it != end; it.increment(ec))
        if (it->is_regular_file(ec) && it->path().extension() == ".glsl")
            times[it->path().lexically_normal()] = it->last_write_time(ec);
    return times;
}

ShaderReload::Outcome ShaderReload::poll(bool now) {
    const auto clock = std::chrono::steady_clock::now();
    if (!now && clock - lastScan_ < std::chrono::milliseconds(250)) return Outcome::None;
    lastScan_ = clock;
    std::map<fs::path, fs::file_time_type> times = scan();
    std::set<fs::path> changed;
    for (const auto& [file, time] : times)
        if (auto it = times_.find(file); it == times_.end() || it->second != time)
            changed.insert(file);
    times_ = std::move(times);
    if (changed.empty()) return Outcome::None;

    // Every shader in use that reads a changed file, compiled again; all or none replace.
    std::map<ShaderKey, std::vector<uint32_t>> next;
    std::vector<std::string> names;
    const auto readsChanged = [&](const std::set<fs::path>& files) {
        for (const fs::path& f : changed)
            if (files.count(f)) return true;
        return false;
    };
    for (const ShaderKey& key : used_) {
        // A shader compiled before whose files did not change is left alone; one never compiled
        // here is compiled to learn what it reads.
        if (auto known = reads_.find(key); known != reads_.end() && !readsChanged(known->second))
            continue;
        std::set<fs::path> files;
        std::vector<uint32_t> spirv;
        try {
            spirv = compileShader(folder_, key, &files);
        } catch (const InputError& e) {
            // A file this shader reads may be what broke; one that it does not read is not its
            // business (an unrelated shader's error never blocks this one).
            bool reads = false;
            for (const fs::path& f : changed)
                reads = reads || files.count(f) || (folder_ / key.file).lexically_normal() == f;
            if (!reads && !files.empty()) continue;
            error_ = e.what();
            return Outcome::Failed;
        }
        reads_[key] = files;
        if (!readsChanged(files)) continue;
        next[key] = std::move(spirv);
        names.push_back(keyText(key));
    }
    if (next.empty()) {
        error_.clear();
        return Outcome::None;
    }
    previous_ = replaced_;
    for (auto& [key, spirv] : next)
        replaced_[key] = std::move(spirv);
    reloaded_ = std::move(names);
    error_.clear();
    return Outcome::Reloaded;
}

} // namespace texel
