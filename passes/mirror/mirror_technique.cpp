#include "passes/mirror/mirror_technique.h"

#include "engine/core/error.h"
#include "engine/render/instance_mesh.h"
#include "engine/scene/toml_reader.h"
#include "passes/frame/surface_draws.h"
#include "passes/frame/surface_pass.h"
#include "passes/frame/view_culling.h"
#include "shaders/forward/mesh.vert.h"
#include "shaders/mirror/mirror.frag.h"

#include <cmath>

namespace texel {
namespace {

struct MirrorConstants {
    DrawConstants draw;
    glm::vec4 params; // xy 1 / the view's extent, z mirror_tint
};
static_assert(sizeof(MirrorConstants) <= 128, "push constants must fit the guaranteed 128 bytes");

} // namespace

std::vector<ParamDecl> mirrorParams() {
    return {numberParam("mirror_resolution", 0.05, 1, 1,
                        "the reflected view's size as a fraction of the view's (each side)"),
            numberParam("mirror_tint", 0, 1, 1,
                        "the mirror's reflectance, times the material's color")};
}

MeshPlane checkMirrorPlane(const MeshPlane& plane, const glm::mat4& model, float worldSize,
                           const std::string& meshName) {
    const MeshPlane world = transformPlane(plane, model);
    if (!world.valid())
        throw InputError(meshName + ": technique 'mirror' needs a planar mesh with an area; this "
                                    "one has none (or its transform flattens it)");
    const float tolerance = kMirrorPlanarTolerance * worldSize;
    if (!(world.deviation <= tolerance))
        throw InputError(meshName + ": technique 'mirror' needs a planar mesh: its vertices lie up "
                                    "to " +
                         formatNumber(world.deviation) + " from their plane, more than " +
                         formatNumber(tolerance) + " (" + formatNumber(kMirrorPlanarTolerance) +
                         " of its size)");
    return world;
}

std::optional<glm::vec4> mirrorPlane(const MeshPlane& plane, glm::vec3 eye) {
    glm::vec3 n = plane.normal;
    float d = -glm::dot(n, plane.point);
    const float side = glm::dot(n, eye) + d;
    if (std::abs(side) < 1e-6f) return std::nullopt;
    if (side < 0) n = -n, d = -d;
    return glm::vec4(n, d);
}

MirrorTechnique::MirrorTechnique(Context& ctx, SamplerCache& samplers) : ctx_(ctx) {
    SamplerDesc s;
    s.addressMode = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    s.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    sampler_ = samplers.get(s);
    // Unlit: the pipeline does not depend on the frame's shadows.
    GraphicsPipelineDesc desc = surfacePipelineDesc(
        "mirror",
        {{spirvOf(spv_forward_mesh_vert), VK_SHADER_STAGE_VERTEX_BIT},
         {spirvOf(spv_mirror_mirror_frag), VK_SHADER_STAGE_FRAGMENT_BIT}},
        {{6, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}},
        sizeof(MirrorConstants), FrameVariant{});
    pipeline_ = createGraphicsPipeline(ctx, desc);
}

namespace {

// The diagonal of the world bounds of `bounds` (object space) after `model`.
float worldDiagonal(const Bounds& bounds, const glm::mat4& model) {
    glm::vec3 low(INFINITY), high(-INFINITY);
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 c((corner & 1) ? bounds.max.x : bounds.min.x,
                          (corner & 2) ? bounds.max.y : bounds.min.y,
                          (corner & 4) ? bounds.max.z : bounds.min.z);
        const glm::vec3 w(model * glm::vec4(c, 1.0f));
        low = glm::min(low, w);
        high = glm::max(high, w);
    }
    return glm::length(high - low);
}

std::string meshName(const MeshInstance& mesh, uint32_t i) {
    return "'mesh." + std::to_string(i) + "' (" +
           (mesh.file.empty() ? mesh.shape : mesh.file.filename().string()) + ")";
}

} // namespace

void MirrorTechnique::prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                              const FrameVariant&) const {
    for (uint32_t i : draws) {
        const GpuDraw& draw = scene.draws()[i];
        const TechniqueParams& p = draw.instance->material.params;
        // Planar under the draw's transform now; an affine transform keeps a plane a plane, so
        // later transforms (live changes) need no new check.
        auto plane = planes_.find(draw.mesh);
        if (plane == planes_.end())
            plane = planes_.emplace(draw.mesh, fitPlane(instanceMesh(*draw.instance))).first;
        checkMirrorPlane(plane->second, draw.constants.model,
                         worldDiagonal(draw.mesh->bounds, draw.constants.model),
                         meshName(*draw.instance, i));
        resolved_.set(i, {float(p.number("mirror_resolution")), float(p.number("mirror_tint")),
                          plane->second});
    }
}

void MirrorTechnique::record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                             std::span<const uint32_t> draws) const {
    if (!frame.recordView) return; // inside a reflected view: one level deep
    std::vector<SurfaceDraw> list;
    for (uint32_t i : draws) {
        const Resolved& s = resolved_.at(i, "mirror");
        const auto plane = mirrorPlane(transformPlane(s.plane, scene.draws()[i].constants.model),
                                       frame.camera.position);
        if (!plane) continue; // seen edge-on from its own plane: nothing to reflect
        ViewDesc view;
        view.name = frame.passName("mirror " + std::to_string(i));
        view.camera = withObliqueNearPlane(reflectedView(frame.camera, *plane), *plane);
        view.extent = {std::max(1u, uint32_t(std::lround(frame.extent.width * s.resolution))),
                       std::max(1u, uint32_t(std::lround(frame.extent.height * s.resolution)))};
        // The reflected view leaves out what its frustum cannot show (the oblique near plane
        // culls everything behind the mirror), as a dynamic cube's faces do.
        view.hidden = {i};
        hideDrawsOutsideView(view, scene);
        const ViewOutput reflected = frame.recordView(graph, view);
        SurfaceDraw& d = list.emplace_back();
        d.index = i;
        d.pipeline = &pipeline_;
        d.setConstants(MirrorConstants{scene.draws()[i].constants,
                                       glm::vec4(1.0f / float(frame.extent.width),
                                                 1.0f / float(frame.extent.height), s.tint, 0)});
        d.bindings.push_back(SurfaceBinding::sampled(6, reflected.color, sampler_));
    }
    if (!list.empty()) addSurfacePass(graph, frame, scene, "mirror", std::move(list));
}

} // namespace texel
