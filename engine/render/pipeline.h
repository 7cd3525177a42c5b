#pragma once
// Pipeline builders: the few choices a texel pass makes about a pipeline, with defaults for
// the rest. Descriptor set 0 of every pipeline is a push-descriptor set (VK_KHR_push_descriptor),
// so passes push their resources per draw and no descriptor pools exist.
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

  private:
    void release();
    Context* ctx_ = nullptr;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkDescriptorSetLayout set_ = VK_NULL_HANDLE;
    VkPipelineBindPoint bindPoint_ = VK_PIPELINE_BIND_POINT_GRAPHICS;
};

struct VertexLayout {
    uint32_t stride = 0;
    std::vector<VkVertexInputAttributeDescription> attributes; // binding 0
};

struct GraphicsPipelineDesc {
    std::string name;
    std::vector<ShaderCode> shaders;
    std::vector<DescriptorBinding> bindings;
    uint32_t pushConstantBytes = 0;
    VertexLayout vertices; // empty = no vertex input (full-screen pass)
    std::vector<VkFormat> colorFormats;
    VkFormat depthFormat = VK_FORMAT_UNDEFINED; // UNDEFINED = no depth
    bool depthTest = true;
    bool depthWrite = true;
    VkCullModeFlags cullMode = VK_CULL_MODE_BACK_BIT;
    VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    bool alphaBlend = false;
};

struct ComputePipelineDesc {
    std::string name;
    ShaderCode shader;
    std::vector<DescriptorBinding> bindings;
    uint32_t pushConstantBytes = 0;
};

Pipeline createGraphicsPipeline(Context& ctx, const GraphicsPipelineDesc& desc);
Pipeline createComputePipeline(Context& ctx, const ComputePipelineDesc& desc);

// Descriptor-write helpers for push descriptors.
VkWriteDescriptorSet imageWrite(uint32_t binding, const VkDescriptorImageInfo* info,
                                VkDescriptorType type = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER);
VkWriteDescriptorSet bufferWrite(uint32_t binding, const VkDescriptorBufferInfo* info,
                                 VkDescriptorType type = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER);

} // namespace texel
