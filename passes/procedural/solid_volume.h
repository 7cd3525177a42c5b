#pragma once
// solid_eval = "baked" (engine/scene/solid_texture.h): a material's solid texture evaluated once
// per texel of a 3D RGBA16F image of solid_resolution^3 texels over the object-space cube
// [-solid_bake_extent, +solid_bake_extent]^3, by one compute dispatch
// (shaders/procedural/bake_solid.comp.glsl, the fragment shaders' own function) in GpuScene's
// upload (a DerivedImageRecorder FrameRenderer supplies). The material module samples it as
// its sampler3D (kSolidVolumeImage). One level: the analytic path has no footprint filter either.
#include "engine/render/gpu_scene.h"
#include "engine/render/pipeline.h"

#include <map>
#include <optional>

namespace texel {

class SolidVolumeBaker {
  public:
    explicit SolidVolumeBaker(Context& ctx);
    // The volume a baked solid material needs (nullopt otherwise); InputError naming
    // solid_resolution when the device cannot make a 3D image that large.
    std::optional<DerivedImage> plan(const Material& material, const Image* height) const;
    // The dispatch filling `target`; returns its final handle.
    ImageHandle record(RenderGraph& graph, const Material& material, ImageHandle height,
                       ImageHandle target, const ImageDesc& desc);
    // The DerivedImageRecorder GpuScene takes; `this` must outlive the upload.
    DerivedImageRecorder recorder();

  private:
    const Pipeline& pipeline(int kind);
    Context& ctx_;
    std::map<int, Pipeline> pipelines_; // by TEXEL_SOLID_*
};

} // namespace texel
