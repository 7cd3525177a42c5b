#include "passes/parallax/parallax_technique.h"

#include "engine/core/error.h"
#include "engine/render/builtin_textures.h"
#include "passes/frame/mesh_draw.h"
#include "passes/frame/parametric_surface.h"
#include "passes/frame/surface_draws.h"
#include "passes/frame/surface_pass.h"
#include "passes/height/height_field.h"
#include "passes/parallax/height_max.h"
#include "shaders/parallax/parallax_caster.frag.h"
#include "shaders/parallax/parallax_caster.vert.h"
#include "shaders/parallax/parallax_depth.frag.h"
#include "shaders/parallax/parallax_plain.frag.h"
#include "shaders/parallax/parallax_plain.vert.h"

#include <cstring>

namespace texel {
namespace {

const std::vector<std::string> kViews = {"lit", "normals", "hit", "albedo", "shadow"};
const std::vector<std::string> kShadows = {"none", "hard", "soft"};
const std::vector<std::string> kStored = {"height", "depth"};
const std::vector<std::string> kGreen = {"opengl", "directx"};
const std::vector<std::string> kSilhouettes = {"none", "exact"};
const std::vector<std::string> kAccel = {"none", "quadtree"};
const std::vector<std::string> kPomAccel = {"none", "max"};
const char* const kMethodNames[] = {"parallax", "parallax-limited", "steep", "pom", "relief"};

struct ParallaxConstants {
    DrawConstants draw;
    glm::vec4 field; // height_scale, height_bias
};
static_assert(sizeof(ParallaxConstants) <= 128, "push constants must fit the guaranteed 128 bytes");

// The shader's constant ids (parallax.frag.glsl) from a variant's key; 2 and 4 are unused.
template <class K> void specialize(SpecializationConstants& c, const K& k) {
    const auto& key = k.c;
    k.material.specialize(c);
    c.set(0, key[0]);                 // SURFACE
    c.set(1, key[1]);                 // HEIGHT
    c.set(3, key[3]);                 // VIEW
    c.set(5, key[4]);                 // METHOD
    if (key[5] > 0) c.set(6, key[5]); // STEPS
    if (key[6] > 0) c.set(7, key[6]); // MIN_STEPS
    c.set(8, key[7]);                 // REFINE
    c.set(9, key[8] != 0);            // DEPTH_MAP
    float lodFade;
    std::memcpy(&lodFade, &key[9], sizeof lodFade);
    c.set(10, lodFade);                  // LOD_FADE
    c.set(11, key[11]);                  // NORMAL_MAP
    c.set(12, key[12]);                  // SHADOW
    if (key[13] > 0) c.set(13, key[13]); // SHADOW_STEPS
    float softness;
    std::memcpy(&softness, &key[14], sizeof softness);
    if (softness > 0.0f) c.set(14, softness); // SOFTNESS
    c.set(15, key[16]);                       // SILHOUETTE
    c.set(16, key[17]);                       // ACCEL
    if (key[18] > 0) c.set(17, key[18]);      // QUADTREE_STEPS
}

// parallax_silhouette = "exact": the surface whose shell the shader marches
// (TEXEL_SURFACE_SPHERE, _CYLINDER or _TORUS), else 0.
ParametricSurface silhouetteOf(const MeshInstance& mesh) {
    const TechniqueParams& p = mesh.material.params;
    if (!p.values().count("parallax_silhouette") ||
        p.choiceIndex("parallax_silhouette", kSilhouettes) == 0)
        return ParametricSurface::MeshFrame;
    if (mesh.file.empty() && mesh.shape == "sphere") return ParametricSurface::Sphere;
    if (mesh.file.empty() && mesh.shape == "cylinder") return ParametricSurface::Cylinder;
    if (mesh.file.empty() && mesh.shape == "torus") return ParametricSurface::Torus;
    throw InputError("technique '" + mesh.material.technique +
                     "': parallax_silhouette = \"exact\" marches the shell of the built-in "
                     "sphere, cylinder or torus: the mesh must be shape \"sphere\", "
                     "\"cylinder\" or \"torus\"");
}

} // namespace

std::vector<ParamDecl> parallaxParams(ParallaxMethod method) {
    std::vector<ParamDecl> params = heightFieldParams();
    for (ParamDecl& d : bakedHeightParams())
        params.push_back(std::move(d));
    params.push_back(choiceParam("parallax_map", kStored,
                                 "what a height image stores: height (white high, as bump and "
                                 "displacement read it) or depth (white deep, Policarpo's relief "
                                 "maps: h = 1 - value); built-in functions and baked solid heights "
                                 "(texture spectral's field too) are texel's own heights")
                         .readWhenImageFile("height"));
    params.push_back(imageParam("normal_map", MapKind::Normal, {"height"},
                                "the shading normal at the hit: height, bump's normal from the "
                                "height field's gradient there; or a tangent-space normal map "
                                "image read at the hit (as the normal technique reads it)"));
    params.push_back(choiceParam("normal_green", kGreen,
                                 "a normal map file's green convention: opengl, +green up the "
                                 "image (towards -v); directx, down the image (+v)")
                         .readWhenImageFile("normal_map"));
    switch (method) {
    case ParallaxMethod::Parallax:
    case ParallaxMethod::Limited:
        break;
    case ParallaxMethod::Steep:
        params.push_back(integerParam("parallax_steps", 1, 256, 32,
                                      "layers of the linear march through the height slab"));
        break;
    case ParallaxMethod::Pom:
        params.push_back(integerParam("parallax_steps", 1, 256, 32,
                                      "layers of the linear search at grazing view (the most)"));
        params.push_back(integerParam("parallax_min_steps", 1, 256, 8,
                                      "layers when seen along the normal; in between mix(steps, "
                                      "min_steps, cos view)"));
        params.push_back(integerParam("pom_refine", 0, 8, 0,
                                      "false-position steps after the secant: each reads the "
                                      "field at the secant's point and keeps the part of the "
                                      "interval that brackets the crossing")
                             .readWhen("parallax_silhouette", {"none"}));
        params.push_back(
            choiceParam(
                "pom_accel", kPomAccel,
                "none: the linear search from the slab's top; max (Tevs et al. 2008's maximum "
                "mipmaps): from the last layer above the field's largest height along the ray's "
                "path, read in a max-mip chain built once in the upload: the same hit in fewer "
                "taps")
                .readWhen("parallax_silhouette", {"none"}));
        params.push_back(numberParam("parallax_lod_fade", 0.0, 16.0, 6.0,
                                     "the height map's mip level (built-in fields count as "
                                     "256^2) beyond which the offset fades to plain normal "
                                     "mapping, over one level"));
        break;
    case ParallaxMethod::Relief:
        params.push_back(integerParam("parallax_steps", 1, 256, 24,
                                      "layers of the linear search before the binary search")
                             .readWhen("relief_accel", {"none"}));
        params.push_back(integerParam("relief_refine", 0, 16, 6,
                                      "halvings of the last linear step (binary search)")
                             .readWhen("relief_accel", {"none"}));
        params.push_back(choiceParam(
            "relief_accel", kAccel,
            "none: the linear and binary search; quadtree (Drobot 2009): the ray skips the nodes "
            "of a max-mip quadtree of the field it passes above (built once in the upload) and "
            "meets the level-0 bilinear surface exactly in the cells it does not "
            "(parallax_steps, relief_refine unused)"));
        params.push_back(integerParam("relief_quadtree_steps", 1, 1024, 128,
                                      "quadtree: most nodes visited per ray (a ray needing more "
                                      "stops where it got to)")
                             .readWhen("relief_accel", {"quadtree"}));
        break;
    }
    if (method != ParallaxMethod::Parallax && method != ParallaxMethod::Limited)
        params.push_back(choiceParam(
            "parallax_silhouette", kSilhouettes,
            "none: the mesh's outline; exact (the built-in sphere, cylinder side and torus): the "
            "ray marched through the relief's curved shell at the surface's own (u, v) and "
            "height, the pixel discarded where it leaves the shell without meeting the field, in "
            "the shadow caster too"));
    if (method == ParallaxMethod::Pom || method == ParallaxMethod::Relief) {
        params.push_back(choiceParam(
            "parallax_shadow", kShadows,
            "self-shadowing: the ray from the hit toward each light marched through the field; "
            "hard: occluded if any sample is under it; soft (Tatarchuk 2006): 1 - max (F - z) / "
            "(softness * distance)"));
        params.push_back(integerParam("parallax_shadow_steps", 1, 256, 16,
                                      "samples of the shadow ray from the hit to the slab's top")
                             .readWhen("parallax_shadow", {"hard", "soft"}));
        params.push_back(numberParam("parallax_shadow_softness", 0.01, 10.0, 0.3,
                                     "soft shadows: a blocker this much higher than the ray per "
                                     "unit of distance along it blocks the light fully (the "
                                     "penumbra's slope)")
                             .readWhen("parallax_shadow", {"soft"}));
    }
    params.push_back(boolParam("parallax_depth", false,
                               "depth correction: write the hit's depth (gl_FragDepth), so the "
                               "relief meets other geometry where it is; turns early depth tests "
                               "off for the mesh"));
    params.push_back(choiceParam(
        "parallax_view", kViews,
        "lit: the base texture at the hit, lit with bump's normal there; normals: that "
        "world-space normal as a colour; hit: (s - s0, z, 1), the found texture-coordinate "
        "offset and height (object units) for tests; albedo: the base texture at the hit, unlit; "
        "shadow: the self-shadow visibility of light 0 in red"));
    // The numbers keyOf() makes specialization constants: a live change creates a pipeline.
    for (ParamDecl& d : params)
        if (d.type != ParamType::Image && d.name != "height_scale" && d.name != "height_bias")
            d = specialized(std::move(d));
    return params;
}

void checkParallaxMesh(const MeshInstance& mesh) {
    const Material& m = mesh.material;
    if (m.mapping != Mapping::UV)
        throw InputError("technique '" + m.technique +
                         "' follows the view ray in the mesh's uv: material.mapping must be 'uv'");
    // A solid texture is read at the hit's object point (the march's hit mapped back through
    // the tangent frame), or at (s, 0) with solid_space = "uv" (albedo() in parallax.frag.glsl).
    checkSolidHeight(m);
    silhouetteOf(mesh); // refuses a shape without a shell to march
    // A rotated normal map would need its tangent-space xy rotated into the mesh's T, B.
    if (m.params.isImage("normal_map") && m.uvRotate != 0.0f)
        throw InputError("technique '" + m.technique +
                         "' reads a normal map along the mesh's u and v: material.uv_rotate "
                         "must be 0");
}

ParallaxTechnique::ParallaxTechnique(Context& ctx, SamplerCache& samplers, ParallaxMethod method)
    : ctx_(ctx), sampler_(samplers.get(SamplerDesc{})), materialSamplers_(ctx, samplers),
      method_(method) {}

ParallaxTechnique::Key ParallaxTechnique::keyOf(const MeshInstance& mesh,
                                                const FrameVariant& variant) const {
    const TechniqueParams& p = mesh.material.params;
    // Parameters the method does not declare are absent: their constants keep a fixed value.
    auto value = [&](const char* name) {
        return p.values().count(name) ? int32_t(p.number(name)) : int32_t(0);
    };
    const float lodFade =
        p.values().count("parallax_lod_fade") ? float(p.number("parallax_lod_fade")) : 0.0f;
    int32_t lodBits;
    std::memcpy(&lodBits, &lodFade, sizeof lodBits);
    const float softness = p.values().count("parallax_shadow_softness")
                               ? float(p.number("parallax_shadow_softness"))
                               : 0.0f;
    int32_t softBits;
    std::memcpy(&softBits, &softness, sizeof softBits);
    Key key;
    key.material = MaterialKey::of(mesh.material);
    key.frame = variant;
    key.c = {int32_t(int(parametricSurfaceOf(mesh, false))),
             int32_t(heightFieldKind(mesh.material)), 0,
             int32_t(p.choiceIndex("parallax_view", kViews)), int32_t(method_),
             value("parallax_steps"), value("parallax_min_steps"),
             value("relief_refine") + value("pom_refine"), // REFINE: one of them is declared
             int32_t(heightStoresDepth(mesh.material)), lodBits, int32_t(variant.shadows),
             // NORMAL_MAP: 0 from the height field, 1 an opengl file, 2 a directx file.
             p.isImage("normal_map") ? 1 + p.choiceIndex("normal_green", kGreen) : 0,
             p.values().count("parallax_shadow") ? p.choiceIndex("parallax_shadow", kShadows) : 0,
             value("parallax_shadow_steps"), softBits, int32_t(p.flag("parallax_depth")),
             int32_t(int(silhouetteOf(mesh))),
             // ACCEL: relief's quadtree or pom's max-mip start (one of them is declared).
             p.values().count("relief_accel") ? p.choiceIndex("relief_accel", kAccel)
             : p.values().count("pom_accel")  ? p.choiceIndex("pom_accel", kPomAccel)
                                              : 0,
             value("relief_quadtree_steps")};
    return key;
}

// The technique's own bindings after the material module's: height, normal map, height max.
std::vector<DescriptorBinding> parallaxBindings() {
    std::vector<DescriptorBinding> bindings = materialDescriptorBindings();
    for (uint32_t b : {6u, 7u, 8u})
        bindings.push_back(
            {b, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT});
    return bindings;
}

std::vector<SurfaceBinding> ownBindings(const DrawResources& r, VkSampler sampler) {
    return {SurfaceBinding::sampled(6, imageOrTexture(r, "height"), sampler),
            SurfaceBinding::sampled(7, imageOrTexture(r, "normal_map"), sampler),
            SurfaceBinding::sampled(8, imageOrTexture(r, "height_max"), sampler)};
}

Pipeline ParallaxTechnique::createPipeline(const std::string& heightName, const Key& k) const {
    const auto& key = k.c;
    GraphicsPipelineDesc desc = surfacePipelineDesc(
        std::string(kMethodNames[key[4]]) + " " + heightName + " " + kViews[key[3]] + " " +
            k.material.name(),
        {{spirvOf(spv_parallax_parallax_plain_vert), VK_SHADER_STAGE_VERTEX_BIT},
         {key[15] ? spirvOf(spv_parallax_parallax_depth_frag)
                  : spirvOf(spv_parallax_parallax_plain_frag),
          VK_SHADER_STAGE_FRAGMENT_BIT}},
        parallaxBindings(), sizeof(ParallaxConstants), k.frame);
    specialize(desc.specialization, k);
    return createGraphicsPipeline(ctx_, desc);
}

ParallaxTechnique::CasterKey ParallaxTechnique::casterKeyOf(const Key& k, float slopeBias,
                                                            float constantBias) {
    CasterKey out;
    out.material = k.material;
    auto& c = out.c;
    std::copy(k.c.begin(), k.c.end(), c.begin());
    c[3] = 0;  // view
    c[10] = 0; // shadows
    std::memcpy(&c[19], &slopeBias, sizeof(float));
    std::memcpy(&c[20], &constantBias, sizeof(float));
    return out;
}

Pipeline ParallaxTechnique::createCaster(const std::string& heightName, const CasterKey& k) const {
    const auto& key = k.c;
    GraphicsPipelineDesc desc;
    desc.name = std::string(kMethodNames[key[4]]) + " " + heightName + " shadow caster";
    desc.shaders = {{spirvOf(spv_parallax_parallax_caster_vert), VK_SHADER_STAGE_VERTEX_BIT},
                    {spirvOf(spv_parallax_parallax_caster_frag), VK_SHADER_STAGE_FRAGMENT_BIT}};
    desc.bindings = {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                      VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT}};
    for (const DescriptorBinding& b : parallaxBindings())
        desc.bindings.push_back(b);
    desc.pushConstantBytes = sizeof(ParallaxConstants);
    desc.vertices = meshVertexLayout();
    desc.depthFormat = kDepthFormat;
    desc.cullMode = VK_CULL_MODE_NONE;
    desc.depthBias.enable = true;
    std::memcpy(&desc.depthBias.slope, &key[19], sizeof(float));
    std::memcpy(&desc.depthBias.constant, &key[20], sizeof(float));
    specialize(desc.specialization, k);
    return createGraphicsPipeline(ctx_, desc);
}

void ParallaxTechnique::prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                                const FrameVariant& variant) const {
    for (uint32_t i : draws) {
        try {
            if (!scene.draws()[i].mesh->hasUVs)
                throw InputError("technique '" + std::string(kMethodNames[int(method_)]) +
                                 "' needs the mesh's uv (a tangent frame): this OBJ has no "
                                 "texture coordinates");
            const MeshInstance& mesh = *scene.draws()[i].instance;
            const TechniqueParams& p = mesh.material.params;
            const std::string heightName = heightFieldName(mesh.material);
            const Key key = keyOf(mesh, variant);
            Resolved r;
            r.pipeline = &pipelines_.prepare(key, [&] { return createPipeline(heightName, key); });
            for (const Light& l : scene.scene().lights)
                if (l.shadow) {
                    const CasterKey c = casterKeyOf(key, l.shadowSlopeBias, l.shadowConstantBias);
                    r.casters[{l.shadowSlopeBias, l.shadowConstantBias}] =
                        &casters_.prepare(c, [&] { return createCaster(heightName, c); });
                }
            r.field = glm::vec2(float(p.number("height_scale")), float(p.number("height_bias")));
            // Without depth correction the mesh casts as it is: a slab of no thickness. With
            // silhouettes the relief casts (the caster discards where the light's ray leaves
            // the shell), so the shadow has the relief's outline, and the mesh is lit at its hit
            // (its relief's top is above the inscribed mesh: lit at the mesh, that would shadow
            // it).
            r.casterScale =
                p.flag("parallax_depth") || silhouetteOf(mesh) != ParametricSurface::MeshFrame
                    ? r.field.x
                    : 0.0f;
            // The image is read at s0's derivatives (the surface's), a solid at the relief's point.
            r.material = materialSamplers_.resolve(mesh.material, scene.draws()[i],
                                                   {.image = true, .solid = false});
            resolved_.set(i, std::move(r));
        } catch (const InputError& e) {
            throw InputError("'mesh." + std::to_string(i) + "': " + e.what());
        }
    }
}

void ParallaxTechnique::record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                               std::span<const uint32_t> draws) const {
    const char* name = kMethodNames[int(method_)];
    std::vector<SurfaceDraw> list;
    for (uint32_t i : draws) {
        const Resolved& s = resolved_.at(i, name);
        const DrawResources& r = frame.scene.draws[i];
        SurfaceDraw& d = list.emplace_back();
        d.index = i;
        d.pipeline = s.pipeline;
        d.setConstants(
            ParallaxConstants{scene.draws()[i].constants, glm::vec4(s.field.x, s.field.y, 0, 0)});
        d.bindings = materialSamplers_.bindings(frame, scene.draws()[i], r, s.material);
        for (const SurfaceBinding& b : ownBindings(r, sampler_))
            d.bindings.push_back(b);
    }
    addSurfacePass(graph, frame, scene, name, std::move(list));
}

void ParallaxTechnique::recordShadow(RenderGraph& graph, ShadowTarget& target,
                                     const FrameResources& frame, const GpuScene& scene,
                                     std::span<const uint32_t> draws) const {
    struct Item {
        const Pipeline* pipeline;
        ParallaxConstants constants;
        std::vector<SurfaceBinding> bindings; // the material module's and the technique's
        DrawResources resources;
    };
    struct Data {
        ImageHandle map;
        BufferHandle uniforms;
    };
    const char* name = kMethodNames[int(method_)];
    std::vector<Item> items;
    for (uint32_t i : draws) {
        const Resolved& s = resolved_.at(i, name);
        auto caster = s.casters.find({target.slopeBias, target.constantBias});
        if (caster == s.casters.end())
            throw Error(std::string(name) +
                        ": recordShadow() needs a caster prepare() did not make");
        const DrawResources& r = frame.scene.draws[i];
        Item item{caster->second,
                  {scene.draws()[i].constants,
                   glm::vec4(s.casterScale, s.field.y, float(target.layer), 0)},
                  materialBindings(r, s.material.base, materialSamplers_.solid()),
                  r};
        for (const SurfaceBinding& b : ownBindings(r, sampler_))
            item.bindings.push_back(b);
        items.push_back(std::move(item));
    }
    const uint32_t layer = target.layer;
    const Data& data = graph.addPass<Data>(
        std::string(name) + " shadow layer " + std::to_string(layer), PassKind::Graphics,
        [&](PassBuilder& b, Data& d) {
            d.map = b.depthAttachment(*target.map, AttachmentLoad::load(), layer);
            d.uniforms = b.read(frame.uniforms, Access::UniformGraphics);
            for (const Item& item : items) {
                readMesh(b, item.resources);
                readBindings(b, item.bindings);
            }
        },
        [&scene, items, indices = std::vector<uint32_t>(draws.begin(), draws.end())](
            const PassResources& res, const Data& d, VkCommandBuffer cmd) {
            VkDescriptorBufferInfo uniforms{res.buffer(d.uniforms), 0, sizeof(FrameUniforms)};
            for (size_t k = 0; k < items.size(); ++k) {
                const Item& item = items[k];
                BindingWrites writes(res, item.bindings);
                writes.add(bufferWrite(0, &uniforms));
                item.pipeline->bind(cmd);
                item.pipeline->push(cmd, writes.writes());
                item.pipeline->pushConstants(cmd, item.constants);
                drawMesh(cmd, res, item.resources, scene.draws()[indices[k]]);
            }
        });
    *target.map = data.map;
}

} // namespace texel
