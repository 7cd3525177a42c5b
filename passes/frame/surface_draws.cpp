#include "passes/frame/surface_draws.h"

#include "passes/frame/mesh_draw.h"
#include "passes/frame/surface_pass.h"

namespace texel {
namespace {

// One sampled read per stage that samples the image.
void declareSampled(PassBuilder& b, const SurfaceBinding& binding) {
    for (VkShaderStageFlagBits stage :
         {VK_SHADER_STAGE_VERTEX_BIT, VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT,
          VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT, VK_SHADER_STAGE_GEOMETRY_BIT,
          VK_SHADER_STAGE_FRAGMENT_BIT})
        if (binding.stages & stage) b.sample(binding.image, stage);
}

} // namespace

void readBindings(PassBuilder& b, const std::vector<SurfaceBinding>& bindings) {
    for (const SurfaceBinding& binding : bindings) {
        switch (binding.kind) {
        case SurfaceBinding::Kind::SampledImage:
            declareSampled(b, binding);
            break;
        case SurfaceBinding::Kind::UniformBuffer:
            b.read(binding.buffer, Access::UniformGraphics);
            break;
        case SurfaceBinding::Kind::StorageBuffer:
            b.read(binding.buffer, Access::StorageBufferReadGraphics);
            break;
        }
    }
}

BindingWrites::BindingWrites(const PassResources& res,
                             const std::vector<SurfaceBinding>& bindings) {
    for (const SurfaceBinding& b : bindings) {
        if (b.kind == SurfaceBinding::Kind::SampledImage) {
            images_.push_back(
                {b.sampler, res.view(b.image), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
            writes_.push_back(imageWrite(b.binding, &images_.back()));
        } else {
            buffers_.push_back({res.buffer(b.buffer), 0, b.range});
            writes_.push_back(bufferWrite(b.binding, &buffers_.back(),
                                          b.kind == SurfaceBinding::Kind::UniformBuffer
                                              ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER
                                              : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER));
        }
    }
}

void addSurfacePass(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                    const std::string& name, std::vector<SurfaceDraw> draws) {
    struct Data {
        SurfaceTargets targets;
        std::vector<DrawResources> meshes; // parallel to draws
    };
    const Data& data = graph.addPass<Data>(
        frame.passName(name), PassKind::Graphics,
        [&](PassBuilder& b, Data& out) {
            out.targets = SurfaceTargets::declare(b, frame);
            for (const SurfaceDraw& draw : draws) {
                const DrawResources& r = frame.scene.draws[draw.index];
                readMesh(b, r);
                readBindings(b, draw.bindings);
                out.meshes.push_back(r);
            }
        },
        [&scene, draws](const PassResources& res, const Data& d, VkCommandBuffer cmd) {
            const SurfaceDescriptors frameSet(res, d.targets);
            for (size_t k = 0; k < draws.size(); ++k) {
                const SurfaceDraw& draw = draws[k];
                BindingWrites descriptors(res, draw.bindings);
                descriptors.add(frameSet.uniformsWrite());
                descriptors.add(frameSet.shadowMapsWrite());
                draw.pipeline->bind(cmd);
                draw.pipeline->push(cmd, descriptors.writes());
                draw.pipeline->pushConstantBytes(cmd, draw.constants.data(),
                                                 uint32_t(draw.constants.size()));
                drawMesh(cmd, res, d.meshes[k], scene.draws()[draw.index], draw.instances);
            }
        });
    data.targets.storeInto(frame);
}

} // namespace texel
