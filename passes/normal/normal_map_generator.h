#pragma once
// The derived normal map (normal_map = "derived"): a compute pass that turns a material's height
// field into a tangent-space normal map, run once per asset in GpuScene's upload (a
// DerivedImageRecorder, supplied by FrameRenderer), then the box mip chain of passes/mipgen.
// Level 0, in the OpenGL green convention (shaders/normal/derive.comp.glsl):
//   n = normalize(-a.x dh/ds, +a.y dh/dt, 1),  a = height_scale * |uv_scale| / 2
// (s along the image's +x, t along +v = down the image; dh/ds, dh/dt per unit of the tiled
// coordinate: like bump, central differences one texel apart with repeat wrapping for a height
// image, the exact gradient at the texel centres for a built-in function). The 2 is the built-in
// plane's |Pu| = |Pv| (P = 2 (u - 1/2, 0, v - 1/2)): on the plane the slope of
// F = height_scale (h + height_bias) per object unit along T is a.x dh/ds, so this map gives
// bump's normal of the same keys. On other surfaces it is a tangent-space map like any other:
// its slopes do not follow the surface's size.
// The map has the height image's size, or kFunctionNormalMapSize^2 for a built-in function.
#include "passes/height/height_image_pass.h"

#include <glm/glm.hpp>

namespace texel {

constexpr uint32_t kFunctionNormalMapSize = 256;

// The `a` above for a material.
glm::vec2 derivedNormalStrength(const Material& material);

class NormalMapGenerator {
  public:
    NormalMapGenerator(Context& ctx, SamplerCache& samplers, MipGenerator& mips);
    // What a material with normal_map = "derived" needs (nullopt for any other material).
    std::optional<DerivedImage> plan(const Material& material, const Image* height) const;
    // Level 0 of `target` from the height field, then its mip chain; returns the final handle.
    ImageHandle record(RenderGraph& graph, const Material& material, ImageHandle height,
                       ImageHandle target, const ImageDesc& desc);
    // The DerivedImageRecorder GpuScene takes; `this` must outlive the upload.
    DerivedImageRecorder recorder();

  private:
    MipGenerator& mips_;
    HeightImagePass pass_;
};

} // namespace texel
