#include "passes/fur/fur_technique.h"

#include "engine/core/error.h"
#include "engine/render/mesh_vertex_layout.h"
#include "passes/frame/mesh_draw.h"
#include "passes/frame/surface_draws.h"
#include "passes/frame/surface_pass.h"
#include "shaders/fur/fin.frag.h"
#include "shaders/fur/fin.geom.h"
#include "shaders/fur/fur_caster.frag.h"
#include "shaders/fur/fur_caster.vert.h"
#include "shaders/fur/fur_fin.vert.h"
#include "shaders/fur/fur_plain.frag.h"
#include "shaders/fur/fur_plain.vert.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace texel {
namespace {

// fur.vert.glsl's and fur.frag.glsl's constant ids.
enum : uint32_t {
    kBase = 0,
    kDensity = 1,
    kThickness = 2,
    kTaper = 3,
    kLengthVariation = 4,
    kAo = 5,
    kGravityExponent = 6,
    kSelfShadow = 7,
    kLengthMap = 8,
    kCoordinatesId = 9,
    kShading = 10,
    kShadowFilter = 11,
    kFinOpacity = 12,
    kLod = 13,
};

const std::vector<std::string> kShadowFilters = {"single", "pcf"};

const std::vector<std::string> kShadings = {"vertex", "pixel"};

const std::vector<std::string> kCoordinates = {"uv", "object"};

// strands.inc's LENGTH_MAP: 0 none, 1 an image file, 2 the built-in patches.
int lengthMapOf(const TechniqueParams& p) {
    if (p.isImage("fur_length_map")) return 1;
    return p.choice("fur_length_map") == "patches" ? 2 : 0;
}

// The length map (the base texture stands in when it is a built-in: the shader reads none).
SurfaceBinding lengthMapBinding(const DrawResources& r, VkSampler sampler) {
    return SurfaceBinding::sampled(kFurLengthMapBinding, imageOrTexture(r, "fur_length_map"),
                                   sampler);
}

} // namespace

std::vector<ParamDecl> furParams() {
    return {
        integerParam("shells", 1, 256, 32,
                     "shells over the base surface, drawn in one instanced draw; shell i is at "
                     "height i / shells of the fur"),
        numberParam("fur_length", 0.0, 10.0, 0.1,
                    "the fur's height above the surface, object units along the normal"),
        specialized(integerParam("fur_density", 1, 4096, 64,
                                 "strands per side of the uv square: one strand in each of "
                                 "fur_density x fur_density cells, at a hashed place in it")),
        specialized(numberParam("fur_thickness", 0.01, 1.0, 0.7,
                                "a strand's diameter at the root, in cell widths")),
        specialized(numberParam("fur_taper", 0.0, 1.0, 0.8,
                                "how much thinner a strand is at its tip: radius r0 (1 - "
                                "fur_taper t) at t from root 0 to tip 1")),
        specialized(numberParam("fur_length_variation", 0.0, 1.0, 0.3,
                                "each strand's length is fur_length (1 - fur_length_variation "
                                "xi), xi hashed uniform in [0, 1)")),
        numberParam("fur_gravity", -4.0, 4.0, 0.0,
                    "gravity (negative: lift): shell h moves fur_length fur_gravity "
                    "h^fur_gravity_exponent along world -y (in object units)"),
        specialized(numberParam("fur_gravity_exponent", 1.0, 8.0, 2.0,
                                "k of gravity's h^k: 1 a straight slanted strand, higher bends "
                                "it more toward the tip")),
        specialized(numberParam("fur_ao", 0.0, 1.0, 0.6,
                                "ambient occlusion toward the root: light and ambient times "
                                "mix(1 - fur_ao, 1, h) at height h")),
        specialized(numberParam("fur_self_shadow", 0.0, 10.0, 1.0,
                                "light through the fur above height h: exp(-fur_self_shadow "
                                "(1 - h) / N.L); 0 none")),
        imageParam("fur_length_map", MapKind::Height, {"none", "patches"},
                   "each strand's length times this at its root: none (1); patches (built-in "
                   "bald patches, periodic value noise over the fur coordinates); or a gray "
                   "image (black bald, white full length) read at the fur coordinates"),
        choiceParam("fur_coordinates", kCoordinates,
                    "where strands are placed: uv, the mesh's uv; object, the object position "
                    "projected along its normal's major axis (a box projection, for meshes "
                    "without uv; fur_density strands per object unit)"),
        choiceParam("fur_shading", kShadings,
                    "where Kajiya-Kay is evaluated: vertex, at each shell's vertices and "
                    "interpolated (T, L, E vary smoothly over a shell; the shadow map is still "
                    "read per pixel); pixel, at every pixel"),
        choiceParam("fur_shadow_filter", kShadowFilters,
                    "how the shells read a light's shadow map: single, one bilinear comparison "
                    "per pixel; pcf, the light's shadow_pcf grid (as opaque techniques read it, "
                    "at that many taps on every shell)"),
        integerParam("fur_shadow_shells", 1, 256, 8,
                     "shells drawn into the shadow maps (with the base surface): every "
                     "(shells / this)-th, alpha-tested; all of them when it is shells or more"),
        boolParam("fur_fins", true,
                  "fins (Lengyel et al. 2001): a quad of side-on strands standing on each edge "
                  "near the silhouette (a geometry shader), faded in as it turns to the eye, so "
                  "the outline stays furry where shells are seen edge-on"),
        specialized(numberParam("fur_fin_opacity", 0.0, 1.0, 0.5,
                                "a fin's opacity where it faces the eye (its strands, one per "
                                "cell along the edge, stand for the several a side view "
                                "crosses)")),
        specialized(numberParam(
            "fur_lod_distance", 0.0, 1e6, 0.0,
            "0: always shells; else beyond this distance from the eye to the mesh's origin "
            "(world units) the shells thin out as shells d0 / d (at least fur_lod_min_shells), "
            "fractional, each more opaque so the stack lets through as much: no popping (0 or "
            "not is a pipeline variant)")),
        integerParam("fur_lod_min_shells", 1, 256, 4,
                     "the fewest shells level of detail draws (with fur_lod_distance > 0)"),
        integerParam("fur_single_shell", 0, 256, 0,
                     "0: the base surface and every shell; k: shell k alone, without the base "
                     "surface (its coverage, for tests and figures)"),
    };
}

void checkFurMesh(const MeshInstance& mesh) {
    const TechniqueParams& p = mesh.material.params;
    if (p.integer("fur_single_shell") > p.integer("shells"))
        throw InputError("material.fur_single_shell " +
                         std::to_string(p.integer("fur_single_shell")) +
                         " names no shell: there are " + std::to_string(p.integer("shells")));
}

FurStrands FurStrands::of(const TechniqueParams& p) {
    return {p.integer("fur_density"),
            float(p.number("fur_thickness")),
            float(p.number("fur_taper")),
            float(p.number("fur_length_variation")),
            lengthMapOf(p),
            p.choiceIndex("fur_coordinates", kCoordinates)};
}

FurTechnique::FurTechnique(Context& ctx, SamplerCache& samplers)
    : ctx_(ctx), sampler_(samplers.get(SamplerDesc{})), materialSamplers_(ctx, samplers) {}

Pipeline FurTechnique::createPipeline(const Key& key) const {
    GraphicsPipelineDesc desc;
    const char* kinds[] = {"base", "shells", "shadow caster", "fins"};
    const std::string name = std::string("fur ") + kinds[int(key.kind)];
    if (key.kind == Kind::Caster) {
        desc.name = name;
        desc.shaders = {{spirvOf(spv_fur_fur_caster_vert), VK_SHADER_STAGE_VERTEX_BIT},
                        {spirvOf(spv_fur_fur_caster_frag), VK_SHADER_STAGE_FRAGMENT_BIT}};
        desc.bindings = {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_VERTEX_BIT},
                         {kFurLengthMapBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                          VK_SHADER_STAGE_FRAGMENT_BIT}};
        desc.pushConstantBytes = sizeof(FurConstants);
        desc.vertices = meshVertexLayout();
        desc.depthFormat = kDepthFormat;
        desc.cullMode = VK_CULL_MODE_NONE;
        desc.depthBias.enable = true;
        desc.depthBias.slope = key.slopeBias;
        desc.depthBias.constant = key.constantBias;
    } else {
        std::vector<ShaderCode> shaders = {
            {spirvOf(spv_fur_fur_plain_vert), VK_SHADER_STAGE_VERTEX_BIT},
            {spirvOf(spv_fur_fur_plain_frag), VK_SHADER_STAGE_FRAGMENT_BIT}};
        if (key.kind == Kind::Fins)
            shaders = {{spirvOf(spv_fur_fur_fin_vert), VK_SHADER_STAGE_VERTEX_BIT},
                       {spirvOf(spv_fur_fin_geom), VK_SHADER_STAGE_GEOMETRY_BIT},
                       {spirvOf(spv_fur_fin_frag), VK_SHADER_STAGE_FRAGMENT_BIT}};
        std::vector<DescriptorBinding> bindings = materialDescriptorBindings();
        bindings.push_back({kFurLengthMapBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                            VK_SHADER_STAGE_FRAGMENT_BIT});
        desc =
            surfacePipelineDesc(name + " " + key.material.name(), shaders, bindings,
                                sizeof(FurConstants), FrameVariant{key.shadows, false, key.lights});
        key.material.specialize(desc.specialization);
        if (key.kind == Kind::Fins) {
            // Fins stand on the silhouette, over the shells, seen from either side.
            desc.bindings[0].stages = VK_SHADER_STAGE_ALL_GRAPHICS; // the geometry stage too
            desc.alphaBlend = true;
            desc.depthWrite = false;
            desc.cullMode = VK_CULL_MODE_NONE;
        }
        if (key.kind == Kind::Shells) {
            // Inside out, over what is below, never hiding a later shell (fur_technique.h).
            desc.alphaBlend = true;
            desc.depthWrite = false;
            desc.cullMode = VK_CULL_MODE_BACK_BIT;
        }
    }
    desc.specialization.set(kBase, key.kind == Kind::Base);
    desc.specialization.set(kDensity, int32_t(key.strands.density));
    desc.specialization.set(kThickness, key.strands.thickness);
    desc.specialization.set(kTaper, key.strands.taper);
    desc.specialization.set(kLengthVariation, key.strands.lengthVariation);
    desc.specialization.set(kAo, key.ao);
    desc.specialization.set(kGravityExponent, key.gravityExponent);
    desc.specialization.set(kSelfShadow, key.selfShadow);
    desc.specialization.set(kLengthMap, int32_t(key.strands.lengthMap));
    desc.specialization.set(kCoordinatesId, int32_t(key.strands.coordinates));
    desc.specialization.set(kShading, int32_t(key.shading));
    desc.specialization.set(kShadowFilter, int32_t(key.shadowFilter));
    desc.specialization.set(kFinOpacity, key.finOpacity);
    desc.specialization.set(kLod, key.lod);
    return createGraphicsPipeline(ctx_, desc);
}

void FurTechnique::prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                           const FrameVariant& variant) const {
    std::vector<std::pair<float, float>> biases;
    for (const Light& l : scene.scene().lights)
        if (l.shadow) biases.push_back({l.shadowSlopeBias, l.shadowConstantBias});
    for (uint32_t i : draws) {
        try {
            const Material& m = scene.draws()[i].instance->material;
            const TechniqueParams& p = m.params;
            if (!scene.draws()[i].mesh->hasUVs && p.choice("fur_coordinates") == "uv")
                throw InputError("technique 'fur' places its strands by the mesh's uv, and this "
                                 "OBJ has no texture coordinates: set fur_coordinates = "
                                 "\"object\"");
            Key key{Kind::Shells,
                    FurStrands::of(p),
                    float(p.number("fur_ao")),
                    float(p.number("fur_self_shadow")),
                    float(p.number("fur_gravity_exponent")),
                    p.choiceIndex("fur_shading", kShadings),
                    p.choiceIndex("fur_shadow_filter", kShadowFilters),
                    0.0f,
                    MaterialKey::of(m),
                    variant.shadows,
                    variant.lights,
                    p.number("fur_lod_distance") > 0.0 && p.integer("fur_single_shell") == 0};
            if (variant.uber) {
                // Measurement only (texel-bench-fur's "before"): the light count and level of
                // detail's opacity read at run time, as the shaders did before they were
                // constants.
                key.lights = -1;
                key.lod = true;
            }
            const auto make = [&](const Key& k) -> const Pipeline* {
                return &pipelines_.prepare(k, [&] { return createPipeline(k); });
            };
            Resolved r;
            const int single = p.integer("fur_single_shell");
            r.shells = make(key);
            if (single == 0) {
                key.kind = Kind::Base;
                key.lod = false;
                r.base = make(key);
                if (p.flag("fur_fins")) {
                    Key fins = key;
                    fins.kind = Kind::Fins;
                    fins.shading = 1; // fin.frag.glsl lights per pixel
                    fins.finOpacity = float(p.number("fur_fin_opacity"));
                    r.fins = make(fins);
                }
            }
            // The caster's code depends on the strands and gravity alone.
            Key caster{Kind::Caster, key.strands, 0, 0, key.gravityExponent, 0, 0, 0};
            for (const auto& [slope, constant] : biases) {
                caster.slopeBias = slope, caster.constantBias = constant;
                r.casters[{slope, constant}] = make(caster);
            }
            const int shells = p.integer("shells");
            r.fur = glm::vec4(float(p.number("fur_length")), float(shells),
                              float(p.number("fur_gravity")), float(single == 0 ? 1 : single));
            r.shellDraws = single == 0 ? uint32_t(shells) : 1u;
            r.lodDistance = single == 0 ? float(p.number("fur_lod_distance")) : 0.0f;
            r.lodMinShells = float(std::min(shells, p.integer("fur_lod_min_shells")));
            r.casterStride = std::max(1, shells / std::min(shells, p.integer("fur_shadow_shells")));
            // Shells and fins are not the mesh's surface: no per-view choice.
            r.material = materialSamplers_.resolve(m, scene.draws()[i], {.image = false, .solid = false});
            resolved_.set(i, std::move(r));
        } catch (const InputError& e) {
            throw InputError("'mesh." + std::to_string(i) + "': " + e.what());
        }
    }
}

void FurTechnique::record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                          std::span<const uint32_t> draws) const {
    // Every base surface before any shell: a base drawn after another mesh's shells would
    // cover them where it is behind them (shells write no depth).
    std::vector<SurfaceDraw> bases, shells, fins;
    for (uint32_t i : draws) {
        const Resolved& r = resolved_.at(i, "fur");
        SurfaceDraw d;
        d.index = i;
        d.bindings = materialSamplers_.bindings(frame, scene.draws()[i], frame.scene.draws[i], r.material);
        d.bindings.push_back(lengthMapBinding(frame.scene.draws[i], sampler_));
        FurConstants c{scene.draws()[i].constants, r.fur};
        if (r.base) {
            d.pipeline = r.base;
            c.fur.w = 0.0f;
            d.setConstants(c);
            bases.push_back(d);
            if (r.fins) {
                d.pipeline = r.fins;
                fins.push_back(d);
            }
            c.fur.w = r.fur.w;
        }
        d.pipeline = r.shells;
        d.instances = r.shellDraws;
        c.draw.shading.w = 1.0f; // fur.frag.glsl's opacity exponent N / N' (LOD below)
        if (r.lodDistance > 0.0f) {
            // Level of detail in this view: N' = N d0 / d shells (fractional, at least the
            // minimum), the top one at h = ceil(N') / N' >= 1 fading in from above the tips.
            const float distance = glm::length(frame.camera.position - glm::vec3(c.draw.model[3]));
            const float n = r.fur.y;
            const float lod =
                std::clamp(n * r.lodDistance / std::max(distance, 1e-6f), r.lodMinShells, n);
            c.fur.y = lod;
            c.draw.shading.w = n / lod; // fur.frag.glsl's opacity exponent
            d.instances = uint32_t(std::ceil(lod));
        }
        d.setConstants(c);
        shells.push_back(std::move(d));
    }
    // Fins last: they stand over the outermost shells at the silhouette.
    bases.insert(bases.end(), shells.begin(), shells.end());
    bases.insert(bases.end(), fins.begin(), fins.end());
    addSurfacePass(graph, frame, scene, "fur", std::move(bases));
}

void FurTechnique::recordShadow(RenderGraph& graph, ShadowTarget& target,
                                const FrameResources& frame, const GpuScene& scene,
                                std::span<const uint32_t> draws) const {
    struct Item {
        const Pipeline* pipeline;
        FurConstants constants;
        uint32_t instances;
        DrawResources resources;
        uint32_t index;
        std::vector<SurfaceBinding> bindings;
    };
    struct Data {
        ImageHandle map;
        BufferHandle uniforms;
    };
    std::vector<Item> items;
    for (uint32_t i : draws) {
        const Resolved& r = resolved_.at(i, "fur");
        auto caster = r.casters.find({target.slopeBias, target.constantBias});
        if (caster == r.casters.end())
            throw Error("fur: recordShadow() needs a caster prepare() did not make");
        FurConstants c{scene.draws()[i].constants, r.fur};
        c.draw.shading.w = float(target.layer);
        c.draw.color.w = float(r.casterStride);
        // The base surface (shell 0) and every casterStride-th shell in one draw; a single
        // shell alone.
        uint32_t instances = 1;
        if (r.base) c.fur.w = 0.0f, instances = r.shellDraws / r.casterStride + 1;
        const DrawResources& resources = frame.scene.draws[i];
        items.push_back(
            {caster->second, c, instances, resources, i, {lengthMapBinding(resources, sampler_)}});
    }
    const uint32_t layer = target.layer;
    const Data& data = graph.addPass<Data>(
        "fur shadow layer " + std::to_string(layer), PassKind::Graphics,
        [&](PassBuilder& b, Data& d) {
            d.map = b.depthAttachment(*target.map, AttachmentLoad::load(), layer);
            d.uniforms = b.read(frame.uniforms, Access::UniformGraphics);
            for (const Item& item : items) {
                readMesh(b, item.resources);
                readBindings(b, item.bindings);
            }
        },
        [&scene, items](const PassResources& res, const Data& d, VkCommandBuffer cmd) {
            VkDescriptorBufferInfo uniforms{res.buffer(d.uniforms), 0, sizeof(FrameUniforms)};
            for (const Item& item : items) {
                BindingWrites writes(res, item.bindings);
                writes.add(bufferWrite(0, &uniforms));
                item.pipeline->bind(cmd);
                item.pipeline->push(cmd, writes.writes());
                item.pipeline->pushConstants(cmd, item.constants);
                drawMesh(cmd, res, item.resources, scene.draws()[item.index], item.instances);
            }
        });
    *target.map = data.map;
}

} // namespace texel
