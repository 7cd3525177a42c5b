#pragma once
// What every surface technique's graphics pass shares: it draws engine/mesh vertices into the
// frame's colour (HDR, or the display: FrameVariant::display) and depth targets (the first pass
// clears them), reads the frame uniforms
// (binding 0) and the shadow maps (kShadowMapsBinding), and its pipelines see both faces.
// A technique adds its own bindings, push constants and specialization constants.
#include "engine/render/frame_data.h"
#include "engine/render/mesh_vertex_layout.h"
#include "passes/frame/frame_resources.h"

#include <string>
#include <vector>

namespace texel {

// The common state of a surface pipeline; `bindings` are the technique's own (besides 0 and
// the shadow maps), lighting specialized for the frame.
inline GraphicsPipelineDesc surfacePipelineDesc(std::string name, std::vector<ShaderCode> shaders,
                                                std::vector<DescriptorBinding> bindings,
                                                uint32_t pushConstantBytes,
                                                const FrameVariant& variant) {
    GraphicsPipelineDesc desc;
    desc.name = std::move(name);
    desc.shaders = std::move(shaders);
    desc.bindings = {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                      VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT},
                     shadowMapsBinding()};
    desc.bindings.insert(desc.bindings.end(), bindings.begin(), bindings.end());
    desc.pushConstantBytes = pushConstantBytes;
    specializeLighting(desc.specialization, variant);
    desc.vertices = meshVertexLayout();
    desc.colorFormats = {variant.colorFormat()};
    desc.depthFormat = kDepthFormat;
    desc.cullMode = VK_CULL_MODE_NONE; // open surfaces are seen from both sides
    return desc;
}

struct SurfaceTargets {
    ImageHandle color, depth, shadowMaps;
    BufferHandle uniforms;
    VkSampler shadowSampler = VK_NULL_HANDLE;

    // In a pass's setup.
    static SurfaceTargets declare(PassBuilder& b, FrameResources& frame) {
        SurfaceTargets t;
        t.color = frame.colorAttachment(b);
        t.depth = frame.depthAttachment(b);
        t.uniforms = b.read(frame.uniforms, Access::UniformGraphics);
        t.shadowMaps = b.read(frame.shadowMaps, Access::SampledFragment);
        t.shadowSampler = frame.shadowSampler;
        return t;
    }
    // After the pass is added: later passes draw over what it wrote.
    void storeInto(FrameResources& frame) const {
        frame.hdr = color;
        frame.depth = depth;
    }
};

// In a pass's execute: the descriptor infos of binding 0 and the shadow maps, alive as long as
// this object (VkWriteDescriptorSet points at them).
struct SurfaceDescriptors {
    SurfaceDescriptors(const PassResources& res, const SurfaceTargets& t)
        : uniforms{res.buffer(t.uniforms), 0, sizeof(FrameUniforms)},
          shadowMaps{t.shadowSampler, res.view(t.shadowMaps),
                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL} {}
    VkWriteDescriptorSet uniformsWrite() const { return bufferWrite(0, &uniforms); }
    VkWriteDescriptorSet shadowMapsWrite() const {
        return imageWrite(kShadowMapsBinding, &shadowMaps);
    }
    VkDescriptorBufferInfo uniforms;
    VkDescriptorImageInfo shadowMaps;
};

} // namespace texel
