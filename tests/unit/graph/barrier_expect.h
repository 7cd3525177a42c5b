#pragma once
// expectBarriers(): compares a compiled barrier list with the expected one, field by field, and
// prints the whole list (describe()) on a mismatch. Plus short names for the masks tests use.
#include "graph_test_util.h"

namespace texel::test {

struct Expect {
    std::string resource;
    uint32_t baseMip, mipCount;
    VkPipelineStageFlags2 srcStage;
    VkAccessFlags2 srcAccess;
    VkImageLayout oldLayout;
    VkPipelineStageFlags2 dstStage;
    VkAccessFlags2 dstAccess;
    VkImageLayout newLayout;
    // Checked only when given (most graphs here have one layer).
    uint32_t baseLayer = 0, layerCount = Subresource::ALL;
};

inline void expectBarriers(const std::vector<BarrierRecord>& got, const std::vector<Expect>& want,
                           const std::string& where) {
    std::string all;
    for (const BarrierRecord& b : got)
        all += "\n  " + b.describe();
    ASSERT_EQ(got.size(), want.size()) << where << ":" << all;
    for (size_t i = 0; i < want.size(); ++i) {
        const BarrierRecord& b = got[i];
        const Expect& w = want[i];
        SCOPED_TRACE(where + " barrier " + std::to_string(i) + ": " + b.describe());
        EXPECT_EQ(b.resource, w.resource);
        EXPECT_EQ(b.range.baseMip, w.baseMip);
        EXPECT_EQ(b.range.mipCount, w.mipCount);
        EXPECT_EQ(b.srcStage, w.srcStage)
            << stageNames(b.srcStage) << " vs " << stageNames(w.srcStage);
        EXPECT_EQ(b.srcAccess, w.srcAccess)
            << accessNames(b.srcAccess) << " vs " << accessNames(w.srcAccess);
        EXPECT_EQ(b.oldLayout, w.oldLayout)
            << layoutName(b.oldLayout) << " vs " << layoutName(w.oldLayout);
        EXPECT_EQ(b.dstStage, w.dstStage)
            << stageNames(b.dstStage) << " vs " << stageNames(w.dstStage);
        EXPECT_EQ(b.dstAccess, w.dstAccess)
            << accessNames(b.dstAccess) << " vs " << accessNames(w.dstAccess);
        EXPECT_EQ(b.newLayout, w.newLayout)
            << layoutName(b.newLayout) << " vs " << layoutName(w.newLayout);
        if (w.layerCount != Subresource::ALL) {
            EXPECT_EQ(b.range.baseLayer, w.baseLayer);
            EXPECT_EQ(b.range.layerCount, w.layerCount);
        }
    }
}

constexpr auto NONE_S = VK_PIPELINE_STAGE_2_NONE;
constexpr auto NONE_A = VK_ACCESS_2_NONE;
constexpr auto UNDEF = VK_IMAGE_LAYOUT_UNDEFINED;
constexpr auto COLOR_OUT = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
constexpr auto COLOR_RW =
    VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
constexpr auto COLOR_W = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
constexpr auto COLOR_L = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
constexpr auto FRAG = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
constexpr auto COMPUTE = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
constexpr auto SAMPLED = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT;
constexpr auto READ_ONLY = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
constexpr auto TRANSFER = VK_PIPELINE_STAGE_2_TRANSFER_BIT;
constexpr auto T_READ = VK_ACCESS_2_TRANSFER_READ_BIT;
constexpr auto T_WRITE = VK_ACCESS_2_TRANSFER_WRITE_BIT;
constexpr auto T_SRC = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
constexpr auto T_DST = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
constexpr auto S_READ = VK_ACCESS_2_SHADER_STORAGE_READ_BIT;
constexpr auto S_WRITE = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
constexpr auto GENERAL = VK_IMAGE_LAYOUT_GENERAL;

} // namespace texel::test
