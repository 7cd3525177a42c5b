#include "engine/render/pipeline.h"
#include "engine/render/shader_substitute.h"

#include "engine/core/error.h"
#include "engine/render/pipeline_count.h"
#include "engine/vk/check.h"

#include <cstring>
#include <set>
#include <utility>

namespace texel {
namespace {

VkShaderModule createModule(Context& ctx, std::span<const uint32_t> spirv) {
    std::vector<uint32_t> substituted; // a hot-reloaded shader (shader_substitute.h)
    if (const ShaderSubstitute& substitute = shaderSubstitute()) {
        substituted = substitute(spirv);
        if (!substituted.empty()) spirv = substituted;
    }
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

const char* stageName(VkShaderStageFlagBits stage) {
    switch (stage) {
    case VK_SHADER_STAGE_VERTEX_BIT:
        return "vertex";
    case VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT:
        return "tessellation control";
    case VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT:
        return "tessellation evaluation";
    case VK_SHADER_STAGE_GEOMETRY_BIT:
        return "geometry";
    case VK_SHADER_STAGE_FRAGMENT_BIT:
        return "fragment";
    case VK_SHADER_STAGE_COMPUTE_BIT:
        return "compute";
    default:
        return "other";
    }
}

// Desc mistakes are Errors; what this device cannot do is an InputError (the user picked the
// technique or the device). Both name the pipeline. Returns whether it is tessellated.
bool checkGraphicsDesc(Context& ctx, const GraphicsPipelineDesc& d) {
    const std::string who = "pipeline '" + d.name + "': ";
    VkShaderStageFlags present = 0;
    for (const ShaderCode& s : d.shaders) {
        if (!(s.stage & VK_SHADER_STAGE_ALL_GRAPHICS))
            throw Error(who + "a graphics pipeline takes no " + stageName(s.stage) + " shader");
        if (present & s.stage) throw Error(who + "two " + stageName(s.stage) + " shaders");
        present |= s.stage;
    }
    const DeviceFeatures& f = ctx.features();
    auto need = [&](bool have, const std::string& what, const char* feature) {
        if (!have)
            throw InputError(who + what + " needs the " + feature + " feature, which " +
                             ctx.deviceName() + " lacks");
    };
    const bool tesc = present & VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT;
    const bool tese = present & VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT;
    if (tesc != tese) throw Error(who + "tessellation needs a control and an evaluation shader");
    if (tesc) {
        need(f.tessellationShader, "tessellation", "tessellationShader");
        // TRIANGLE_LIST is the default, i.e. "not set": tessellation replaces it.
        if (d.topology != VK_PRIMITIVE_TOPOLOGY_PATCH_LIST &&
            d.topology != VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST)
            throw Error(who + "a tessellated pipeline's topology must be PATCH_LIST");
        VkPhysicalDeviceProperties props;
        vkGetPhysicalDeviceProperties(ctx.physicalDevice(), &props);
        const uint32_t maxPoints = props.limits.maxTessellationPatchSize;
        if (d.patchControlPoints == 0 || d.patchControlPoints > maxPoints)
            throw Error(who + "patchControlPoints " + std::to_string(d.patchControlPoints) +
                        " is not in 1.." + std::to_string(maxPoints));
    } else if (d.topology == VK_PRIMITIVE_TOPOLOGY_PATCH_LIST) {
        throw Error(who + "PATCH_LIST topology without tessellation shaders");
    }
    if (present & VK_SHADER_STAGE_GEOMETRY_BIT)
        need(f.geometryShader, "a geometry shader", "geometryShader");
    if (d.polygonMode != VK_POLYGON_MODE_FILL)
        need(f.fillModeNonSolid, "a LINE or POINT polygon mode", "fillModeNonSolid");
    if (d.depthBias.enable && d.depthBias.clamp != 0.0f)
        need(f.depthBiasClamp, "a depth bias clamp", "depthBiasClamp");
    if (!d.colorBlends.empty()) {
        if (d.alphaBlend) throw Error(who + "set alphaBlend or colorBlends, not both");
        if (d.colorBlends.size() != d.colorFormats.size())
            throw Error(who + std::to_string(d.colorBlends.size()) + " colorBlends for " +
                        std::to_string(d.colorFormats.size()) + " colour attachments");
        for (const ColorBlend& b : d.colorBlends)
            if (!(b == d.colorBlends.front()))
                need(f.independentBlend, "attachments blending differently", "independentBlend");
    }
    std::set<uint32_t> bindings;
    if (d.vertices.stride) bindings.insert(0);
    for (const VertexBinding& b : d.vertexBindings)
        if (!bindings.insert(b.binding).second)
            throw Error(who + "vertex binding " + std::to_string(b.binding) +
                        " is declared twice (`vertices` is binding 0)");
    return tesc;
}

VkPipelineShaderStageCreateInfo stageInfo(VkShaderStageFlagBits stage, VkShaderModule module,
                                          const VkSpecializationInfo* spec) {
    VkPipelineShaderStageCreateInfo st{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    st.stage = stage;
    st.module = module;
    st.pName = "main";
    st.pSpecializationInfo = spec;
    return st;
}

// The vertex input state with the arrays it points into (hence not copyable).
class VertexInput {
  public:
    explicit VertexInput(const GraphicsPipelineDesc& d) {
        if (d.vertices.stride)
            add(0, d.vertices.stride, VK_VERTEX_INPUT_RATE_VERTEX, d.vertices.attributes);
        for (const VertexBinding& b : d.vertexBindings)
            add(b.binding, b.stride, b.inputRate, b.attributes);
        state_.vertexBindingDescriptionCount = uint32_t(bindings_.size());
        state_.pVertexBindingDescriptions = bindings_.data();
        state_.vertexAttributeDescriptionCount = uint32_t(attributes_.size());
        state_.pVertexAttributeDescriptions = attributes_.data();
    }
    VertexInput(const VertexInput&) = delete;
    VertexInput& operator=(const VertexInput&) = delete;
    const VkPipelineVertexInputStateCreateInfo* state() const { return &state_; }

  private:
    void add(uint32_t binding, uint32_t stride, VkVertexInputRate rate,
             const std::vector<VkVertexInputAttributeDescription>& attributes) {
        bindings_.push_back({binding, stride, rate});
        for (VkVertexInputAttributeDescription a : attributes) {
            a.binding = binding;
            attributes_.push_back(a);
        }
    }
    std::vector<VkVertexInputBindingDescription> bindings_;
    std::vector<VkVertexInputAttributeDescription> attributes_;
    VkPipelineVertexInputStateCreateInfo state_{
        VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
};

std::vector<VkPipelineColorBlendAttachmentState> blendStates(const GraphicsPipelineDesc& d) {
    std::vector<ColorBlend> wanted = d.colorBlends;
    if (wanted.empty())
        wanted.assign(d.colorFormats.size(),
                      d.alphaBlend ? ColorBlend::alpha() : ColorBlend::opaque());
    std::vector<VkPipelineColorBlendAttachmentState> out;
    for (const ColorBlend& c : wanted)
        out.push_back({c.enable, c.srcColor, c.dstColor, c.colorOp, c.srcAlpha, c.dstAlpha,
                       c.alphaOp, c.writeMask});
    return out;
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
    notePipelineCreation(d.name);
    const bool tessellated = checkGraphicsDesc(ctx, d);
    VkDescriptorSetLayout set;
    VkPipelineLayout layout;
    createLayouts(ctx, d.bindings, d.pushConstantBytes, set, layout);

    const VkSpecializationInfo spec = d.specialization.info();
    std::vector<VkShaderModule> modules;
    std::vector<VkPipelineShaderStageCreateInfo> stages;
    for (const ShaderCode& s : d.shaders) {
        modules.push_back(createModule(ctx, s.spirv));
        stages.push_back(
            stageInfo(s.stage, modules.back(), d.specialization.empty() ? nullptr : &spec));
    }

    const VertexInput vertices(d);
    VkPipelineInputAssemblyStateCreateInfo assembly{
        VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = tessellated ? VK_PRIMITIVE_TOPOLOGY_PATCH_LIST : d.topology;
    VkPipelineTessellationStateCreateInfo tessellation{
        VK_STRUCTURE_TYPE_PIPELINE_TESSELLATION_STATE_CREATE_INFO};
    tessellation.patchControlPoints = d.patchControlPoints;
    VkPipelineViewportStateCreateInfo viewport{
        VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo raster{
        VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = d.polygonMode;
    raster.cullMode = d.cullMode;
    // Projection flips y (Vulkan clip space is y-down), so CCW-from-outside stays front-facing.
    raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE; // dynamic: the pass's (see below)
    raster.depthBiasEnable = d.depthBias.enable;
    raster.depthBiasConstantFactor = d.depthBias.constant;
    raster.depthBiasSlopeFactor = d.depthBias.slope;
    raster.depthBiasClamp = d.depthBias.clamp;
    raster.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo multisample{
        VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineDepthStencilStateCreateInfo depth{
        VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    depth.depthTestEnable = d.depthFormat != VK_FORMAT_UNDEFINED && d.depthTest;
    depth.depthWriteEnable = d.depthFormat != VK_FORMAT_UNDEFINED && d.depthWrite;
    depth.depthCompareOp = d.depthCompareOp;

    const std::vector<VkPipelineColorBlendAttachmentState> blends = blendStates(d);
    VkPipelineColorBlendStateCreateInfo blend{
        VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blend.attachmentCount = uint32_t(blends.size());
    blend.pAttachments = blends.data();
    // The front face is the render pass's (a mirrored view renders clockwise): the graph sets
    // it when rendering begins (PassBuilder::frontFace), so one pipeline serves every view.
    VkDynamicState dynamics[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR,
                                 VK_DYNAMIC_STATE_FRONT_FACE};
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = 3;
    dynamic.pDynamicStates = dynamics;

    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = uint32_t(d.colorFormats.size());
    rendering.pColorAttachmentFormats = d.colorFormats.data();
    rendering.depthAttachmentFormat = d.depthFormat;

    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    info.pNext = &rendering;
    info.stageCount = uint32_t(stages.size());
    info.pStages = stages.data();
    info.pVertexInputState = vertices.state();
    info.pInputAssemblyState = &assembly;
    info.pTessellationState = tessellated ? &tessellation : nullptr;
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
    notePipelineCreation(d.name);
    VkDescriptorSetLayout set;
    VkPipelineLayout layout;
    createLayouts(ctx, d.bindings, d.pushConstantBytes, set, layout);
    VkShaderModule module = createModule(ctx, d.shader.spirv);
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    const VkSpecializationInfo spec = d.specialization.info();
    info.stage =
        stageInfo(VK_SHADER_STAGE_COMPUTE_BIT, module, d.specialization.empty() ? nullptr : &spec);
    info.layout = layout;
    VkPipeline pipeline;
    VkResult result =
        vkCreateComputePipelines(ctx.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline);
    vkDestroyShaderModule(ctx.device(), module, nullptr);
    TEXEL_VK(result);
    ctx.setName(VK_OBJECT_TYPE_PIPELINE, uint64_t(pipeline), d.name);
    return Pipeline(ctx, pipeline, layout, set, VK_PIPELINE_BIND_POINT_COMPUTE);
}

ColorBlend ColorBlend::alpha() {
    ColorBlend b;
    b.enable = true;
    b.srcColor = VK_BLEND_FACTOR_SRC_ALPHA;
    b.dstColor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    b.srcAlpha = VK_BLEND_FACTOR_ONE;
    b.dstAlpha = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    return b;
}

ColorBlend ColorBlend::additive() {
    ColorBlend b;
    b.enable = true;
    b.dstColor = VK_BLEND_FACTOR_ONE;
    b.dstAlpha = VK_BLEND_FACTOR_ONE;
    return b;
}

void SpecializationConstants::set(uint32_t id, int32_t value) {
    uint32_t word;
    std::memcpy(&word, &value, 4);
    setWord(id, word);
}

void SpecializationConstants::set(uint32_t id, float value) {
    uint32_t word;
    std::memcpy(&word, &value, 4);
    setWord(id, word);
}

void SpecializationConstants::setWord(uint32_t id, uint32_t word) {
    for (size_t i = 0; i < entries_.size(); ++i)
        if (entries_[i].constantID == id) {
            words_[i] = word; // setting an id again replaces its value
            return;
        }
    entries_.push_back({id, uint32_t(4 * words_.size()), 4});
    words_.push_back(word);
}

VkSpecializationInfo SpecializationConstants::info() const {
    return {uint32_t(entries_.size()), entries_.data(), 4 * words_.size(), words_.data()};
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

static ShaderSubstitute& substituteSlot() {
    static ShaderSubstitute substitute;
    return substitute;
}

void setShaderSubstitute(ShaderSubstitute substitute) { substituteSlot() = std::move(substitute); }
const ShaderSubstitute& shaderSubstitute() { return substituteSlot(); }

} // namespace texel
