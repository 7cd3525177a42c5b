#include "passes/decal/decal_renderer.h"

#include "engine/core/error.h"
#include "engine/io/load_pattern.h"
#include "engine/render/device_budget.h"
#include "engine/render/sampled_image.h"
#include "engine/render/upload.h"
#include "passes/decal/decal_geometry.h"
#include "passes/frame/surface_pass.h"
#include "shaders/decal/polygon_function.frag.h"
#include "shaders/decal/polygon_image.frag.h"
#include "shaders/decal/projected.vert.h"
#include "shaders/decal/projected_function.frag.h"
#include "shaders/decal/projected_image.frag.h"
#include "shaders/forward/mesh.vert.h"

#include <algorithm>
#include <map>
#include <tuple>

namespace texel {
namespace {

// TEXEL_DECAL_* of shaders/decal/patterns.inc: the index in decalPatternNames(); an image
// pattern is one past them (its own shader variant).
int32_t patternConstant(const Decal& d) {
    const auto& names = decalPatternNames();
    return int32_t(std::find(names.begin(), names.end(), d.pattern) - names.begin());
}

// Box -> world for the unit box of DecalFrame::worldToBox.
glm::mat4 boxToWorld(const DecalFrame& f) {
    glm::mat4 m(1.0f);
    m[0] = glm::vec4(f.t * f.size.x, 0.0f);
    m[1] = glm::vec4(f.b * f.size.y, 0.0f);
    // Right-handed whatever the mesh's tangent sign (B = w N x T): the box is symmetric in d,
    // so d may run along -N, and its faces keep the winding the pipeline culls by.
    const float hand = glm::dot(glm::cross(f.t, f.b), f.n) < 0 ? -1.0f : 1.0f;
    m[2] = glm::vec4(hand * f.n * f.depth, 0.0f);
    m[3] = glm::vec4(f.center - 0.5f * glm::vec3(m[0] + m[1]), 1.0f);
    return m;
}

} // namespace

DecalRenderer::DecalRenderer(Context& ctx, Allocator& allocator, SamplerCache& samplers,
                             const GpuScene& scene, const FrameVariant& variant,
                             const DecalOptions& options)
    : writeDepth_(options.writeDepth) {
    const Scene& s = scene.scene();
    if (s.decals.empty()) return;
    SamplerDesc nearest;
    nearest.magFilter = nearest.minFilter = VK_FILTER_NEAREST;
    nearest.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    nearest.addressMode = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    depthSampler_ = samplers.get(nearest);
    // The pattern images as the outline tracer reads them: bilinear, clamped to the edge.
    SamplerDesc pattern;
    pattern.addressMode = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    patternSampler_ = samplers.get(pattern);
    loadPatternImages(ctx, allocator, s);

    // One pipeline per (form, pattern) the decals use.
    std::map<std::pair<Decal::Kind, int32_t>, const Pipeline*> made;
    auto pipelineFor = [&](const Decal& d) {
        const bool image = !d.patternImage.empty();
        const std::pair key{d.kind, patternConstant(d)};
        if (auto it = made.find(key); it != made.end()) return it->second;
        const std::string name = image ? "image" : d.pattern;
        const VkShaderStageFlagBits fragment = VK_SHADER_STAGE_FRAGMENT_BIT;
        GraphicsPipelineDesc desc;
        if (d.kind == Decal::Kind::Polygon) {
            desc = surfacePipelineDesc(
                "detail polygons " + name,
                {{spirvOf(spv_forward_mesh_vert), VK_SHADER_STAGE_VERTEX_BIT},
                 {image ? spirvOf(spv_decal_polygon_image_frag)
                        : spirvOf(spv_decal_polygon_function_frag),
                  fragment}},
                image
                    ? std::vector<DescriptorBinding>{{1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                                      fragment}}
                    : std::vector<DescriptorBinding>{},
                sizeof(DrawConstants), variant);
            desc.depthWrite = options.writeDepth;
            desc.depthBias = options.polygonBias;
            desc.alphaBlend = true;
        } else {
            desc.name = "projected decal " + name;
            desc.shaders = {{spirvOf(spv_decal_projected_vert), VK_SHADER_STAGE_VERTEX_BIT},
                            {image ? spirvOf(spv_decal_projected_image_frag)
                                   : spirvOf(spv_decal_projected_function_frag),
                             fragment}};
            desc.bindings = {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                              VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT},
                             {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fragment}};
            if (image)
                desc.bindings.push_back({2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fragment});
            desc.pushConstantBytes = sizeof(DrawConstants);
            desc.colorFormats = {kHdrFormat};
            // The box's far faces: one fragment per pixel, also with the camera inside the box.
            desc.cullMode = VK_CULL_MODE_FRONT_BIT;
            // Multiplicative: dst * src (shaders/decal/projected.frag.glsl); alpha kept.
            ColorBlend multiply;
            multiply.enable = true;
            multiply.srcColor = VK_BLEND_FACTOR_DST_COLOR;
            multiply.dstColor = VK_BLEND_FACTOR_ZERO;
            multiply.srcAlpha = VK_BLEND_FACTOR_ZERO;
            multiply.dstAlpha = VK_BLEND_FACTOR_ONE;
            desc.colorBlends = {multiply};
        }
        desc.specialization.set(0, key.second);
        pipelines_.push_back(std::make_unique<Pipeline>(createGraphicsPipeline(ctx, desc)));
        return made[key] = pipelines_.back().get();
    };

    // Work shared by decals is done once: each target mesh file or shape built (an OBJ read)
    // once, each outline (pattern, outline, threshold, tolerance) traced once.
    std::map<std::string, Mesh> meshes; // by OBJ path or shape name: what meshOf reads
    using OutlineKey = std::tuple<std::string, Decal::Outline, float, float>;
    std::map<OutlineKey, std::vector<ConvexPiece>> outlines;
    // The detail polygons share one vertex buffer: checked against the device's largest
    // allocation as it grows, so a scene asking for more is an input error naming the decal
    // that passed it (not a crash in the driver, nor gigabytes built first).
    const DeviceLimits limits = deviceLimits(ctx);
    std::vector<Vertex> vertices;
    for (size_t i = 0; i < s.decals.size(); ++i) {
        const Decal& d = s.decals[i];
        const std::string key = "decal." + std::to_string(i);
        const MeshInstance& target = s.meshes.at(d.mesh);
        const glm::mat4 model = target.transform();
        const std::string source = target.file.empty() ? target.shape : target.file.string();
        auto built = meshes.find(source);
        if (built == meshes.end()) {
            built = meshes.emplace(source, meshOf(target)).first;
            ++meshesBuilt_;
        }
        const Mesh& mesh = built->second;
        const DecalFrame frame = placeDecal(d, mesh, model, key);
        DrawConstants constants = scene.draws().at(d.mesh).constants;
        constants.color = glm::vec4(d.color, d.opacity);
        const PatternImage* image =
            d.patternImage.empty() ? nullptr : &patternImages_.at(d.patternImage.string());
        if (d.kind == Decal::Kind::Polygon) {
            const bool traced = d.outline == Decal::Outline::Traced;
            const OutlineKey outlineKey{d.pattern, d.outline, traced ? d.outlineThreshold : 0.0f,
                                        traced ? d.outlineTolerance : 0.0f};
            auto outline = outlines.find(outlineKey);
            if (outline == outlines.end()) {
                const AlphaGrid alpha = patternAlpha(d, image ? &image->pattern : nullptr);
                std::vector<ConvexPiece> pieces;
                try {
                    pieces = decalOutline(d, alpha);
                } catch (const InputError& e) {
                    throw InputError("'" + key + ".pattern': " + e.what());
                }
                outline = outlines.emplace(outlineKey, std::move(pieces)).first;
                ++outlinesMade_;
            }
            const std::vector<Vertex> polygons =
                detailPolygons(frame, outline->second, mesh, model);
            if (polygons.empty()) continue; // the outline misses the mesh: nothing to draw
            const size_t total = vertices.size() + polygons.size();
            const std::string what = "the detail polygons of decals 0 to " + std::to_string(i) +
                                     " (" + std::to_string(total) + " vertices)";
            checkAllocation(limits, total * sizeof(Vertex), "'" + key + "'", what);
            if (total * sizeof(Vertex) > kMaxDetailPolygonBytes)
                throw InputError("'" + key + "': " + what + ", " + std::to_string(sizeof(Vertex)) +
                                 " bytes each, would exceed texel's budget of " +
                                 std::to_string(kMaxDetailPolygonBytes >> 20) +
                                 " MiB of detail polygons (README, \"Input limits\")");
            polygons_.push_back({pipelineFor(d), constants, uint32_t(vertices.size()),
                                 uint32_t(polygons.size()), image ? image->gpu.get() : nullptr});
            vertices.insert(vertices.end(), polygons.begin(), polygons.end());
        } else {
            constants.model = boxToWorld(frame);
            projected_.push_back({pipelineFor(d), constants, image ? image->gpu.get() : nullptr});
        }
    }
    // The host copies served the outlines: a 16384^2 pattern's is 1 GiB.
    for (auto& [path, image] : patternImages_)
        image.pattern = ImageData{};
    if (!vertices.empty()) {
        const VkDeviceSize bytes = vertices.size() * sizeof(Vertex);
        vertices_ = Buffer(allocator, bytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, MemoryUsage::Upload,
                           "detail polygons");
        vertices_.write(vertices.data(), bytes);
        vertices_.flush();
    }
}

void DecalRenderer::loadPatternImages(Context& ctx, Allocator& allocator, const Scene& s) {
    RenderGraph graph;
    Uploader uploader(allocator);
    for (size_t i = 0; i < s.decals.size(); ++i) {
        const Decal& d = s.decals[i];
        if (d.patternImage.empty() || patternImages_.count(d.patternImage.string())) continue;
        PatternImage image;
        try {
            image.pattern = loadPatternImage(d.patternImage, ctx.features().maxImageDimension2D);
        } catch (const InputError& e) {
            throw InputError("'decal." + std::to_string(i) + ".pattern': " + e.what());
        }
        // The chain by blits (sRGB blits filter in linear light; alpha stays linear).
        uploadSampledImage(allocator, uploader, graph, MipChainRecorder{}, image.pattern,
                           "decal pattern " + d.patternImage.filename().string(), image.gpu);
        patternImages_.emplace(d.patternImage.string(), std::move(image));
    }
    if (!patternImages_.empty()) graph.run(ctx, allocator, {});
}

std::map<const Image*, ImageHandle> DecalRenderer::importPatterns(RenderGraph& graph) const {
    std::map<const Image*, ImageHandle> out;
    for (const auto& [path, image] : patternImages_)
        out[image.gpu.get()] = graph.importImage(image.gpu->name(), external(*image.gpu),
                                                 ImageState::after(Access::SampledFragment));
    return out;
}

void DecalRenderer::record(RenderGraph& graph, FrameResources& frame) const {
    const std::map<const Image*, ImageHandle> patterns = importPatterns(graph);
    if (!polygons_.empty()) recordPolygons(graph, frame, patterns);
    if (!projected_.empty()) recordProjected(graph, frame, patterns);
}

void DecalRenderer::recordPolygons(RenderGraph& graph, FrameResources& frame,
                                   const std::map<const Image*, ImageHandle>& patterns) const {
    struct Data {
        SurfaceTargets targets;
        BufferHandle vertices;
        std::vector<ImageHandle> patterns; // per draw; invalid for a built-in pattern
    };
    const BufferHandle vertices =
        graph.importBuffer(vertices_.name(), vertices_.handle(), vertices_.size());
    const Data& data = graph.addPass<Data>(
        frame.passName("detail polygons"), PassKind::Graphics,
        [&](PassBuilder& b, Data& out) {
            SurfaceTargets& t = out.targets;
            t.color = frame.colorAttachment(b);
            // Tested against the surface, not written (decals over decals do not fight).
            t.depth = writeDepth_ ? frame.depthAttachment(b)
                                  : b.depthRead(frame.depth);
            t.uniforms = b.read(frame.uniforms, Access::UniformGraphics);
            t.shadowMaps = b.read(frame.shadowMaps, Access::SampledFragment);
            t.shadowSampler = frame.shadowSampler;
            out.vertices = b.read(vertices, Access::VertexBuffer);
            std::map<const Image*, ImageHandle> read;
            for (const PolygonDraw& p : polygons_) {
                if (p.pattern && !read.count(p.pattern))
                    read[p.pattern] = b.read(patterns.at(p.pattern), Access::SampledFragment);
                out.patterns.push_back(p.pattern ? read.at(p.pattern) : ImageHandle{});
            }
        },
        [this](const PassResources& res, const Data& d, VkCommandBuffer cmd) {
            const SurfaceDescriptors frameSet(res, d.targets);
            VkBuffer vb = res.buffer(d.vertices);
            VkDeviceSize offset = 0;
            vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
            for (size_t k = 0; k < polygons_.size(); ++k) {
                const PolygonDraw& p = polygons_[k];
                const bool image = d.patterns[k].valid();
                const VkDescriptorImageInfo map{patternSampler_,
                                                image ? res.view(d.patterns[k]) : VK_NULL_HANDLE,
                                                VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
                VkWriteDescriptorSet writes[] = {frameSet.uniformsWrite(),
                                                 frameSet.shadowMapsWrite(), imageWrite(1, &map)};
                p.pipeline->bind(cmd);
                p.pipeline->push(cmd, std::span(writes, image ? 3 : 2));
                p.pipeline->pushConstants(cmd, p.constants);
                vkCmdDraw(cmd, p.vertexCount, 1, p.firstVertex, 0);
            }
        });
    data.targets.storeInto(frame);
}

void DecalRenderer::recordProjected(RenderGraph& graph, FrameResources& frame,
                                    const std::map<const Image*, ImageHandle>& patterns) const {
    struct Data {
        ImageHandle color, depth;
        BufferHandle uniforms;
        std::vector<ImageHandle> patterns; // per draw; invalid for a built-in pattern
    };
    const Data& data = graph.addPass<Data>(
        frame.passName("projected decals"), PassKind::Graphics,
        [&](PassBuilder& b, Data& out) {
            out.color = frame.colorAttachment(b);
            out.depth = b.sample(frame.depth, VK_SHADER_STAGE_FRAGMENT_BIT);
            out.uniforms = b.read(frame.uniforms, Access::UniformGraphics);
            std::map<const Image*, ImageHandle> read;
            for (const ProjectedDraw& p : projected_) {
                if (p.pattern && !read.count(p.pattern))
                    read[p.pattern] = b.read(patterns.at(p.pattern), Access::SampledFragment);
                out.patterns.push_back(p.pattern ? read.at(p.pattern) : ImageHandle{});
            }
        },
        [this](const PassResources& res, const Data& d, VkCommandBuffer cmd) {
            const VkDescriptorBufferInfo uniforms{res.buffer(d.uniforms), 0, sizeof(FrameUniforms)};
            const VkDescriptorImageInfo depth{depthSampler_, res.view(d.depth),
                                              VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
            for (size_t k = 0; k < projected_.size(); ++k) {
                const ProjectedDraw& p = projected_[k];
                const bool image = d.patterns[k].valid();
                const VkDescriptorImageInfo map{patternSampler_,
                                                image ? res.view(d.patterns[k]) : VK_NULL_HANDLE,
                                                VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
                VkWriteDescriptorSet writes[] = {bufferWrite(0, &uniforms), imageWrite(1, &depth),
                                                 imageWrite(2, &map)};
                p.pipeline->bind(cmd);
                p.pipeline->push(cmd, std::span(writes, image ? 3 : 2));
                p.pipeline->pushConstants(cmd, p.constants);
                vkCmdDraw(cmd, 36, 1, 0, 0);
            }
        });
    frame.hdr = data.color;
}

} // namespace texel
