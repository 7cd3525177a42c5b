#pragma once
// A Scene made ready for the GPU: meshes in device-local vertex/index buffers, textures as
// sampled images with full mip chains (function textures are evaluated in the shader), and the
// per-draw constants and mapping uniforms. Uploading runs one
// render graph of transfer passes; afterwards every resource is in its sampled/vertex state.
#include "engine/render/frame_data.h"
#include "engine/resources/buffer.h"
#include "engine/resources/image.h"
#include "engine/scene/scene.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace texel {

struct GpuMesh {
    Buffer vertices;
    Buffer indices;
    uint32_t indexCount = 0;
};

struct GpuDraw {
    const GpuMesh* mesh = nullptr;
    const Image* texture = nullptr; // a 1x1 placeholder for function textures (not sampled)
    const Buffer* mapping = nullptr; // MappingUniforms, uniform buffer
    DrawConstants constants;
    const MeshInstance* instance = nullptr;
};

class GpuScene {
  public:
    GpuScene(Context& ctx, Allocator& allocator, const Scene& scene);

    const Scene& scene() const { return scene_; }
    const std::vector<GpuDraw>& draws() const { return draws_; }
    FrameUniforms frameUniforms(float aspect) const { return makeFrameUniforms(scene_, aspect); }

  private:
    Scene scene_;
    std::vector<std::unique_ptr<GpuMesh>> meshes_;
    std::vector<std::unique_ptr<Buffer>> mappings_; // one MappingUniforms per draw
    std::map<std::string, std::unique_ptr<Image>> textures_; // by built-in name or path
    std::vector<GpuDraw> draws_;
};

} // namespace texel
