#pragma once
// The C++ side of the material module (shaders/common/surface_material.glsl), the one source
// of every surface technique's base colour: a typed MaterialKey resolved once from a Material
// (the mapping, inverse, seam, function texture and filter, reduced to the choices the shader's
// code depends on), the module's fixed descriptor bindings and specialization-constant ids,
// and a draw's descriptors for them. A technique's pipeline key holds a MaterialKey, its
// pipeline layout adds materialDescriptorBindings(), its draws materialBindings(); its own
// bindings are kFirstTechniqueBinding..kLastTechniqueBinding, its own constant ids below
// kFirstMaterialConstantId (docs/architecture.md, "The material module").
#include "engine/render/gpu_scene.h"
#include "engine/render/pipeline.h"
#include "engine/resources/sampler_cache.h"
#include "engine/scene/scene.h"
#include "passes/frame/surface_draws.h"

#include <glm/mat2x2.hpp>

#include <compare>
#include <string>
#include <vector>

namespace texel {

struct FrameResources;

// The module's bindings (set 0); 0 is the frame's uniforms, 15 the shadow maps.
constexpr uint32_t kBaseTextureBinding = 1;  // sampler2D
constexpr uint32_t kMappingBinding = 2;      // MappingUniforms
constexpr uint32_t kSatTableBinding = 3;     // storage buffer
constexpr uint32_t kSatMeanBinding = 4;      // storage buffer
constexpr uint32_t kSolidTextureBinding = 5; // sampler3D (a placeholder until solid textures)
constexpr uint32_t kFirstTechniqueBinding = 6, kLastTechniqueBinding = 14;

// The module's specialization constants: ids 40..47 (40 UBER, 41 MAPPING, 42 INVERSE, 43 SEAM,
// 44 FUNCTION, 45 FILTER, 46 SOLID; 47 reserved). A technique's own ids are below 40.
constexpr uint32_t kFirstMaterialConstantId = 40, kLastMaterialConstantId = 47;

// MaterialKey::solid's TEXEL_SOLID_BAKED (solid_textures.glsl): the module samples the
// material's baked volume at binding 5, whatever function it holds.
inline constexpr int kSolidBaked = 16;

struct MaterialKey {
    // The shader's TEXEL_MAP_*, TEXEL_INVERSE_*, TEXEL_SEAM_*, TEXEL_FN_*, TEXEL_FILTER_* values.
    int mapping = 0, inverse = 0, seam = 0, function = 0, filter = 2;
    // TEXEL_SOLID_* (engine/scene/solid_texture.h's SolidTexture): a solid texture replaces the
    // mapped one, so the fields above keep their defaults then. 16 = baked, flag 32 = at uv.
    int solid = 0;
    // Measurement only (FrameVariant::uber, forward): choices read from MappingUniforms at run
    // time; the key then keeps only the filter family.
    bool uber = false;
    // lighting.glsl's TEXEL_SHININESS (kShininessConstantId): the material's shininess when it is
    // a whole number 1..4095, whose power the shader then takes by multiplies; 0 for any other:
    // pow with the pushed exponent. Not the base colour's, but a per-draw
    // choice of the material that every lit technique's key already carries this way.
    int shininess = 0;
    // surface_material.glsl's MATERIAL_GREY: the base colour is a grey baked volume's one channel
    // and the material's colour is grey (r = g = b), so the shader reads the colour as .rrr and
    // every channel's shading is one computation (the same picture). Only such materials: a
    // colour edit on any other stays a value.
    bool grey = false;
    auto operator<=>(const MaterialKey&) const = default;

    // Draws that run the same code share a key (e.g. the seam is ignored for uv mapping, the
    // four sampler filters of an image are one key: the sampler filters).
    static MaterialKey of(const Material& material, bool uber = false);
    // Sets constant ids 40..47 and lighting.glsl's shininess (kShininessConstantId).
    void specialize(SpecializationConstants& constants) const;
    // For pipeline names: "map0 inv0 seam0 fn1 filter2" (and " n32" for a whole shininess).
    std::string name() const;
};

// MaterialKey::shininess of a material's shininess: the whole exponents 1..4095, else 0.
int shininessConstantOf(float shininess);

// The module's bindings for a pipeline's layout (fragment stage).
std::vector<DescriptorBinding> materialDescriptorBindings();

// Which of a draw's texture reads happen at its own surface, where its mesh's footprints are the
// sampled ones: then MaterialSamplers::bindings may choose a sampler per view from the mesh's
// plane (footprint_anisotropy.h, solid_magnification.h). Parallax reads its image at the
// surface's uv derivatives (s0's) but its solid at the relief's point; displacement and fur draw
// other surfaces than the mesh.
struct MaterialFootprint {
    bool image = true; // the colour image is read with the surface uv's derivatives
    bool solid = true; // a baked solid volume is read at the surface's object point
};

// A draw's material samplers, resolved once (MaterialSamplers::resolve), and what the per-view
// choices of MaterialSamplers::bindings need.
struct MaterialSampling {
    VkSampler base = VK_NULL_HANDLE; // the material's filter (MaterialSamplers::of)
    // An anisotropic image on a planar uv-mapped mesh: the trilinear sampler bound in a view
    // whose footprints are at most kIsotropicRatio anisotropic, with texels per uv unit
    // (the image's size times R(uv_rotate) diag(uv_scale)). Null otherwise.
    VkSampler isotropic = VK_NULL_HANDLE;
    glm::dmat2 texelsPerUv{0.0};
    // A baked solid at the object point on a flat mesh: level-0 texels per object unit
    // (solid_resolution / (2 solid_bake_extent)) for solidVolumeMagnified; 0 otherwise.
    float solidTexelsPerUnit = 0.0f;
};

// The base texture's sampler for a material's filter: created once per filter (SamplerCache).
class MaterialSamplers {
  public:
    MaterialSamplers(Context& ctx, SamplerCache& samplers);
    // InputError naming the filter when no technique knows it (checked by the scene before).
    VkSampler of(const Material& material) const;
    // A technique's other image of the material (a normal, occlusion or emissive map; its
    // parameter's value `image`): a glTF image's sampler filters (nearest, bilinear, else
    // trilinear) and wrap modes (withModelImageWrap); trilinear and REPEAT for an image file.
    VkSampler forImage(const std::string& image) const;
    // A draw's samplers and what bindings() needs of its mesh and material.
    MaterialSampling resolve(const Material& material, const GpuDraw& draw,
                             MaterialFootprint footprint = {}) const;
    // The draw's descriptors for the module's bindings in this view (frame.camera, extent):
    // materialBindings with the sampler each view may choose for the same picture or a closer
    // one -- trilinear for an anisotropic image whose footprints are all but round
    // (footprintAnisotropyBound <= kIsotropicRatio), level 0 alone for a baked volume that is
    // magnified at every pixel (solidVolumeMagnified). FrameVariant's switches turn either off.
    std::vector<SurfaceBinding> bindings(const FrameResources& frame, const GpuDraw& draw,
                                         const DrawResources& r,
                                         const MaterialSampling& sampling) const;
    // A baked solid texture's volume (binding 5): trilinear through its mips, CLAMP_TO_EDGE, so
    // outside the baked box it holds its faces' texels at every level with no clamp in the
    // shader (surface_material.glsl's materialBakedSolid).
    VkSampler solid() const { return solid_; }
    // The same at level 0 only (maxLod 0), for a draw whose volume is magnified at every pixel
    // (solidVolumeMagnified, passes/material/solid_magnification.h): the same picture there.
    VkSampler solidLevelZero() const { return solidLevelZero_; }

  private:
    SamplerCache& samplers_;
    float maxAnisotropy_;
    VkSampler solid_, solidLevelZero_;
};

// `s` with the wrap modes a model image name carries (engine/scene/model_images.h, "&wrap=S,T":
// glTF's REPEAT, MIRRORED_REPEAT, CLAMP_TO_EDGE on u and v); unchanged for any other name.
SamplerDesc withModelImageWrap(SamplerDesc s, const std::string& image);

// One draw's descriptors for the module's bindings, in binding order.
std::vector<SurfaceBinding> materialBindings(const DrawResources& r, VkSampler baseSampler,
                                             VkSampler solidSampler);

} // namespace texel
