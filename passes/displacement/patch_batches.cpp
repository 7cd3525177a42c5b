#include "passes/displacement/patch_batches.h"

#include <algorithm>
#include <cmath>

namespace texel {

uint32_t tessSegmentBound(float level, TessSpacing spacing, uint32_t deviceMaxLevel) {
    const float limit = float(deviceMaxLevel);
    const float l = std::isfinite(level) ? level : limit;
    uint32_t n = 1;
    switch (spacing) {
    case TessSpacing::Equal:
        n = uint32_t(std::ceil(std::clamp(l, 1.0f, limit)));
        break;
    case TessSpacing::FractionalOdd:
        n = uint32_t(std::ceil(std::clamp(l, 1.0f, limit - 1.0f)));
        if (n % 2 == 0) ++n;
        break;
    case TessSpacing::FractionalEven:
        n = uint32_t(std::ceil(std::clamp(l, 2.0f, limit)));
        if (n % 2) ++n;
        break;
    }
    return n;
}

uint32_t quadDomainPointBound(float level, TessSpacing spacing, uint32_t deviceMaxLevel) {
    const uint32_t n = tessSegmentBound(level, spacing, deviceMaxLevel);
    return (n + 1) * (n + 1);
}

std::vector<PatchBatch> patchBatches(uint32_t patches, uint32_t pointsPerPatch,
                                     uint32_t pointsPerDraw) {
    const uint32_t perDraw = std::max(1u, pointsPerDraw / std::max(1u, pointsPerPatch));
    std::vector<PatchBatch> out;
    for (uint32_t first = 0; first < patches; first += perDraw)
        out.push_back({first, std::min(perDraw, patches - first)});
    return out;
}

} // namespace texel
