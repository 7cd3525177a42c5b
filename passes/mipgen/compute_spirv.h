#pragma once
// glslang writes `OpExecutionModeId LocalSizeId` for every compute shader when targeting
// SPIR-V 1.6 (the build's --target-env vulkan1.3), and that needs the maintenance4 feature, which
// texel::Context does not enable yet. This rewrites it, in place (same word count), to the
// SPIR-V 1.0 `OpExecutionMode LocalSize` with the constants' literal values.
// TODO(lead): enable maintenance4 in Context (want13.maintenance4 = have13.maintenance4) and
// drop this.
#include <cstdint>
#include <span>
#include <vector>

namespace texel {

std::vector<uint32_t> withLiteralLocalSize(std::span<const uint32_t> spirv);

} // namespace texel
