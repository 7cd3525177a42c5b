#pragma once
// A run-time stand-in for compiled-in SPIR-V, for texel-view's shader hot reload
// (tools/texel-view/shader_reload.h): every shader module texel creates asks it first. Given a
// shader's build-time words it returns the words to use instead, or nothing for the build-time
// ones. None is installed by default: the build's SPIR-V is what runs.
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace texel {

using ShaderSubstitute = std::function<std::vector<uint32_t>(std::span<const uint32_t> builtIn)>;

// Installs `substitute` (an empty function removes it). Not thread-safe: set it before the
// pipelines it is meant for are created, from the thread that creates them.
void setShaderSubstitute(ShaderSubstitute substitute);
const ShaderSubstitute& shaderSubstitute();

} // namespace texel
