#pragma once
// height = "solid" where a technique reads its height as an image (passes/height/height_field.h:
// normal and the parallax family, which read the height over uv; and texture = "spectral" for
// every technique): the procedural height baked once per material in GpuScene's upload into a
// 2D image over one tile of s, with its full mip chain (passes/mipgen, box), bound as the draw's
// "height" image, so every height technique reads it through its existing image path (and the
// images derived from a height, the normal map and relief's max-mip quadtree, derive from it).
// It must come first among GpuScene's DerivedImageRecorders.
//   - a solid texture that is a function of the point (noise, fbm, turbulence, wood, marble,
//     sines; solid_space = "uv", analytic): h(s) = solidHeight(kind, (s, 0)) (the fragment
//     shaders' own function, solid_textures.glsl) at the centre of each of kProceduralHeightSize^2
//     texels of an RGBA32F image (shaders/procedural/bake_height.comp.glsl). Evaluated in uv
//     directly (the 2D procedural), not at the object point of each texel: parallax marches in
//     texture space, so its height must be a function of s. A function that is not periodic in
//     s (noise, wood, marble, sines with non-integer frequencies) repeats that one tile.
//   - texture = "spectral": its 1/f^beta field (passes/procedural/spectral_field.h, the same
//     FFT, seed and size as the colour) as a spectral_size^2 RGBA16F image with its mip chain.
#include "engine/render/gpu_scene.h"
#include "engine/render/pipeline.h"
#include "passes/mipgen/mip_generator.h"

#include <deque>
#include <map>
#include <optional>
#include <string>

namespace texel {

class SpectralFieldSynth;

// Texels per side of a baked function height (the derived normal map's and quadtree's size).
inline constexpr uint32_t kProceduralHeightSize = 512;

// The key naming the material's baked height among the scene's derived images (every number
// the bake reads), for a material with isBakedHeight.
std::string bakedHeightKey(const Material& material);

class ProceduralHeightBaker {
  public:
    ProceduralHeightBaker(Context& ctx, Allocator& allocator, MipGenerator& mips,
                          SpectralFieldSynth& spectral);
    // The height image a material with isBakedHeight needs (nullopt otherwise).
    std::optional<DerivedImage> plan(const Material& material, const Image* height) const;
    // Level 0 of `target` from the material's procedural height, then its mip chain.
    ImageHandle record(RenderGraph& graph, const Material& material, ImageHandle height,
                       ImageHandle target, const ImageDesc& desc);
    DerivedImageRecorder recorder(); // `this` must outlive the upload

  private:
    const Pipeline& pipeline(int kind);
    Context& ctx_;
    Allocator& allocator_;
    MipGenerator& mips_;
    SpectralFieldSynth& spectral_;
    std::map<int, Pipeline> pipelines_; // by TEXEL_SOLID_*
    std::deque<Buffer> uniforms_;       // each bake's MappingUniforms, alive past its upload
};

// The recorder FrameRenderer puts first among its derived images, owning its baker.
DerivedImageRecorder proceduralHeightRecorder(Context& ctx, Allocator& allocator,
                                              MipGenerator& mips, SpectralFieldSynth& spectral);

} // namespace texel
