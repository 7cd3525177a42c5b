#pragma once
// height = "solid" where a technique reads its height as an image (passes/height/height_field.h:
// normal and the parallax family, which read the height over uv; and texture = "spectral" for
// every technique): the procedural height baked once per material in GpuScene's upload into a
// 2D image over one tile of s, with its full mip chain (passes/mipgen, box), bound as the draw's
// "height" image, so every height technique reads it through its existing image path (and the
// images derived from a height, the normal map and relief's max-mip quadtree, derive from it).
// It must come before the recorders that derive from a height (the normal map, the quadtree, the
// min-max chain) and after the solid volume's (texture spectral3d's height is baked from it).
//   - a solid texture that is a function of the point (noise, fbm, turbulence, wood, marble,
//     sines; analytic), or texture spectral3d's volume (its trilinear value at level 0, the
//     volume the solid volume recorder made: passes/procedural/solid_volume.h, read through
//     shaders/common/solid_volume.glsl), into an RGBA32F image of height_resolution^2 texels, by
//     height_space:
//     "uv": h(s) = solidHeight(kind, (s, 0)) (the fragment shaders' own function,
//       solid_textures.glsl) at the centre of each texel of one tile of s
//       (shaders/procedural/bake_height.comp.glsl): the 2D procedural (parallax marches in
//       texture space, so its height must be a function of s). A function that is not periodic
//       in s (noise, wood, marble, sines with non-integer frequencies) repeats that one tile.
//     "object": the lecture's t(x, y, z) on the surface: the mesh is drawn over its uv square
//       (each triangle at its uv, interpolating the object-space point;
//       bake_height_object.vert/.frag.glsl) and the same function is evaluated at that point for
//       each texel centre the triangles cover, then uncovered texels within kHeightDilation of a
//       covered one take its value (dilate_height.comp.glsl), so bilinear taps and mip boxes at
//       a chart's border read the chart. Limits: the uv must be one-to-one into [0, 1]^2 (where
//       triangles overlap in uv, e.g. the teapot's patches or a cylinder's caps over its side,
//       the last drawn wins; uv outside the square is clipped); on both sides of a uv seam the
//       height is the surface's, but the mip levels above kHeightDilation's reach blend across
//       the chart's border; and the point is the triangle's, not a curved surface's (the
//       vertex positions' barycentric blend).
//   - texture = "spectral": its 1/f^beta field (passes/procedural/spectral_field.h, the same
//     FFT, seed and size as the colour) as a spectral_size^2 RGBA16F image with its mip chain.
#include "engine/render/gpu_scene.h"
#include "engine/render/pipeline.h"
#include "engine/resources/sampler_cache.h"
#include "passes/mipgen/mip_generator.h"

#include <deque>
#include <map>
#include <optional>
#include <string>

namespace texel {

class SpectralFieldSynth;

// Texels per side of a baked function height by default (height_resolution; the derived
// normal map's and quadtree's size).
inline constexpr uint32_t kProceduralHeightSize = 512;
// Texels an object-space bake's charts are dilated by.
inline constexpr int kHeightDilation = 4;

// The key naming the material's baked height among the scene's derived images (every number
// the bake reads; an object-space bake is keyed by its mesh as well, in plan()), for a material
// with isBakedHeight.
std::string bakedHeightKey(const Material& material);
// Texels per side of the material's baked height: height_resolution, or spectral_size.
uint32_t bakedHeightSize(const Material& material);

class ProceduralHeightBaker {
  public:
    ProceduralHeightBaker(Context& ctx, Allocator& allocator, SamplerCache& samplers,
                          MipGenerator& mips, SpectralFieldSynth& spectral);
    // The height image a material with isBakedHeight needs on `mesh` (nullopt otherwise);
    // InputError naming the key when the device cannot hold it.
    std::optional<DerivedImage> plan(const Material& material, const Image* height,
                                     const DerivedMesh& mesh) const;
    // Level 0 of `target` from the material's procedural height, then its mip chain.
    ImageHandle record(RenderGraph& graph, const Material& material, ImageHandle height,
                       ImageHandle target, const ImageDesc& desc, const DerivedMesh& mesh);
    DerivedImageRecorder recorder(); // `this` must outlive the upload

  private:
    // By TEXEL_SOLID_* (texture spectral3d's: the VOLUME variant, reading binding 5).
    const Pipeline& pipeline(int kind);
    const Pipeline& objectPipeline(int kind); // the mesh over its uv
    const Pipeline& dilatePipeline();
    // Level 0 of `target` at the object points of the mesh over its uv, dilated (`volume`:
    // texture spectral3d's, else invalid).
    ImageHandle recordObjectSpace(RenderGraph& graph, BufferHandle mapping, ImageHandle volume,
                                  int kind, ImageHandle target, const ImageDesc& desc,
                                  const DerivedMesh& mesh);
    Context& ctx_;
    Allocator& allocator_;
    MipGenerator& mips_;
    SpectralFieldSynth& spectral_;
    VkSampler volumeSampler_;                 // the material module's for a baked volume
    std::map<int, Pipeline> pipelines_;       // by TEXEL_SOLID_*
    std::map<int, Pipeline> objectPipelines_; // by TEXEL_SOLID_*
    Pipeline dilate_;
    std::deque<Buffer> uniforms_; // each bake's MappingUniforms, alive past its upload
};

// The recorder FrameRenderer puts first among its derived images, owning its baker.
DerivedImageRecorder proceduralHeightRecorder(Context& ctx, Allocator& allocator,
                                              SamplerCache& samplers, MipGenerator& mips,
                                              SpectralFieldSynth& spectral);

} // namespace texel
