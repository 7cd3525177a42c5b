#pragma once
// What every technique drawn with bump's perturbed normal shares (shaders/common/
// bump_normal.glsl): "bump" lights with it, "embm" reflects the environment off it. Its
// parameters (height, height_scale, height_bias), its per-draw choices (the surface's exact
// Pu, Pv and the height function: specialization constants 0, 1, and the vertex shader's 4),
// its bindings 6 (height image) and 7 (the teapot's patches), and the checks of a mesh.
#include "engine/render/gpu_scene.h"
#include "engine/render/pipeline.h"
#include "passes/frame/surface_draws.h"
#include "passes/technique.h"

#include <compare>
#include <string>
#include <vector>

namespace texel {

// height (a built-in function, an image, or solid: procedural bump), height_scale, height_bias.
std::vector<ParamDecl> bumpHeightParams();
// Refuses height = "solid" unless the texture is a grey solid texture evaluated analytically at
// the object point (TechniqueInfo::checkMesh).
void checkBumpMesh(const MeshInstance& mesh);
// InputError unless draw `i` has uv (the tangent frame's Pu, Pv); `technique` names the caller.
void checkBumpDraw(const GpuScene& scene, uint32_t i, const std::string& technique);

// The pipeline's choices of bump_normal.glsl.
struct BumpSurfaceKey {
    int surface = 0, height = 0; // ParametricSurface, heightFieldKind
    auto operator<=>(const BumpSurfaceKey&) const = default;
};
BumpSurfaceKey bumpSurfaceKeyOf(const MeshInstance& mesh);
void specializeBumpSurface(SpecializationConstants& s, const BumpSurfaceKey& key);

// The pipeline layout's bindings 6 and 7 (fragment stage).
std::vector<DescriptorBinding> bumpSurfaceDescriptorBindings();
// A draw's bindings 6 and 7: the height image (a function height field reads none: the base
// texture stands in) with `heightSampler`, and the teapot's patches (other meshes read none:
// the SAT placeholder, a zero storage buffer).
void appendBumpSurfaceBindings(std::vector<SurfaceBinding>& out, const DrawResources& r,
                               VkSampler heightSampler);

} // namespace texel
