#pragma once
// Pipeline builders: the few choices a texel pass makes about a pipeline, with defaults for
// the rest (graphics: tessellation, geometry, instanced vertex input, depth bias, wireframe,
// per-attachment blending, specialization constants). Descriptor set 0 of every pipeline is a
// push-descriptor set (VK_KHR_push_descriptor), so passes push their resources per draw and no
// descriptor pools exist.
#include "engine/vk/context.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace texel {

struct ShaderCode {
    std::span<const uint32_t> spirv;
    VkShaderStageFlagBits stage;
};

// Wraps a compiled-in SPIR-V array: ShaderCode{spirvOf(spv_forward_mesh_vert),
// VK_SHADER_STAGE_VERTEX_BIT}.
template <size_t N> std::span<const uint32_t> spirvOf(const uint32_t (&words)[N]) {
    return {words, N};
}

struct DescriptorBinding {
    uint32_t binding;
    VkDescriptorType type;
    VkShaderStageFlags stages;
};

// A pipeline with its layout and push-descriptor set layout; destroyed with the object.
class Pipeline {
  public:
    Pipeline() = default;
    Pipeline(Context& ctx, VkPipeline pipeline, VkPipelineLayout layout, VkDescriptorSetLayout set,
             VkPipelineBindPoint bindPoint);
    ~Pipeline();
    Pipeline(Pipeline&& o) noexcept;
    Pipeline& operator=(Pipeline&& o) noexcept;

    VkPipeline handle() const { return pipeline_; }
    VkPipelineLayout layout() const { return layout_; }
    void bind(VkCommandBuffer cmd) const { vkCmdBindPipeline(cmd, bindPoint_, pipeline_); }
    void push(VkCommandBuffer cmd, std::span<const VkWriteDescriptorSet> writes) const;
    template <class T> void pushConstants(VkCommandBuffer cmd, const T& value) const {
        vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_ALL, 0, sizeof(T), &value);
    }
    void pushConstantBytes(VkCommandBuffer cmd, const void* data, uint32_t bytes) const {
        if (bytes) vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_ALL, 0, bytes, data);
    }

  private:
    void release();
    Context* ctx_ = nullptr;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkDescriptorSetLayout set_ = VK_NULL_HANDLE;
    VkPipelineBindPoint bindPoint_ = VK_PIPELINE_BIND_POINT_GRAPHICS;
};

// Binding 0's vertex layout (the common single-buffer case). Attribute `binding` fields are
// forced to 0.
struct VertexLayout {
    uint32_t stride = 0;
    std::vector<VkVertexInputAttributeDescription> attributes; // binding 0
};

// One more vertex buffer binding: its own stride and rate (INSTANCE = the attributes advance
// once per instance, e.g. a per-instance offset). Attribute `binding` fields are forced to
// `binding`.
struct VertexBinding {
    uint32_t binding = 0;
    uint32_t stride = 0;
    VkVertexInputRate inputRate = VK_VERTEX_INPUT_RATE_VERTEX;
    std::vector<VkVertexInputAttributeDescription> attributes;
};

// How one colour attachment blends. The default is opaque (blending off, all channels written);
// alpha() is what `alphaBlend` means (straight alpha, "over"); additive() sums (light
// accumulation).
struct ColorBlend {
    bool enable = false;
    VkBlendFactor srcColor = VK_BLEND_FACTOR_ONE;
    VkBlendFactor dstColor = VK_BLEND_FACTOR_ZERO;
    VkBlendOp colorOp = VK_BLEND_OP_ADD;
    VkBlendFactor srcAlpha = VK_BLEND_FACTOR_ONE;
    VkBlendFactor dstAlpha = VK_BLEND_FACTOR_ZERO;
    VkBlendOp alphaOp = VK_BLEND_OP_ADD;
    VkColorComponentFlags writeMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                                      VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;

    static ColorBlend opaque() { return {}; }
    friend bool operator==(const ColorBlend&, const ColorBlend&) = default;
    static ColorBlend alpha();
    static ColorBlend additive();
};

// Depth bias (polygon offset), for shadow maps: the rasterizer adds
//   o = constant * r + slope * max(|dz/dx|, |dz/dy|)
// to each fragment's depth, r being the format's smallest resolvable difference, then limits
// o to at most `clamp` (clamp > 0) or at least `clamp` (clamp < 0) (Vulkan spec, "Depth Bias").
// clamp != 0 needs the depthBiasClamp device feature.
struct DepthBias {
    bool enable = false;
    float constant = 0.0f;
    float slope = 0.0f;
    float clamp = 0.0f; // 0 = no clamp
};

// Specialization constants given to every stage of a pipeline (Vulkan lets all stages share
// one VkSpecializationInfo; a stage ignores ids it does not declare). Each value is 4 bytes,
// written as the shader declares it: desc.specialization.set(0, int32_t(mode)).
class SpecializationConstants {
  public:
    void set(uint32_t id, uint32_t value) { setWord(id, value); }
    void set(uint32_t id, int32_t value);
    void set(uint32_t id, float value);
    void set(uint32_t id, bool value) { setWord(id, value ? VK_TRUE : VK_FALSE); } // GLSL bool
    void set(uint32_t id, double) = delete; // say float(x): a double constant is 8 bytes

    bool empty() const { return entries_.empty(); }
    // Points into this object: valid while it lives and is not changed.
    VkSpecializationInfo info() const;

  private:
    void setWord(uint32_t id, uint32_t word);
    std::vector<VkSpecializationMapEntry> entries_;
    std::vector<uint32_t> words_;
};

// A graphics pipeline for dynamic rendering; viewport and scissor are dynamic (the graph sets
// them to the attachments' extent). Shader stages may be vertex, tessellation control +
// evaluation (both or neither), geometry and fragment (omit it for a depth-only pass).
// Desc mistakes throw Error naming the pipeline; a feature the device lacks (tessellation,
// geometry, non-fill polygon mode, depth-bias clamp, differing ColorBlends) throws InputError
// naming the pipeline and the feature.
struct GraphicsPipelineDesc {
    std::string name;
    std::vector<ShaderCode> shaders;
    std::vector<DescriptorBinding> bindings;
    uint32_t pushConstantBytes = 0;         // one range, visible to all stages
    SpecializationConstants specialization; // applied to every stage

    // Vertex input: `vertices` is binding 0 when its stride is non-zero; `vertexBindings` adds
    // others (a binding number used twice is an Error). Both empty = no vertex input
    // (full-screen pass, vertices from gl_VertexIndex).
    VertexLayout vertices;
    std::vector<VertexBinding> vertexBindings;
    VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    // Tessellation: with tesc + tese stages the topology becomes PATCH_LIST (left at the
    // default or set so; anything else is an Error) and each patch has this many control
    // points (1..maxTessellationPatchSize; required then, ignored otherwise).
    uint32_t patchControlPoints = 0;

    // Rasterization. LINE (wireframe) and POINT need the fillModeNonSolid device feature.
    VkPolygonMode polygonMode = VK_POLYGON_MODE_FILL;
    VkCullModeFlags cullMode = VK_CULL_MODE_BACK_BIT;
    DepthBias depthBias;

    // Attachments.
    std::vector<VkFormat> colorFormats;
    VkFormat depthFormat = VK_FORMAT_UNDEFINED; // UNDEFINED = no depth
    bool depthTest = true;
    bool depthWrite = true;
    // LESS_OR_EQUAL, as texel always used: a fragment at exactly the stored depth (the same
    // surface drawn again, e.g. after a depth pre-pass) passes.
    VkCompareOp depthCompareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
    // Blending: one ColorBlend per colour attachment (size must match colorFormats), or empty
    // for every attachment to be ColorBlend::alpha() if alphaBlend, else opaque. Setting both
    // is an Error.
    std::vector<ColorBlend> colorBlends;
    bool alphaBlend = false;
};

struct ComputePipelineDesc {
    std::string name;
    ShaderCode shader;
    std::vector<DescriptorBinding> bindings;
    uint32_t pushConstantBytes = 0;
    SpecializationConstants specialization;
};

Pipeline createGraphicsPipeline(Context& ctx, const GraphicsPipelineDesc& desc);
Pipeline createComputePipeline(Context& ctx, const ComputePipelineDesc& desc);

// Descriptor-write helpers for push descriptors.
VkWriteDescriptorSet imageWrite(uint32_t binding, const VkDescriptorImageInfo* info,
                                VkDescriptorType type = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER);
VkWriteDescriptorSet bufferWrite(uint32_t binding, const VkDescriptorBufferInfo* info,
                                 VkDescriptorType type = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER);

} // namespace texel
