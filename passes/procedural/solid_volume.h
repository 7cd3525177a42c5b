#pragma once
// solid_eval = "baked" (engine/scene/solid_texture.h): a material's solid texture evaluated once
// per texel of a 3D image of solid_resolution^3 texels (solidVolumeFormat) over the object-space
// cube
// [-solid_bake_extent, +solid_bake_extent]^3, by one compute dispatch
// (shaders/procedural/bake_solid.comp.glsl, the fragment shaders' own function, reading the
// material's Mapping uniform: the solid numbers are more than 128 bytes of push constants) in
// GpuScene's upload (a DerivedImageRecorder FrameRenderer supplies). The material module samples it
// as its sampler3D (kSolidVolumeImage), with the implicit level of detail: the volume has its full
// 3D mip chain (solidVolumeLevels), each level a 2x2x2 box of the one below
// (shaders/procedural/downsample_volume.comp.glsl, 3 taps along an odd side), so a minified
// solid texture is filtered (the analytic path still point-samples); solid_mips = false keeps
// level 0 only.
#include "engine/render/gpu_scene.h"
#include "engine/render/pipeline.h"

#include <deque>
#include <map>
#include <optional>

namespace texel {

// Levels of a full chain of an n^3 volume (sides halve, rounding down, to 1).
uint32_t solidVolumeLevels(uint32_t n);

// The baked volume's format: RGBA for wood and marble, one channel for the grey kinds
// (isGreySolid: the same values in a quarter of the bytes; the material module reads r as the
// grey), 16-bit float or 8-bit UNORM by solid_precision.
VkFormat solidVolumeFormat(const Material& material);

class SpectralFieldSynth;

// texture = "spectral3d" (always baked) is the same volume made by `spectral`'s inverse 3D FFT
// instead of the bake's dispatch (passes/procedural/spectral_field.h), with the same 3D mip
// chain.
class SolidVolumeBaker {
  public:
    SolidVolumeBaker(Context& ctx, Allocator& allocator, SpectralFieldSynth* spectral = nullptr);
    // The volume a baked solid material needs (nullopt otherwise); InputError naming
    // solid_resolution when the device cannot make a 3D image that large.
    std::optional<DerivedImage> plan(const Material& material, const Image* height) const;
    // The dispatch filling level 0 of `target`, then one per level of its mip chain; returns
    // the final handle.
    ImageHandle record(RenderGraph& graph, const Material& material, ImageHandle height,
                       ImageHandle target, const ImageDesc& desc);
    // The DerivedImageRecorder GpuScene takes; `this` must outlive the upload.
    DerivedImageRecorder recorder();

  private:
    const Pipeline& pipeline(int kind, VkFormat format);
    const Pipeline& downsamplePipeline(VkFormat format);
    Context& ctx_;
    Allocator& allocator_;
    SpectralFieldSynth* spectral_;
    bool extendedFormats_ = false; // r16f / r8 storage images (the grey volumes)
    std::map<VkFormat, Pipeline> downsample_;
    std::map<std::pair<int, VkFormat>, Pipeline> pipelines_; // by TEXEL_SOLID_* and format
    std::deque<Buffer> uniforms_; // each bake's MappingUniforms, alive past its upload
};

} // namespace texel
