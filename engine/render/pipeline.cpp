#include "engine/render/pipeline.h"

#include "engine/vk/check.h"

#include <utility>

namespace texel {
namespace {

VkShaderModule createModule(Context& ctx, std::span<const uint32_t> spirv) {
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = spirv.size_bytes();
    info.pCode = spirv.data();
    VkShaderModule module;
    TEXEL_VK(vkCreateShaderModule(ctx.device(), &info, nullptr, &module));
    return module;
}

// Set 0 = push descriptors; one push-constant range visible to every stage.
void createLayouts(Context& ctx, const std::vector<DescriptorBinding>& bindings, uint32_t pushBytes,
                   VkDescriptorSetLayout& set, VkPipelineLayout& layout) {
    std::vector<VkDescriptorSetLayoutBinding> b;
    for (const DescriptorBinding& d : bindings)
        b.push_back({d.binding, d.type, 1, d.stages, nullptr});
    VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    setInfo.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
    setInfo.bindingCount = uint32_t(b.size());
    setInfo.pBindings = b.data();
    TEXEL_VK(vkCreateDescriptorSetLayout(ctx.device(), &setInfo, nullptr, &set));

    VkPushConstantRange range{VK_SHADER_STAGE_ALL, 0, pushBytes};
    VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    info.setLayoutCount = 1;
    info.pSetLayouts = &set;
    info.pushConstantRangeCount = pushBytes ? 1 : 0;
    info.pPushConstantRanges = &range;
    TEXEL_VK(vkCreatePipelineLayout(ctx.device(), &info, nullptr, &layout));
}

} // namespace

Pipeline::Pipeline(Context& ctx, VkPipeline p, VkPipelineLayout l, VkDescriptorSetLayout s,
                   VkPipelineBindPoint bp)
    : ctx_(&ctx), pipeline_(p), layout_(l), set_(s), bindPoint_(bp) {}

Pipeline::~Pipeline() {
    release();
}

Pipeline::Pipeline(Pipeline&& o) noexcept {
    *this = std::move(o);
}

Pipeline& Pipeline::operator=(Pipeline&& o) noexcept {
    if (this != &o) {
        release();
        ctx_ = std::exchange(o.ctx_, nullptr);
        pipeline_ = std::exchange(o.pipeline_, VK_NULL_HANDLE);
        layout_ = std::exchange(o.layout_, VK_NULL_HANDLE);
        set_ = std::exchange(o.set_, VK_NULL_HANDLE);
        bindPoint_ = o.bindPoint_;
    }
    return *this;
}

void Pipeline::release() {
    if (!ctx_) return;
    vkDestroyPipeline(ctx_->device(), pipeline_, nullptr);
    vkDestroyPipelineLayout(ctx_->device(), layout_, nullptr);
    vkDestroyDescriptorSetLayout(ctx_->device(), set_, nullptr);
    ctx_ = nullptr;
}

void Pipeline::push(VkCommandBuffer cmd, std::span<const VkWriteDescriptorSet> writes) const {
    ctx_->pushDescriptorSet(cmd, bindPoint_, layout_, 0, uint32_t(writes.size()), writes.data());
}

Pipeline createGraphicsPipeline(Context& ctx, const GraphicsPipelineDesc& d) {
    VkDescriptorSetLayout set;
    VkPipelineLayout layout;
    createLayouts(ctx, d.bindings, d.pushConstantBytes, set, layout);

    std::vector<VkShaderModule> modules;
    std::vector<VkPipelineShaderStageCreateInfo> stages;
    for (const ShaderCode& s : d.shaders) {
        modules.push_back(createModule(ctx, s.spirv));
        VkPipelineShaderStageCreateInfo st{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
        st.stage = s.stage;
        st.module = modules.back();
        st.pName = "main";
        stages.push_back(st);
    }

    VkVertexInputBindingDescription binding{0, d.vertices.stride, VK_VERTEX_INPUT_RATE_VERTEX};
    VkPipelineVertexInputStateCreateInfo vertexInput{
        VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    if (d.vertices.stride) {
        vertexInput.vertexBindingDescriptionCount = 1;
        vertexInput.pVertexBindingDescriptions = &binding;
        vertexInput.vertexAttributeDescriptionCount = uint32_t(d.vertices.attributes.size());
        vertexInput.pVertexAttributeDescriptions = d.vertices.attributes.data();
    }
    VkPipelineInputAssemblyStateCreateInfo assembly{
        VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = d.topology;
    VkPipelineViewportStateCreateInfo viewport{
        VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo raster{
        VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = d.cullMode;
    // Projection flips y (Vulkan clip space is y-down), so CCW-from-outside stays front-facing.
    raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    raster.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo multisample{
        VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineDepthStencilStateCreateInfo depth{
        VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    depth.depthTestEnable = d.depthFormat != VK_FORMAT_UNDEFINED && d.depthTest;
    depth.depthWriteEnable = d.depthFormat != VK_FORMAT_UNDEFINED && d.depthWrite;
    depth.depthCompareOp = VK_COMPARE_OP_LESS_OR_EQUAL;

    std::vector<VkPipelineColorBlendAttachmentState> blends(d.colorFormats.size());
    for (auto& b : blends) {
        b.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                           VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
        if (d.alphaBlend) {
            b.blendEnable = VK_TRUE;
            b.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
            b.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
            b.colorBlendOp = VK_BLEND_OP_ADD;
            b.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
            b.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
            b.alphaBlendOp = VK_BLEND_OP_ADD;
        }
    }
    VkPipelineColorBlendStateCreateInfo blend{
        VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blend.attachmentCount = uint32_t(blends.size());
    blend.pAttachments = blends.data();
    VkDynamicState dynamics[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = 2;
    dynamic.pDynamicStates = dynamics;

    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = uint32_t(d.colorFormats.size());
    rendering.pColorAttachmentFormats = d.colorFormats.data();
    rendering.depthAttachmentFormat = d.depthFormat;

    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    info.pNext = &rendering;
    info.stageCount = uint32_t(stages.size());
    info.pStages = stages.data();
    info.pVertexInputState = &vertexInput;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = &depth;
    info.pColorBlendState = &blend;
    info.pDynamicState = &dynamic;
    info.layout = layout;
    VkPipeline pipeline;
    VkResult result =
        vkCreateGraphicsPipelines(ctx.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline);
    for (VkShaderModule m : modules)
        vkDestroyShaderModule(ctx.device(), m, nullptr);
    TEXEL_VK(result);
    ctx.setName(VK_OBJECT_TYPE_PIPELINE, uint64_t(pipeline), d.name);
    return Pipeline(ctx, pipeline, layout, set, VK_PIPELINE_BIND_POINT_GRAPHICS);
}

Pipeline createComputePipeline(Context& ctx, const ComputePipelineDesc& d) {
    VkDescriptorSetLayout set;
    VkPipelineLayout layout;
    createLayouts(ctx, d.bindings, d.pushConstantBytes, set, layout);
    VkShaderModule module = createModule(ctx, d.shader.spirv);
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    info.stage.module = module;
    info.stage.pName = "main";
    info.layout = layout;
    VkPipeline pipeline;
    VkResult result =
        vkCreateComputePipelines(ctx.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline);
    vkDestroyShaderModule(ctx.device(), module, nullptr);
    TEXEL_VK(result);
    ctx.setName(VK_OBJECT_TYPE_PIPELINE, uint64_t(pipeline), d.name);
    return Pipeline(ctx, pipeline, layout, set, VK_PIPELINE_BIND_POINT_COMPUTE);
}

VkWriteDescriptorSet imageWrite(uint32_t binding, const VkDescriptorImageInfo* info,
                                VkDescriptorType type) {
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstBinding = binding;
    w.descriptorCount = 1;
    w.descriptorType = type;
    w.pImageInfo = info;
    return w;
}

VkWriteDescriptorSet bufferWrite(uint32_t binding, const VkDescriptorBufferInfo* info,
                                 VkDescriptorType type) {
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstBinding = binding;
    w.descriptorCount = 1;
    w.descriptorType = type;
    w.pBufferInfo = info;
    return w;
}

} // namespace texel
