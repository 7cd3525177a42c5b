#include "passes/material/binding_writes.h"

#include "engine/render/pipeline.h"

namespace texel {

void readBindings(PassBuilder& b, const std::vector<SurfaceBinding>& bindings) {
    for (const SurfaceBinding& binding : bindings) {
        switch (binding.kind) {
        case SurfaceBinding::Kind::SampledImage:
            b.read(binding.image, Access::SampledFragment);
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

} // namespace texel
