#include "engine/graph/access.h"

#include "engine/core/error.h"

#include <array>
#include <cstdio>
#include <initializer_list>
#include <utility>

namespace texel {
namespace {

// Stage sets used by more than one row. Uniform/storage reads "from graphics" may come from any
// shader before rasterization (vertex, tessellation control/evaluation, geometry) or from the
// fragment shader; naming all of them is the only choice that is right for every pipeline a pass
// might bind. Sampled reads are per stage, because sample() is told the stage.
constexpr VkPipelineStageFlags2 kGraphicsShaders =
    VK_PIPELINE_STAGE_2_PRE_RASTERIZATION_SHADERS_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
constexpr VkPipelineStageFlags2 kDepthTests =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;

constexpr VkImageLayout kNoLayout = VK_IMAGE_LAYOUT_UNDEFINED;

// clang-format off
constexpr std::array<AccessInfo, size_t(Access::Count)> kTable = {{
    // name                       stage                                        access                                                   layout                                            writes images buffers imageUsage                                      bufferUsage
    {"SampledFragment",           VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,      VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,         false, true,  false, VK_IMAGE_USAGE_SAMPLED_BIT,                  0},
    {"SampledVertex",             VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT,        VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,         false, true,  false, VK_IMAGE_USAGE_SAMPLED_BIT,                  0},
    {"SampledTessellationControl", VK_PIPELINE_STAGE_2_TESSELLATION_CONTROL_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,          VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,         false, true,  false, VK_IMAGE_USAGE_SAMPLED_BIT,                  0},
    {"SampledTessellationEvaluation", VK_PIPELINE_STAGE_2_TESSELLATION_EVALUATION_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,    VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,         false, true,  false, VK_IMAGE_USAGE_SAMPLED_BIT,                  0},
    {"SampledGeometry",           VK_PIPELINE_STAGE_2_GEOMETRY_SHADER_BIT,      VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,         false, true,  false, VK_IMAGE_USAGE_SAMPLED_BIT,                  0},
    {"SampledCompute",            VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,       VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,         false, true,  false, VK_IMAGE_USAGE_SAMPLED_BIT,                  0},
    {"StorageReadCompute",        VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,       VK_ACCESS_2_SHADER_STORAGE_READ_BIT,                     VK_IMAGE_LAYOUT_GENERAL,                          false, true,  false, VK_IMAGE_USAGE_STORAGE_BIT,                  0},
    {"StorageReadGraphics",       kGraphicsShaders,                             VK_ACCESS_2_SHADER_STORAGE_READ_BIT,                     VK_IMAGE_LAYOUT_GENERAL,                          false, true,  false, VK_IMAGE_USAGE_STORAGE_BIT,                  0},
    {"StorageWriteCompute",       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,       VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,                    VK_IMAGE_LAYOUT_GENERAL,                          true,  true,  false, VK_IMAGE_USAGE_STORAGE_BIT,                  0},
    {"StorageReadWriteCompute",   VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,       VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_IMAGE_LAYOUT_GENERAL,       true,  true,  false, VK_IMAGE_USAGE_STORAGE_BIT,                  0},
    // Load/clear ops and blending read the attachment in the same stage, hence READ|WRITE.
    {"ColorAttachment",           VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, true, true, false, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, 0},
    {"DepthAttachment",           kDepthTests,                                  VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, true, true, false, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, 0},
    {"DepthRead",                 kDepthTests,                                  VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT,           VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL,  false, true,  false, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, 0},
    // TRANSFER covers copy, blit, resolve and clear commands alike.
    {"TransferSrc",               VK_PIPELINE_STAGE_2_TRANSFER_BIT,             VK_ACCESS_2_TRANSFER_READ_BIT,                           VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,             false, true,  true,  VK_IMAGE_USAGE_TRANSFER_SRC_BIT,             VK_BUFFER_USAGE_TRANSFER_SRC_BIT},
    {"TransferDst",               VK_PIPELINE_STAGE_2_TRANSFER_BIT,             VK_ACCESS_2_TRANSFER_WRITE_BIT,                          VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,             true,  true,  true,  VK_IMAGE_USAGE_TRANSFER_DST_BIT,             VK_BUFFER_USAGE_TRANSFER_DST_BIT},
    {"VertexBuffer",              VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT, VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT,                 kNoLayout,                                        false, false, true,  0, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT},
    {"IndexBuffer",               VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT,          VK_ACCESS_2_INDEX_READ_BIT,                              kNoLayout,                                        false, false, true,  0, VK_BUFFER_USAGE_INDEX_BUFFER_BIT},
    {"IndirectBuffer",            VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT,        VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT,                   kNoLayout,                                        false, false, true,  0, VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT},
    {"UniformGraphics",           kGraphicsShaders,                             VK_ACCESS_2_UNIFORM_READ_BIT,                            kNoLayout,                                        false, false, true,  0, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT},
    {"UniformCompute",            VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,       VK_ACCESS_2_UNIFORM_READ_BIT,                            kNoLayout,                                        false, false, true,  0, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT},
    {"StorageBufferReadCompute",  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,       VK_ACCESS_2_SHADER_STORAGE_READ_BIT,                     kNoLayout,                                        false, false, true,  0, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT},
    {"StorageBufferWriteCompute", VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,       VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,                    kNoLayout,                                        true,  false, true,  0, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT},
    {"StorageBufferReadGraphics", kGraphicsShaders,                             VK_ACCESS_2_SHADER_STORAGE_READ_BIT,                     kNoLayout,                                        false, false, true,  0, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT},
    {"StorageBufferReadWriteGraphics", kGraphicsShaders,                             VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, kNoLayout,                                        true,  false, true,  0, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT},
    {"HostRead",                  VK_PIPELINE_STAGE_2_HOST_BIT,                 VK_ACCESS_2_HOST_READ_BIT,                               kNoLayout,                                        false, false, true,  0, 0},
    // Presentation is ordered by the present semaphore, so the barrier only changes the layout.
    {"Present",                   VK_PIPELINE_STAGE_2_NONE,                     VK_ACCESS_2_NONE,                                        VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,                  false, true,  false, 0, 0},
}};
// clang-format on

std::string joinBits(uint64_t mask, std::initializer_list<std::pair<uint64_t, const char*>> names) {
    if (mask == 0) return "NONE";
    std::string out;
    for (const auto& [bit, name] : names) {
        if ((mask & bit) != bit || bit == 0) continue;
        if (!out.empty()) out += '|';
        out += name;
        mask &= ~bit;
    }
    if (mask != 0) {
        if (!out.empty()) out += '|';
        out += "0x" + [](uint64_t v) {
            char buf[20];
            std::snprintf(buf, sizeof buf, "%llx", static_cast<unsigned long long>(v));
            return std::string(buf);
        }(mask);
    }
    return out;
}

} // namespace

const AccessInfo& accessInfo(Access access) {
    const size_t i = size_t(access);
    if (i >= kTable.size())
        throw Error("accessInfo: access value " + std::to_string(i) + " is out of range");
    return kTable[i];
}

VkAccessFlags2 writeBits(VkAccessFlags2 access) {
    constexpr VkAccessFlags2 kWrites =
        VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
        VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
        VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_HOST_WRITE_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;
    return access & kWrites;
}

const char* layoutName(VkImageLayout layout) {
    switch (layout) {
    case VK_IMAGE_LAYOUT_UNDEFINED:
        return "UNDEFINED";
    case VK_IMAGE_LAYOUT_GENERAL:
        return "GENERAL";
    case VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL:
        return "COLOR_ATTACHMENT";
    case VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL:
        return "DEPTH_STENCIL_ATTACHMENT";
    case VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL:
        return "DEPTH_STENCIL_READ_ONLY";
    case VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL:
        return "SHADER_READ_ONLY";
    case VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL:
        return "TRANSFER_SRC";
    case VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL:
        return "TRANSFER_DST";
    case VK_IMAGE_LAYOUT_PREINITIALIZED:
        return "PREINITIALIZED";
    case VK_IMAGE_LAYOUT_PRESENT_SRC_KHR:
        return "PRESENT_SRC";
    case VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL:
        return "READ_ONLY";
    case VK_IMAGE_LAYOUT_ATTACHMENT_OPTIMAL:
        return "ATTACHMENT";
    default:
        return "OTHER_LAYOUT";
    }
}

std::string stageNames(VkPipelineStageFlags2 stages) {
    return joinBits(stages,
                    {{VK_PIPELINE_STAGE_2_PRE_RASTERIZATION_SHADERS_BIT, "PRE_RASTER_SHADERS"},
                     {VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT, "EARLY_TESTS"},
                     {VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT, "LATE_TESTS"},
                     {VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, "TOP"},
                     {VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT, "DRAW_INDIRECT"},
                     {VK_PIPELINE_STAGE_2_VERTEX_INPUT_BIT, "VERTEX_INPUT"},
                     {VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT, "VERTEX"},
                     {VK_PIPELINE_STAGE_2_TESSELLATION_CONTROL_SHADER_BIT, "TESS_CONTROL"},
                     {VK_PIPELINE_STAGE_2_TESSELLATION_EVALUATION_SHADER_BIT, "TESS_EVALUATION"},
                     {VK_PIPELINE_STAGE_2_GEOMETRY_SHADER_BIT, "GEOMETRY"},
                     {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, "FRAGMENT"},
                     {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, "COLOR_OUTPUT"},
                     {VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, "COMPUTE"},
                     {VK_PIPELINE_STAGE_2_TRANSFER_BIT, "TRANSFER"},
                     {VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, "BOTTOM"},
                     {VK_PIPELINE_STAGE_2_HOST_BIT, "HOST"},
                     {VK_PIPELINE_STAGE_2_ALL_GRAPHICS_BIT, "ALL_GRAPHICS"},
                     {VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, "ALL_COMMANDS"},
                     {VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT, "INDEX_INPUT"},
                     {VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT, "VERTEX_ATTRIBUTE_INPUT"}});
}

std::string accessNames(VkAccessFlags2 access) {
    return joinBits(access, {{VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT, "INDIRECT_READ"},
                             {VK_ACCESS_2_INDEX_READ_BIT, "INDEX_READ"},
                             {VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT, "VERTEX_ATTRIBUTE_READ"},
                             {VK_ACCESS_2_UNIFORM_READ_BIT, "UNIFORM_READ"},
                             {VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, "SAMPLED_READ"},
                             {VK_ACCESS_2_SHADER_STORAGE_READ_BIT, "STORAGE_READ"},
                             {VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, "STORAGE_WRITE"},
                             {VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT, "COLOR_READ"},
                             {VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, "COLOR_WRITE"},
                             {VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT, "DEPTH_READ"},
                             {VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, "DEPTH_WRITE"},
                             {VK_ACCESS_2_TRANSFER_READ_BIT, "TRANSFER_READ"},
                             {VK_ACCESS_2_TRANSFER_WRITE_BIT, "TRANSFER_WRITE"},
                             {VK_ACCESS_2_HOST_READ_BIT, "HOST_READ"},
                             {VK_ACCESS_2_HOST_WRITE_BIT, "HOST_WRITE"},
                             {VK_ACCESS_2_SHADER_READ_BIT, "SHADER_READ"},
                             {VK_ACCESS_2_SHADER_WRITE_BIT, "SHADER_WRITE"},
                             {VK_ACCESS_2_MEMORY_READ_BIT, "MEMORY_READ"},
                             {VK_ACCESS_2_MEMORY_WRITE_BIT, "MEMORY_WRITE"}});
}

} // namespace texel
