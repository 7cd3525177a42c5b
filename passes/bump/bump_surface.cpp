#include "passes/bump/bump_surface.h"

#include "engine/core/error.h"
#include "engine/mesh/teapot.h"
#include "engine/scene/solid_texture.h"
#include "passes/frame/parametric_surface.h"
#include "passes/height/height_field.h"

namespace texel {

std::vector<ParamDecl> bumpHeightParams() {
    // Procedural bump: the material's solid texture as the height (height_field.h).
    return heightFieldParams();
}

void checkBumpMesh(const MeshInstance& mesh) { checkSolidHeight(mesh.material); }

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
