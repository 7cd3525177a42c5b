#include "tools/texel-view/debug_view_pass.h"

#include "engine/core/error.h"
#include "shaders/overlay/debug_image_array.frag.h"
#include "shaders/overlay/debug_image_image.frag.h"
#include "shaders/overlay/debug_image_sat.frag.h"
#include "shaders/overlay/debug_view.frag.h"
#include "shaders/tonemap/fullscreen.vert.h"

#include <algorithm>

namespace texel {
namespace {

// debug_image.frag's push constants.
struct ImageParams {
    int32_t width, height, level, layer;
    float scale;
    int32_t channels, decoded;
};

uint32_t channelsOf(VkFormat format) {
    switch (format) {
    case VK_FORMAT_R8_UNORM:
    case VK_FORMAT_R8_SRGB:
    case VK_FORMAT_R16_SFLOAT:
    case VK_FORMAT_R32_SFLOAT:
    case VK_FORMAT_D16_UNORM:
    case VK_FORMAT_D32_SFLOAT:
    case VK_FORMAT_X8_D24_UNORM_PACK32:
    case VK_FORMAT_D24_UNORM_S8_UINT:
    case VK_FORMAT_D32_SFLOAT_S8_UINT:
        return 1;
    default:
        return 4;
    }
}

// Window pixels per texel: the largest whole factor that fits when the image is smaller than the
// window (so a texel is a square of pixels), the fraction that fits when it is larger.
float fitScale(VkExtent2D window, uint32_t width, uint32_t height) {
    const float s =
        std::min(float(window.width) / float(width), float(window.height) / float(height));
    return s >= 1.0f ? std::floor(s) : s;
}

const Image* drawImage(const GpuDraw& draw, const std::string& name) {
    if (name == "texture") return draw.texture;
    auto it = draw.images.find(name);
    return it == draw.images.end() ? nullptr : it->second;
}

} // namespace

const std::vector<std::string>& debugViewNames() {
    static const std::vector<std::string> names = {"final",  "hdr",   "depth",
                                                   "shadow", "image", "sat"};
    return names;
}

std::string describe(const DebugSource& s) {
    const std::string name = debugViewNames()[size_t(s.view)];
    switch (s.view) {
    case DebugView::Shadow:
        return name + " " + std::to_string(s.layer);
    case DebugView::Image:
        return name + " " + std::to_string(s.draw) + " " + s.image + " " + std::to_string(s.level);
    case DebugView::Sat:
        return name + " " + std::to_string(s.draw);
    default:
        return name;
    }
}

DebugCatalog debugCatalog(const GpuScene& scene, uint32_t shadowLayers) {
    DebugCatalog catalog;
    catalog.shadowLayers = shadowLayers;
    const std::vector<GpuDraw>& draws = scene.draws();
    for (uint32_t d = 0; d < draws.size(); ++d) {
        const auto add = [&](const std::string& name, const Image* image) {
            if (!image || image->desc().kind != ImageKind::Image2D) return;
            const ImageDesc& desc = image->desc();
            if (desc.width * desc.height <= 1) return; // a placeholder
            catalog.images.push_back({d, name, desc.width, desc.height, desc.mipLevels});
        };
        add("texture", draws[d].texture);
        for (const auto& [name, image] : draws[d].images)
            add(name, image);
        if (draws[d].sat != scene.noSat()) catalog.satDraws.push_back(d);
    }
    return catalog;
}

void DebugViewPass::checkSource(const DebugSource& s, const GpuScene& scene,
                                uint32_t shadowLayers) {
    const size_t draws = scene.draws().size();
    if (s.view == DebugView::Shadow && s.layer >= shadowLayers)
        throw InputError("view shadow " + std::to_string(s.layer) + ": the frame has " +
                         std::to_string(shadowLayers) + " shadow-map layers");
    if ((s.view == DebugView::Image || s.view == DebugView::Sat) && s.draw >= draws)
        throw InputError("view " + describe(s) + ": the scene has " + std::to_string(draws) +
                         " draws");
    if (s.view == DebugView::Image) {
        const Image* image = drawImage(scene.draws()[s.draw], s.image);
        if (!image || image->desc().kind != ImageKind::Image2D)
            throw InputError("view " + describe(s) + ": draw " + std::to_string(s.draw) +
                             " has no 2D image '" + s.image + "'");
        if (s.level >= image->desc().mipLevels)
            throw InputError("view " + describe(s) + ": the image has " +
                             std::to_string(image->desc().mipLevels) + " mip levels");
    }
    if (s.view == DebugView::Sat && scene.draws()[s.draw].sat == scene.noSat())
        throw InputError("view " + describe(s) + ": draw " + std::to_string(s.draw) +
                         " has no SAT (its material's filter is not sat)");
}

DebugViewPass::DebugViewPass(Context& ctx, SamplerCache& samplers, VkFormat displayFormat) {
    for (int view = 0; view < 2; ++view) {
        GraphicsPipelineDesc desc;
        desc.name = view == 0 ? "debug view hdr" : "debug view depth";
        desc.shaders = {{spirvOf(spv_tonemap_fullscreen_vert), VK_SHADER_STAGE_VERTEX_BIT},
                        {spirvOf(spv_overlay_debug_view_frag), VK_SHADER_STAGE_FRAGMENT_BIT}};
        desc.bindings = {
            {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}};
        desc.pushConstantBytes = 8;
        desc.specialization.set(0, int32_t(view));
        desc.colorFormats = {displayFormat};
        desc.depthTest = desc.depthWrite = false;
        desc.cullMode = VK_CULL_MODE_NONE;
        pipelines_[size_t(view)] = createGraphicsPipeline(ctx, desc);
    }
    const auto imagePipeline = [&](const char* name, std::span<const uint32_t> fragment,
                                   std::vector<DescriptorBinding> bindings) {
        GraphicsPipelineDesc desc;
        desc.name = name;
        desc.shaders = {{spirvOf(spv_tonemap_fullscreen_vert), VK_SHADER_STAGE_VERTEX_BIT},
                        {fragment, VK_SHADER_STAGE_FRAGMENT_BIT}};
        desc.bindings = std::move(bindings);
        desc.pushConstantBytes = sizeof(ImageParams);
        desc.colorFormats = {displayFormat};
        desc.depthTest = desc.depthWrite = false;
        desc.cullMode = VK_CULL_MODE_NONE;
        return createGraphicsPipeline(ctx, desc);
    };
    const DescriptorBinding sampled{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                    VK_SHADER_STAGE_FRAGMENT_BIT};
    image_ =
        imagePipeline("debug view image", spirvOf(spv_overlay_debug_image_image_frag), {sampled});
    array_ = imagePipeline("debug view array layer", spirvOf(spv_overlay_debug_image_array_frag),
                           {sampled});
    sat_ = imagePipeline("debug view sat", spirvOf(spv_overlay_debug_image_sat_frag),
                         {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT},
                          {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT}});
    SamplerDesc s;
    s.magFilter = s.minFilter = VK_FILTER_NEAREST;
    s.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    s.addressMode = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    sampler_ = samplers.get(s);
}

ImageHandle DebugViewPass::recordWindowSized(RenderGraph& graph, DebugView view,
                                             ImageHandle display, const DebugInputs& inputs,
                                             const Camera& camera) const {
    struct Data {
        ImageHandle source, out;
    };
    const Pipeline& pipeline = pipelines_[view == DebugView::Hdr ? 0 : 1];
    const struct Params { float near, far; } params{camera.near, camera.far};
    const Data& data = graph.addPass<Data>(
        view == DebugView::Hdr ? "debug view: hdr" : "debug view: depth", PassKind::Graphics,
        [&](PassBuilder& b, Data& d) {
            d.source =
                b.read(view == DebugView::Hdr ? inputs.hdr : inputs.depth, Access::SampledFragment);
            d.out = b.colorAttachment(display, AttachmentLoad::dontCare());
        },
        [this, &pipeline, params](const PassResources& res, const Data& d, VkCommandBuffer cmd) {
            pipeline.bind(cmd);
            VkDescriptorImageInfo info{sampler_, res.view(d.source),
                                       VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
            VkWriteDescriptorSet writes[] = {imageWrite(0, &info)};
            pipeline.push(cmd, writes);
            pipeline.pushConstants(cmd, params);
            vkCmdDraw(cmd, 3, 1, 0, 0);
        });
    return data.out;
}

ImageHandle DebugViewPass::record(RenderGraph& graph, const DebugSource& source,
                                  ImageHandle display, const DebugInputs& inputs,
                                  const GpuScene& scene, const Camera& camera) const {
    switch (source.view) {
    case DebugView::Final:
        return display;
    case DebugView::Hdr:
        if (!inputs.hdr.valid()) return display;
        [[fallthrough]];
    case DebugView::Depth:
        return recordWindowSized(graph, source.view, display, inputs, camera);
    default:
        break;
    }
    const VkExtent2D window = mipExtent2D(graph.imageDesc(display), 0);
    ImageParams params{};
    ImageHandle image;
    BufferHandle table, mean;
    const Pipeline* pipeline = nullptr;
    if (source.view == DebugView::Shadow) {
        if (!inputs.shadowMaps.valid()) return display;
        const ImageDesc& desc = graph.imageDesc(inputs.shadowMaps);
        if (source.layer >= desc.layers) return display;
        image = inputs.shadowMaps;
        params = {int32_t(desc.width), int32_t(desc.height), 0, int32_t(source.layer), 0, 1, 0};
        pipeline = &array_;
    } else {
        if (!inputs.scene || source.draw >= inputs.scene->draws.size()) return display;
        const DrawResources& draw = inputs.scene->draws[source.draw];
        const GpuDraw& gpuDraw = scene.draws()[source.draw];
        if (source.view == DebugView::Sat) {
            if (gpuDraw.sat == scene.noSat()) return display;
            const ImageDesc& desc = gpuDraw.texture->desc();
            table = draw.satTable, mean = draw.satMean;
            params = {int32_t(desc.width), int32_t(desc.height), 0, 0, 0, 4, 0};
            pipeline = &sat_;
        } else {
            const Image* img = drawImage(gpuDraw, source.image);
            if (!img || img->desc().kind != ImageKind::Image2D ||
                source.level >= img->desc().mipLevels)
                return display;
            image = source.image == "texture" ? draw.texture : draw.images.at(source.image);
            const VkExtent2D size = mipExtent2D(img->desc(), source.level);
            params = {int32_t(size.width),
                      int32_t(size.height),
                      int32_t(source.level),
                      0,
                      0,
                      int32_t(channelsOf(img->desc().format)),
                      isSrgbFormat(img->desc().format) ? 1 : 0};
            pipeline = &image_;
        }
    }
    params.scale = fitScale(window, uint32_t(params.width), uint32_t(params.height));
    struct Data {
        ImageHandle image, out;
        BufferHandle table, mean;
    };
    const Data& data = graph.addPass<Data>(
        "debug view: " + describe(source), PassKind::Graphics,
        [&](PassBuilder& b, Data& d) {
            if (image.valid()) d.image = b.read(image, Access::SampledFragment);
            if (table.valid()) {
                d.table = b.read(table, Access::StorageBufferReadGraphics);
                d.mean = b.read(mean, Access::StorageBufferReadGraphics);
            }
            d.out = b.colorAttachment(display, AttachmentLoad::dontCare());
        },
        [this, pipeline, params](const PassResources& res, const Data& d, VkCommandBuffer cmd) {
            pipeline->bind(cmd);
            if (d.image.valid()) {
                VkDescriptorImageInfo info{sampler_, res.view(d.image),
                                           VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
                VkWriteDescriptorSet writes[] = {imageWrite(0, &info)};
                pipeline->push(cmd, writes);
            } else {
                VkDescriptorBufferInfo t{res.buffer(d.table), 0, VK_WHOLE_SIZE},
                    m{res.buffer(d.mean), 0, VK_WHOLE_SIZE};
                VkWriteDescriptorSet writes[] = {
                    bufferWrite(0, &t, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER),
                    bufferWrite(1, &m, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER)};
                pipeline->push(cmd, writes);
            }
            pipeline->pushConstants(cmd, params);
            vkCmdDraw(cmd, 3, 1, 0, 0);
        });
    return data.out;
}

} // namespace texel
