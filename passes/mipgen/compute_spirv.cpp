#include "passes/mipgen/compute_spirv.h"

#include "engine/core/error.h"

#include <unordered_map>

namespace texel {

std::vector<uint32_t> withLiteralLocalSize(std::span<const uint32_t> spirv) {
    constexpr uint32_t OpConstant = 43, OpExecutionMode = 16, OpExecutionModeId = 331;
    constexpr uint32_t LocalSize = 17, LocalSizeId = 38;
    std::vector<uint32_t> words(spirv.begin(), spirv.end());
    if (words.size() < 5) throw Error("compute shader: SPIR-V too short");
    std::unordered_map<uint32_t, uint32_t> constants; // result id -> 32-bit literal
    size_t modeAt = 0;
    for (size_t i = 5; i < words.size();) {
        const uint32_t count = words[i] >> 16, op = words[i] & 0xffff;
        if (count == 0 || i + count > words.size()) throw Error("compute shader: bad SPIR-V");
        if (op == OpConstant && count == 4) constants[words[i + 2]] = words[i + 3];
        if (op == OpExecutionModeId && count == 6 && words[i + 2] == LocalSizeId) modeAt = i;
        i += count;
    }
    if (modeAt) {
        words[modeAt] = (6u << 16) | OpExecutionMode;
        words[modeAt + 2] = LocalSize;
        for (size_t k = 3; k < 6; ++k)
            words[modeAt + k] = constants.at(words[modeAt + k]);
    }
    return words;
}

} // namespace texel
