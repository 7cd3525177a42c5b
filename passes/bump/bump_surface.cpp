#include "passes/bump/bump_surface.h"

#include "engine/core/error.h"
#include "engine/mesh/teapot.h"
#include "engine/scene/solid_texture.h"
#include "passes/frame/parametric_surface.h"
#include "passes/height/height_field.h"

namespace texel {

std::vector<ParamDecl> bumpHeightParams() {
    std::vector<ParamDecl> params = heightFieldParams();
    // Procedural bump: the material's solid texture as the height (height_field.h).
    params[0].choices.push_back(kSolidHeight);
    params[0].doc += "; or solid: the material's solid texture (noise, fbm, turbulence) at the "
                     "object point, with the noise's analytic gradient (procedural bump)";
    return params;
}

void checkBumpMesh(const MeshInstance& mesh) {
    const Material& m = mesh.material;
    if (m.params.isImage("height") || m.params.choice("height") != kSolidHeight) return;
    const SolidTexture kind = solidTextureOf(m.texture);
    if (kind != SolidTexture::Noise && kind != SolidTexture::Fbm &&
        kind != SolidTexture::Turbulence)
        throw InputError("material.height 'solid' is the material's solid texture: "
                         "material.texture must be noise, fbm or turbulence, got '" +
                         m.texture + "'");
    if (isSolidAtUv(m) || isBakedSolid(m))
        throw InputError("material.height 'solid' needs solid_space 'object' and solid_eval "
                         "'analytic' (its gradient is the noise's own)");
}

void checkBumpDraw(const GpuScene& scene, uint32_t i, const std::string& technique) {
    if (!scene.draws()[i].mesh->hasUVs)
        throw InputError("technique '" + technique +
                         "' needs the mesh's uv (Pu, Pv): this OBJ has no texture coordinates");
}

BumpSurfaceKey bumpSurfaceKeyOf(const MeshInstance& mesh) {
    return {int(parametricSurfaceOf(mesh, true)), heightFieldKind(mesh.material)};
}

void specializeBumpSurface(SpecializationConstants& s, const BumpSurfaceKey& key) {
    s.set(0, int32_t(key.surface));
    s.set(1, int32_t(key.height));
    // bump.vert.glsl: the teapot's patches own consecutive vertices.
    s.set(4, int32_t((kTeapotSegments + 1) * (kTeapotSegments + 1)));
}

std::vector<DescriptorBinding> bumpSurfaceDescriptorBindings() {
    return {{6, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
            {7, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT}};
}

void appendBumpSurfaceBindings(std::vector<SurfaceBinding>& out, const DrawResources& r,
                               VkSampler heightSampler) {
    out.push_back(SurfaceBinding::sampled(6, imageOrTexture(r, "height"), heightSampler));
    out.push_back(SurfaceBinding::storage(7, r.patches.valid() ? r.patches : r.satTable));
}

} // namespace texel
