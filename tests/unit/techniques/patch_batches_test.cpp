// The split of a tessellated draw into draws lavapipe's 16-bit tessellator indices can number
// (passes/displacement/patch_batches.h), against counts worked out by hand from the Vulkan
// spec's spacing rules.
#include "passes/displacement/patch_batches.h"

#include <gtest/gtest.h>

namespace texel {
namespace {

TEST(PatchBatches, SegmentBoundFollowsTheSpacingRules) {
    // fractional odd: clamped to [1, 63] on a 64 device, then up to odd.
    EXPECT_EQ(tessSegmentBound(64.0f, TessSpacing::FractionalOdd, 64), 63u);
    EXPECT_EQ(tessSegmentBound(63.0f, TessSpacing::FractionalOdd, 64), 63u);
    EXPECT_EQ(tessSegmentBound(61.5f, TessSpacing::FractionalOdd, 64), 63u);
    EXPECT_EQ(tessSegmentBound(8.0f, TessSpacing::FractionalOdd, 64), 9u);
    EXPECT_EQ(tessSegmentBound(1.0f, TessSpacing::FractionalOdd, 64), 1u);
    EXPECT_EQ(tessSegmentBound(0.2f, TessSpacing::FractionalOdd, 64), 1u);
    // equal: clamped to [1, 64], up to an integer.
    EXPECT_EQ(tessSegmentBound(64.0f, TessSpacing::Equal, 64), 64u);
    EXPECT_EQ(tessSegmentBound(7.2f, TessSpacing::Equal, 64), 8u);
    EXPECT_EQ(tessSegmentBound(100.0f, TessSpacing::Equal, 64), 64u);
    // fractional even: clamped to [2, 64], up to even.
    EXPECT_EQ(tessSegmentBound(1.0f, TessSpacing::FractionalEven, 64), 2u);
    EXPECT_EQ(tessSegmentBound(5.0f, TessSpacing::FractionalEven, 64), 6u);
    EXPECT_EQ(tessSegmentBound(64.0f, TessSpacing::FractionalEven, 64), 64u);
}

TEST(PatchBatches, QuadPointBoundIsTheGridOfSegments) {
    EXPECT_EQ(quadDomainPointBound(64.0f, TessSpacing::FractionalOdd, 64), 64u * 64u);
    EXPECT_EQ(quadDomainPointBound(64.0f, TessSpacing::Equal, 64), 65u * 65u);
    EXPECT_EQ(quadDomainPointBound(1.0f, TessSpacing::FractionalOdd, 64), 4u);
    EXPECT_EQ(quadDomainPointBound(45.0f, TessSpacing::FractionalOdd, 64), 46u * 46u);
}

TEST(PatchBatches, DrawsCoverEveryPatchOnceWithinThePointLimit) {
    for (uint32_t patches : {1u, 15u, 16u, 17u, 25u, 256u, 1000u, 65536u})
        for (float level : {1.0f, 5.0f, 45.0f, 53.0f, 64.0f}) {
            const uint32_t perPatch = quadDomainPointBound(level, TessSpacing::FractionalOdd, 64);
            const std::vector<PatchBatch> batches =
                patchBatches(patches, perPatch, kTessIndexLimit);
            uint32_t next = 0;
            for (const PatchBatch& b : batches) {
                EXPECT_EQ(b.first, next);
                EXPECT_GT(b.count, 0u);
                EXPECT_LE(uint64_t(b.count) * perPatch, uint64_t(kTessIndexLimit))
                    << patches << " patches at level " << level;
                next += b.count;
            }
            EXPECT_EQ(next, patches);
            // As few draws as the limit allows.
            const uint32_t perDraw = kTessIndexLimit / perPatch;
            EXPECT_EQ(batches.size(), (patches + perDraw - 1) / perDraw);
        }
}

TEST(PatchBatches, TheIndexLimitCases) {
    const uint32_t at64 = quadDomainPointBound(64.0f, TessSpacing::FractionalOdd, 64);
    const auto split = [](uint32_t patches, uint32_t perPatch) {
        return patchBatches(patches, perPatch, kTessIndexLimit);
    };
    // 4 x 4 patches at level 64 make exactly 65 536 points: one draw could index them.
    EXPECT_EQ(split(16, at64), (std::vector<PatchBatch>{{0, 16}}));
    // 5 x 5 (the conformance test's case): 16 and 9.
    EXPECT_EQ(split(25, at64), (std::vector<PatchBatch>{{0, 16}, {16, 9}}));
    // Level 45 fits 25 patches in one (52 900 points).
    EXPECT_EQ(split(25, quadDomainPointBound(45.0f, TessSpacing::FractionalOdd, 64)).size(), 1u);
    EXPECT_TRUE(split(0, at64).empty());
    // A patch larger than the limit still gets its own draw (never none).
    EXPECT_EQ(patchBatches(2, 70000).size(), 2u);
}

TEST(PatchBatches, TheTechniqueDrawsSmallBatches) {
    const uint32_t at64 = quadDomainPointBound(64.0f, TessSpacing::FractionalOdd, 64);
    // By default a patch a draw at level 64, 16 patches a draw at level 15, all 256 of a
    // 16 x 16 grid at level 1 (4 points each).
    EXPECT_EQ(patchBatches(256, at64).size(), 256u);
    EXPECT_EQ(patchBatches(256, quadDomainPointBound(15.0f, TessSpacing::FractionalOdd, 64)),
              (std::vector<PatchBatch>{{0, 16},
                                       {16, 16},
                                       {32, 16},
                                       {48, 16},
                                       {64, 16},
                                       {80, 16},
                                       {96, 16},
                                       {112, 16},
                                       {128, 16},
                                       {144, 16},
                                       {160, 16},
                                       {176, 16},
                                       {192, 16},
                                       {208, 16},
                                       {224, 16},
                                       {240, 16}}));
    EXPECT_EQ(patchBatches(256, quadDomainPointBound(1.0f, TessSpacing::FractionalOdd, 64)),
              (std::vector<PatchBatch>{{0, 256}}));
}

} // namespace
} // namespace texel
