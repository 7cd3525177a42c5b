#pragma once
// The graphics pass every plain surface technique records: its draws, each a mesh with its own
// pipeline variant, push constants and bindings, into the frame's HDR colour and depth
// (surface_pass.h has the targets and the pipeline state they share). A technique builds the
// list of SurfaceDraws; this declares what they read to the graph and issues them, so the
// setup and the descriptor writes cannot disagree.
#include "engine/graph/render_graph.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/pipeline.h"
#include "passes/frame/frame_resources.h"

#include <cstddef>
#include <cstring>
#include <deque>
#include <string>
#include <vector>

namespace texel {

// One of the technique's own descriptors (the frame's uniforms and shadow maps are added).
struct SurfaceBinding {
    enum class Kind { SampledImage, UniformBuffer, StorageBuffer };
    uint32_t binding = 0;
    Kind kind = Kind::SampledImage;
    ImageHandle image; // SampledImage: read by `stages`
    VkSampler sampler = VK_NULL_HANDLE;
    BufferHandle buffer; // UniformBuffer / StorageBuffer: read by graphics stages
    VkDeviceSize range = VK_WHOLE_SIZE;
    // The shader stages sampling `image` (each declared to the graph, so a vertex, geometry or
    // tessellation stage's reads are ordered after the image's writes too).
    VkShaderStageFlags stages = VK_SHADER_STAGE_FRAGMENT_BIT;

    static SurfaceBinding sampled(uint32_t binding, ImageHandle image, VkSampler sampler,
                                  VkShaderStageFlags stages = VK_SHADER_STAGE_FRAGMENT_BIT) {
        return {binding, Kind::SampledImage, image, sampler, {}, VK_WHOLE_SIZE, stages};
    }
    static SurfaceBinding uniform(uint32_t binding, BufferHandle buffer, VkDeviceSize range) {
        return {binding, Kind::UniformBuffer, {}, VK_NULL_HANDLE, buffer, range};
    }
    static SurfaceBinding storage(uint32_t binding, BufferHandle buffer,
                                  VkDeviceSize range = VK_WHOLE_SIZE) {
        return {binding, Kind::StorageBuffer, {}, VK_NULL_HANDLE, buffer, range};
    }
};

struct SurfaceDraw {
    uint32_t index = 0; // into GpuScene::draws() and FrameResources::scene.draws
    const Pipeline* pipeline = nullptr;
    std::vector<SurfaceBinding> bindings;
    std::vector<std::byte> constants; // push constants, at offset 0
    uint32_t instances = 1;           // instanced draws (fur's shells: one instance a shell)

    template <class T> void setConstants(const T& value) {
        constants.resize(sizeof(T));
        std::memcpy(constants.data(), &value, sizeof(T));
    }
};

// The draw's image for parameter `name`, or its base texture where the parameter names a
// built-in function (the shader reads no image then, but the binding must hold one).
inline ImageHandle imageOrTexture(const DrawResources& r, const std::string& name) {
    auto it = r.images.find(name);
    return it != r.images.end() ? it->second : r.texture;
}

// In a pass's setup: reads every binding's image (in each stage that samples it) or buffer.
// addSurfacePass does this for its draws; a technique recording its own pass (displacement's
// tessellation stages, parallax's shadow caster) calls it itself.
void readBindings(PassBuilder& b, const std::vector<SurfaceBinding>& bindings);

// In a pass's execute: the descriptor writes of `bindings`, plus any added; the infos they point
// at live as long as this object.
class BindingWrites {
  public:
    BindingWrites(const PassResources& res, const std::vector<SurfaceBinding>& bindings);
    void add(const VkWriteDescriptorSet& write) { writes_.push_back(write); }
    const std::vector<VkWriteDescriptorSet>& writes() const { return writes_; }

  private:
    std::deque<VkDescriptorImageInfo> images_; // a deque: pointers stay valid as it grows
    std::deque<VkDescriptorBufferInfo> buffers_;
    std::vector<VkWriteDescriptorSet> writes_;
};

// Adds the pass `name` drawing `draws` in order; frame.hdr/depth move to its output versions.
void addSurfacePass(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                    const std::string& name, std::vector<SurfaceDraw> draws);

} // namespace texel
