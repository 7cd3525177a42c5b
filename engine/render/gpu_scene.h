#pragma once
// A Scene made ready for the GPU: meshes in device-local vertex/index buffers, textures as
// sampled images with full mip chains (function textures are evaluated in the shader; "baked:"
// textures are generated images), summed-area tables of the images a `sat` material uses, and the
// per-draw constants and mapping uniforms. Uploading runs one
// render graph (transfer passes, and compute passes for mip chains); afterwards every resource is
// in its sampled/vertex state.
#include "engine/render/frame_data.h"
#include "engine/render/upload.h"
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

// Storage for the summed-area table of an image texture's linear values (filter = sat): float32
// RGBA per texel of (texel - mean), row-major, and the mean (vec4), as passes/sat writes them.
// The forward pass generates it once, in its first frame (ForwardPass::record): the SAT of the
// stored sRGB bytes would average encoded values, so it is built from a linear RGBA32F copy of
// level 0 (docs/filtering.md).
struct GpuSat {
    Buffer table;
    Buffer mean;
};

struct GpuDraw {
    const GpuMesh* mesh = nullptr;
    const Image* texture = nullptr;  // a 1x1 placeholder for function textures (not sampled)
    const Buffer* mapping = nullptr; // MappingUniforms, uniform buffer
    const GpuSat* sat = nullptr;     // the texture's SAT, or a 1-texel placeholder (not read)
    DrawConstants constants;
    const MeshInstance* instance = nullptr;
};

class GpuScene {
  public:
    // Image textures get their mip chains from `mips` where it takes them (the compute box chain
    // of passes/mipgen, from FrameRenderer), otherwise from vkCmdBlitImage.
    GpuScene(Context& ctx, Allocator& allocator, const Scene& scene,
             const MipChainRecorder& mips = {});

    const Scene& scene() const { return scene_; }
    const std::vector<GpuDraw>& draws() const { return draws_; }
    // The zero placeholder bound as the SAT of draws that do not filter with one.
    const GpuSat* noSat() const { return noSat_.get(); }
    FrameUniforms frameUniforms(float aspect) const { return makeFrameUniforms(scene_, aspect); }

  private:
    Scene scene_;
    std::vector<std::unique_ptr<GpuMesh>> meshes_;
    std::vector<std::unique_ptr<Buffer>> mappings_;          // one MappingUniforms per draw
    std::map<std::string, std::unique_ptr<Image>> textures_; // by built-in name or path
    std::map<std::string, std::unique_ptr<GpuSat>> sats_;    // by texture, for filter = sat
    std::unique_ptr<GpuSat> noSat_;                          // bound where no SAT is read
    std::vector<GpuDraw> draws_;
};

} // namespace texel
