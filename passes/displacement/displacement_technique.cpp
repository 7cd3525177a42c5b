#include "passes/displacement/displacement_technique.h"

#include "engine/core/error.h"
#include "engine/render/builtin_textures.h"
#include "passes/displacement/height_range.h"
#include "passes/frame/surface_pass.h"
#include "passes/height/height_field.h"
#include "shaders/displacement/displace.frag.h"
#include "shaders/displacement/displace.tesc.h"
#include "shaders/displacement/displace_plain.tese.h"
#include "shaders/displacement/displace_plain.vert.h"
#include "shaders/displacement/patch.vert.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace texel {
namespace {

const std::vector<std::string> kPaths = {"tessellation", "vertex"};
const std::vector<std::string> kViews = {"lit", "normals", "facing"};
const std::vector<std::string> kErrorBounds = {"range", "samples"};

// Spec constant ids shared by the displacement shaders (their layout(constant_id) lines).
enum : uint32_t {
    kSurface = 0,
    kHeight = 1,
    kView = 3,
    kGridU = 4,
    kGridV = 5,
    kMaxLevel = 6,
    kUniformLevel = 7,
    kCull = 8,
    kCullBack = 9,
    kShadow = 10,
    kErrorLevels = 11,
    kSolidKind = 12,
    kRangeLevels = 13,
};

constexpr int kViewWire = 3; // displace.frag.glsl's VIEW for the wireframe's lines

// displace.tese.glsl's spacing (its layout line), for the bound on the points a patch makes.
constexpr TessSpacing kSpacing = TessSpacing::FractionalOdd;

void drawBatches(VkCommandBuffer cmd, const std::vector<PatchBatch>& batches) {
    for (const PatchBatch& b : batches)
        vkCmdDraw(cmd, b.count, 1, b.first, 0);
}

// Declares the draw's height image (binding 6) for the stages that read it: where vertices are
// made and the fragment shader. A function height field reads none: the base texture stands in.
ImageHandle readHeight(PassBuilder& b, const DrawResources& r, bool tessellated) {
    auto it = r.images.find("height");
    const ImageHandle image = it != r.images.end() ? it->second : r.texture;
    if (tessellated) {
        b.read(image, Access::SampledTessellationControl);
        b.read(image, Access::SampledTessellationEvaluation);
    } else {
        b.read(image, Access::SampledVertex);
    }
    return b.read(image, Access::SampledFragment);
}

// Declares the control shader's min-max chain (binding 8); the height image (or the base
// texture) stands in where the levels do not read one.
ImageHandle readRange(PassBuilder& b, const DrawResources& r, bool tessellated) {
    auto it = r.images.find("height_range");
    if (it != r.images.end()) return b.read(it->second, Access::SampledTessellationControl);
    auto height = r.images.find("height");
    const ImageHandle image = height != r.images.end() ? height->second : r.texture;
    return b.read(image, tessellated ? Access::SampledTessellationControl : Access::SampledVertex);
}

// The stages that make vertices, where a solid height's volume (binding 5) is read besides the
// fragment shader's gradient.
VkShaderStageFlags vertexStages(bool tessellated) {
    return tessellated ? VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT |
                             VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT
                       : VK_SHADER_STAGE_VERTEX_BIT;
}

// Whether the shape's height is a solid volume (texture spectral3d) rather than a function.
bool readsVolume(const DisplacementTechnique::Shape& s) {
    return s.height == kSolidHeightKind && (s.solidKind & kSolidBaked);
}

} // namespace

std::vector<DescriptorBinding> displacementVertexBindings() {
    const VkShaderStageFlags all = VK_SHADER_STAGE_ALL_GRAPHICS;
    return {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, all},
            {kMappingBinding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, all},
            {kSolidTextureBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, all},
            {kDisplacementHeightBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, all},
            {kDisplacementRangeBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, all}};
}

std::vector<ParamDecl> displacementParams() {
    std::vector<ParamDecl> out = heightFieldParams();
    out.push_back(
        choiceParam("displacement_path", kPaths,
                    "tessellation: quad patches subdivided by the control shader; vertex: "
                    "a dense grid displaced in the vertex shader"));
    out.push_back(numberParam("tess_edge_pixels", 0.25, 1000.0, 8.0,
                              "tessellation's target length of a generated edge on screen, pixels "
                              "(each patch edge's level = its projected length / this)")
                      .readWhen("displacement_path", {"tessellation"})
                      .readWhen("tess_uniform_level", {"0"})
                      .readWhen("tess_error_pixels", {"0"}));
    out.push_back(
        numberParam("tess_error_pixels", 0.0, 100.0, 0.0,
                    "0: levels from tess_edge_pixels; else each patch edge's (and inside's) "
                    "level from how far its flat triangles may stray from the displaced "
                    "surface on screen, pixels (tess_edge_pixels is then unused)")
            .readWhen("displacement_path", {"tessellation"})
            .readWhen("tess_uniform_level", {"0"}));
    out.push_back(
        choiceParam("tess_error_bound", kErrorBounds,
                    "tess_error_pixels on a height image (a file, or texture spectral's field "
                    "with height solid; any other height refuses it): range bounds each patch "
                    "edge's and patch's relief by the height's own max - min over it (a min-max "
                    "mip chain of the image; no bump is missed); samples judges it from 3 "
                    "quarter points an edge (9 inside) only, as for built-in functions")
            .readWhen("displacement_path", {"tessellation"})
            .readWhen("tess_uniform_level", {"0"}));
    out.push_back(integerParam("tess_max_level", 1, 64, 64,
                               "largest tessellation level (also limited by the device's "
                               "maxTessellationGenerationLevel)")
                      .readWhen("displacement_path", {"tessellation"}));
    out.push_back(numberParam("tess_uniform_level", 0.0, 64.0, 0.0,
                              "0: adaptive levels from tess_edge_pixels; else this level on every "
                              "edge of every patch")
                      .readWhen("displacement_path", {"tessellation"}));
    out.push_back(integerParam("tess_patches", 1, 256, 16,
                               "tessellation's patch grid: patches per side of the (u, v) square")
                      .readWhen("displacement_path", {"tessellation"}));
    out.push_back(integerParam("vertex_grid", 1, 2048, 256,
                               "the vertex path's grid: cells per side of the (u, v) square, two "
                               "triangles each")
                      .readWhen("displacement_path", {"vertex"}));
    out.push_back(boolParam("displacement_cull", true,
                            "tessellation drops patches outside the view (padded by the largest "
                            "displacement) and back-facing ones of closed shapes")
                      .readWhen("displacement_path", {"tessellation"}));
    out.push_back(boolParam("displacement_wireframe", false,
                            "draw the generated triangles' edges over the surface"));
    out.push_back(
        choiceParam("displacement_view", kViews,
                    "lit: the base texture lit with the displaced surface's normal; "
                    "normals: that world-space normal as a colour (n * 0.5 + 0.5); facing: "
                    "front faces green, back faces red (a closed surface shows no red)"));
    return out;
}

void checkDisplacementMesh(const MeshInstance& mesh) {
    if (!mesh.file.empty() ||
        (mesh.shape != "plane" && mesh.shape != "sphere" && mesh.shape != "torus"))
        throw InputError("technique 'displacement' displaces the exact built-in plane, sphere "
                         "or torus: shape must be one of these, got '" +
                         (mesh.shape.empty() ? mesh.file.string() : mesh.shape) + "'");
    checkSolidHeight(mesh.material);
    // Not a readWhenImageFile("height") condition of the declaration: texture spectral's field
    // is a height image too (height "solid"), which the declaration's conditions cannot see.
    const Material& m = mesh.material;
    if (m.params.given("tess_error_bound") && !heightIsImage(m))
        throw InputError("material.tess_error_bound does nothing here: technique 'displacement' "
                         "reads it only for a height image (a file, or height 'solid' with "
                         "texture 'spectral'), and height is '" +
                         m.params.choice("height") + "' with texture '" + m.texture + "'");
}

DisplacementTechnique::DisplacementTechnique(Context& ctx, SamplerCache& samplers)
    : ctx_(ctx), sampler_(samplers.get(SamplerDesc{})), materialSamplers_(ctx, samplers) {
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(ctx.physicalDevice(), &props);
    deviceMaxLevel_ = props.limits.maxTessellationGenerationLevel;
}

DisplacementTechnique::Shape DisplacementTechnique::shapeOf(const MeshInstance& mesh) const {
    const Material& m = mesh.material;
    const TechniqueParams& p = m.params;
    checkDisplacementMesh(mesh); // checkTechniques ran it; shapeOf is public (tests)
    Shape s;
    s.surface = mesh.shape == "plane" ? 1 : mesh.shape == "sphere" ? 2 : 3;
    s.tessellated =
        p.choice("displacement_path") == "tessellation" && ctx_.features().tessellationShader;
    s.height = heightFieldKind(m);
    s.material = MaterialKey::of(m);
    // A solid height is the material's own solid texture (checkSolidHeight: at the object
    // point; analytic, or texture spectral3d's volume).
    if (s.height == kSolidHeightKind) s.solidKind = s.material.solid;
    s.view = p.choiceIndex("displacement_view", kViews);
    s.grid = s.tessellated ? p.integer("tess_patches") : p.integer("vertex_grid");
    s.maxLevel = float(std::min<uint32_t>(uint32_t(p.integer("tess_max_level")), deviceMaxLevel_));
    s.uniformLevel = std::min(float(p.number("tess_uniform_level")), s.maxLevel);
    s.errorLevels = p.number("tess_error_pixels") > 0.0;
    s.cull = p.flag("displacement_cull");
    // Sphere and torus are closed; a height image's or solid height's slopes are not bounded
    // (the shader skips back-patch culling for them as well).
    s.cullBack = s.cull && s.surface != 1 && s.height != 0 && s.height != kSolidHeightKind;
    s.wireframe = p.flag("displacement_wireframe");
    if (!s.tessellated)
        s.maxLevel = s.uniformLevel = 0, s.cull = s.cullBack = s.errorLevels = false;
    s.rangeLevels = s.tessellated && wantsHeightRange(m);
    return s;
}

uint32_t DisplacementTechnique::vertexCount(const Shape& s) {
    return uint32_t(s.grid) * uint32_t(s.grid) * (s.tessellated ? 1u : 6u);
}

std::vector<PatchBatch> DisplacementTechnique::batchesOf(const Shape& s) const {
    if (!s.tessellated) return {{0, vertexCount(s)}};
    const float level = s.uniformLevel > 0 ? s.uniformLevel : s.maxLevel;
    return patchBatches(vertexCount(s), quadDomainPointBound(level, kSpacing, deviceMaxLevel_));
}

void DisplacementTechnique::specialize(SpecializationConstants& c, const Shape& s, int view,
                                       bool shadow) {
    c.set(kSurface, int32_t(s.surface));
    c.set(kHeight, int32_t(s.height));
    c.set(kView, int32_t(view));
    c.set(kGridU, int32_t(s.grid));
    c.set(kGridV, int32_t(s.grid));
    c.set(kMaxLevel, s.maxLevel);
    c.set(kUniformLevel, s.uniformLevel);
    c.set(kCull, s.cull);
    c.set(kCullBack, s.cullBack);
    c.set(kShadow, shadow);
    c.set(kErrorLevels, s.errorLevels);
    c.set(kSolidKind, int32_t(s.solidKind));
    c.set(kRangeLevels, s.rangeLevels);
    s.material.specialize(c);
}

const Pipeline& DisplacementTechnique::preparePipeline(const Key& key) const {
    return pipelines_.prepare(key, [&] { return createPipeline(key); });
}

Pipeline DisplacementTechnique::createPipeline(const Key& key) const {
    const Shape& s = key.shape;
    std::vector<ShaderCode> shaders;
    if (s.tessellated) {
        shaders = {
            {spirvOf(spv_displacement_patch_vert), VK_SHADER_STAGE_VERTEX_BIT},
            {spirvOf(spv_displacement_displace_tesc), VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT},
            {spirvOf(spv_displacement_displace_plain_tese),
             VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT}};
    } else {
        shaders = {{spirvOf(spv_displacement_displace_plain_vert), VK_SHADER_STAGE_VERTEX_BIT}};
    }
    const char* kinds[] = {"", " wireframe", " shadow caster"};
    const std::string name = std::string("displacement ") + kPaths[s.tessellated ? 0 : 1] + " " +
                             (s.height == 0 ? std::string("image") : std::to_string(s.height)) +
                             kinds[int(key.kind)];
    GraphicsPipelineDesc desc;
    if (key.kind == Kind::Shadow) {
        desc.name = name;
        desc.shaders = shaders;
        desc.bindings = displacementVertexBindings();
        desc.pushConstantBytes = sizeof(DisplacementConstants);
        desc.depthFormat = kDepthFormat;
        desc.cullMode = VK_CULL_MODE_NONE;
        desc.depthBias.enable = true;
        desc.depthBias.slope = key.slopeBias;
        desc.depthBias.constant = key.constantBias;
    } else {
        shaders.push_back({spirvOf(spv_displacement_displace_frag), VK_SHADER_STAGE_FRAGMENT_BIT});
        std::vector<DescriptorBinding> bindings = materialDescriptorBindings();
        // A solid height reads the material's Mapping uniform (and a volume) where the
        // vertices are made.
        for (DescriptorBinding& d : bindings)
            if (d.binding == kMappingBinding || d.binding == kSolidTextureBinding)
                d.stages = VK_SHADER_STAGE_ALL_GRAPHICS;
        bindings.push_back({kDisplacementHeightBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                            VK_SHADER_STAGE_ALL_GRAPHICS});
        bindings.push_back({kDisplacementRangeBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                            VK_SHADER_STAGE_ALL_GRAPHICS});
        desc = surfacePipelineDesc(name, shaders, bindings, sizeof(DisplacementConstants),
                                   key.frame);
        desc.bindings[0].stages = VK_SHADER_STAGE_ALL_GRAPHICS;
        desc.vertices = {}; // the shaders make their vertices from indices
        if (key.kind == Kind::Wireframe) {
            desc.polygonMode = VK_POLYGON_MODE_LINE;
            // Lines over the triangles they outline: pulled a little towards the camera.
            desc.depthBias.enable = true;
            desc.depthBias.constant = -2.0f;
            desc.depthBias.slope = -1.0f;
        }
    }
    if (s.tessellated) desc.patchControlPoints = 1;
    specialize(desc.specialization, s, key.kind == Kind::Wireframe ? kViewWire : s.view,
               key.kind == Kind::Shadow);
    return createGraphicsPipeline(ctx_, desc);
}

void DisplacementTechnique::prepare(const GpuScene& scene, std::span<const uint32_t> draws,
                                    const FrameVariant& variant) const {
    std::vector<std::pair<float, float>> biases;
    for (const Light& l : scene.scene().lights)
        if (l.shadow) biases.push_back({l.shadowSlopeBias, l.shadowConstantBias});
    for (uint32_t i : draws) {
        const MeshInstance& mesh = *scene.draws()[i].instance;
        try {
            Resolved r;
            r.shape = shapeOf(mesh);
            const Shape& s = r.shape;
            if (!s.tessellated &&
                mesh.material.params.choice("displacement_path") == "tessellation" && !noticed_) {
                std::fprintf(stderr, "texel: displacement: this device has no tessellation "
                                     "shaders; drawing displacement_path = \"vertex\"\n");
                noticed_ = true;
            }
            // Range levels read the min-max chain FrameRenderer's recorders derive in the upload.
            if (s.rangeLevels && !scene.draws()[i].images.count("height_range"))
                throw Error("displacement: tess_error_bound 'range' needs the height_range image "
                            "(passes/displacement/height_range.h) among the scene's derived images");
            r.surface = &preparePipeline({s, Kind::Surface, variant, 0, 0});
            if (s.wireframe)
                r.wireframe = &preparePipeline({s, Kind::Wireframe, variant, 0, 0});
            for (const auto& [slope, constant] : biases)
                r.shadow[{slope, constant}] =
                    &preparePipeline({s, Kind::Shadow, FrameVariant{}, slope, constant});
            r.batches = batchesOf(s);
            resolveNumbers(mesh.material.params, r);
            // The displaced surface is not the mesh's plane: no per-view choice.
            r.material = materialSamplers_.resolve(mesh.material, scene.draws()[i],
                                                   {.image = false, .solid = false});
            resolved_.set(i, std::move(r));
        } catch (const InputError& e) {
            throw InputError("'mesh." + std::to_string(i) + "': " + e.what());
        }
    }
}

void DisplacementTechnique::resolveNumbers(const TechniqueParams& p, Resolved& r) {
    r.field = glm::vec2(float(p.number("height_scale")), float(p.number("height_bias")));
    const double error = p.number("tess_error_pixels");
    r.levelTarget = error > 0.0 ? error : p.number("tess_edge_pixels");
}

DisplacementConstants DisplacementTechnique::constantsFrom(const DrawConstants& draw,
                                                           const Resolved& r, VkExtent2D extent,
                                                           float shadowLayer) {
    // The control shader multiplies this by |row 1 of viewProj| = 1 / tan(fov / 2) (the view
    // matrix's rows are unit vectors), which makes it the focal length in pixels over the
    // target: the camera may change between frames, the image height may too.
    const float levelScale = float(double(extent.height) / (2.0 * r.levelTarget));
    return {draw, glm::vec4(r.field.x, r.field.y, levelScale, shadowLayer)};
}

DisplacementConstants DisplacementTechnique::constantsOf(const GpuDraw& draw, VkExtent2D extent,
                                                         float shadowLayer) {
    Resolved r;
    resolveNumbers(draw.instance->material.params, r);
    return constantsFrom(draw.constants, r, extent, shadowLayer);
}

void DisplacementTechnique::record(RenderGraph& graph, FrameResources& frame, const GpuScene& scene,
                                   std::span<const uint32_t> draws) const {
    struct Item {
        const Pipeline* surface;
        const Pipeline* wireframe; // null without the wireframe
        DisplacementConstants constants;
        const std::vector<PatchBatch>* batches; // the technique's, alive while it is
        DrawResources resources;
        bool tessellated;
        std::vector<SurfaceBinding> material; // the material module's bindings
    };
    struct Data {
        SurfaceTargets targets;
        std::vector<ImageHandle> heights, ranges;
    };
    std::vector<Item> items;
    for (uint32_t i : draws) {
        const Resolved& r = resolved_.at(i, "displacement");
        const DrawResources& resources = frame.scene.draws[i];
        items.push_back({r.surface, r.wireframe,
                         constantsFrom(scene.draws()[i].constants, r, frame.extent, 0.0f),
                         &r.batches, resources, r.shape.tessellated,
                         materialSamplers_.bindings(frame, scene.draws()[i], resources, r.material)});
        if (readsVolume(r.shape))
            for (SurfaceBinding& b : items.back().material)
                if (b.binding == kSolidTextureBinding)
                    b.stages |= vertexStages(r.shape.tessellated);
    }
    const Data& data = graph.addPass<Data>(
        frame.passName("displacement"), PassKind::Graphics,
        [&](PassBuilder& b, Data& out) {
            out.targets = SurfaceTargets::declare(b, frame);
            for (const Item& item : items) {
                readBindings(b, item.material);
                out.heights.push_back(readHeight(b, item.resources, item.tessellated));
                out.ranges.push_back(readRange(b, item.resources, item.tessellated));
            }
        },
        [items, sampler = sampler_](const PassResources& res, const Data& d, VkCommandBuffer cmd) {
            const SurfaceDescriptors frameSet(res, d.targets);
            for (size_t k = 0; k < items.size(); ++k) {
                BindingWrites writes(res, items[k].material);
                writes.add(frameSet.uniformsWrite());
                writes.add(frameSet.shadowMapsWrite());
                VkDescriptorImageInfo height{sampler, res.view(d.heights[k]),
                                             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
                writes.add(imageWrite(kDisplacementHeightBinding, &height));
                VkDescriptorImageInfo range{sampler, res.view(d.ranges[k]),
                                            VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
                writes.add(imageWrite(kDisplacementRangeBinding, &range));
                for (const Pipeline* p : {items[k].surface, items[k].wireframe}) {
                    if (!p) continue;
                    p->bind(cmd);
                    p->push(cmd, writes.writes());
                    p->pushConstants(cmd, items[k].constants);
                    drawBatches(cmd, *items[k].batches);
                }
            }
        });
    data.targets.storeInto(frame);
}

void DisplacementTechnique::recordShadow(RenderGraph& graph, ShadowTarget& target,
                                         const FrameResources& frame, const GpuScene& scene,
                                         std::span<const uint32_t> draws) const {
    struct Item {
        const Pipeline* pipeline;
        DisplacementConstants constants;
        const std::vector<PatchBatch>* batches;
        DrawResources resources;
        bool tessellated;
        // A solid height's volume (binding 5; the placeholder for any other height).
        std::vector<SurfaceBinding> volume;
    };
    struct Data {
        ImageHandle map;
        BufferHandle uniforms;
        std::vector<ImageHandle> heights, ranges;
        std::vector<BufferHandle> mappings; // a solid height's numbers (binding 2)
    };
    std::vector<Item> items;
    for (uint32_t i : draws) {
        const Resolved& r = resolved_.at(i, "displacement");
        auto caster = r.shadow.find({target.slopeBias, target.constantBias});
        if (caster == r.shadow.end())
            throw Error("displacement: recordShadow() needs a caster prepare() did not make");
        const DrawResources& resources = frame.scene.draws[i];
        items.push_back(
            {caster->second,
             constantsFrom(scene.draws()[i].constants, r, frame.extent, float(target.layer)),
             &r.batches,
             resources,
             r.shape.tessellated,
             {SurfaceBinding::sampled(kSolidTextureBinding, resources.solid,
                                      materialSamplers_.solid(),
                                      vertexStages(r.shape.tessellated))}});
    }
    const uint32_t layer = target.layer;
    const Data& data = graph.addPass<Data>(
        "displacement shadow layer " + std::to_string(layer), PassKind::Graphics,
        [&](PassBuilder& b, Data& d) {
            d.map = b.depthAttachment(*target.map, AttachmentLoad::load(), layer);
            d.uniforms = b.read(frame.uniforms, Access::UniformGraphics);
            for (const Item& item : items) {
                d.heights.push_back(readHeight(b, item.resources, item.tessellated));
                d.ranges.push_back(readRange(b, item.resources, item.tessellated));
                d.mappings.push_back(b.read(item.resources.mapping, Access::UniformGraphics));
                readBindings(b, item.volume);
            }
        },
        [items, sampler = sampler_](const PassResources& res, const Data& d, VkCommandBuffer cmd) {
            VkDescriptorBufferInfo uniforms{res.buffer(d.uniforms), 0, sizeof(FrameUniforms)};
            for (size_t k = 0; k < items.size(); ++k) {
                const Item& item = items[k];
                VkDescriptorImageInfo height{sampler, res.view(d.heights[k]),
                                             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
                VkDescriptorBufferInfo mapping{res.buffer(d.mappings[k]), 0,
                                               sizeof(MappingUniforms)};
                VkDescriptorImageInfo range{sampler, res.view(d.ranges[k]),
                                            VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
                BindingWrites writes(res, item.volume);
                writes.add(bufferWrite(0, &uniforms));
                writes.add(bufferWrite(kMappingBinding, &mapping));
                writes.add(imageWrite(kDisplacementHeightBinding, &height));
                writes.add(imageWrite(kDisplacementRangeBinding, &range));
                item.pipeline->bind(cmd);
                item.pipeline->push(cmd, writes.writes());
                item.pipeline->pushConstants(cmd, item.constants);
                drawBatches(cmd, *item.batches);
            }
        });
    *target.map = data.map;
}

} // namespace texel
