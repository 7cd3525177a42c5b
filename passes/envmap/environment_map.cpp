#include "passes/envmap/environment_map.h"

#include "engine/io/convert.h"
#include "engine/render/environment_source.h"
#include "shaders/envmap/cube_to_map.comp.h"
#include "shaders/envmap/latlong_to_cube.comp.h"
#include "shaders/envmap/prefilter_ggx.comp.h"

#include <cmath>

namespace texel {
namespace {

constexpr VkFormat kEnvFormat = VK_FORMAT_R16G16B16A16_SFLOAT;

Image makeImage(Allocator& allocator, const MipChainRecorder& mips, ImageKind kind, uint32_t w,
                uint32_t h, const std::string& name) {
    ImageDesc desc{kind, kEnvFormat, w, h};
    desc.mipLevels = 0; // the full chain
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                 VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_STORAGE_BIT;
    if (mips) mips.prepare(desc);
    return Image(allocator, resolvedDesc(desc), name);
}

Pipeline computePipeline(Context& ctx, const std::string& name, std::span<const uint32_t> code,
                         uint32_t pushBytes, int map = -1) {
    ComputePipelineDesc d;
    d.name = name;
    d.shader = {code, VK_SHADER_STAGE_COMPUTE_BIT};
    d.bindings = {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
                  {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}};
    d.pushConstantBytes = pushBytes;
    if (map >= 0) d.specialization.set(0, int32_t(map));
    return createComputePipeline(ctx, d);
}

// A compute pass sampling `src` (every mip) and writing level 0 of `dst` (every layer), one
// invocation per texel in 8x8 groups; returns dst's new version.
template <class Push>
ImageHandle convertPass(RenderGraph& graph, const std::string& name, const Pipeline& pipeline,
                        VkSampler sampler, ImageHandle src, ImageHandle dst,
                        const ImageDesc& dstDesc, Push push) {
    struct Data {
        ImageHandle src, dst;
    };
    const uint32_t layers = layerCount(dstDesc);
    return graph
        .addPass<Data>(
            name, PassKind::Compute,
            [&](PassBuilder& b, Data& d) {
                d.src = b.sample(src, VK_SHADER_STAGE_COMPUTE_BIT);
                d.dst = b.storageWrite(dst, Subresource::mip(0));
            },
            [&pipeline, sampler, push, dstDesc, layers](const PassResources& res, const Data& d,
                                                        VkCommandBuffer cmd) {
                pipeline.bind(cmd);
                VkDescriptorImageInfo in{sampler, res.view(d.src),
                                         VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
                VkDescriptorImageInfo out{VK_NULL_HANDLE, res.storageView(d.dst, 0),
                                          VK_IMAGE_LAYOUT_GENERAL};
                VkWriteDescriptorSet writes[] = {
                    imageWrite(0, &in), imageWrite(1, &out, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE)};
                pipeline.push(cmd, writes);
                pipeline.pushConstants(cmd, push);
                vkCmdDispatch(cmd, (dstDesc.width + 7) / 8, (dstDesc.height + 7) / 8, layers);
            })
        .dst;
}

// One level `level` of the prefiltered cube from the whole source cube.
template <class Push>
ImageHandle prefilterPass(RenderGraph& graph, const std::string& name, const Pipeline& pipeline,
                          VkSampler sampler, ImageHandle src, ImageHandle dst, uint32_t level,
                          Push push) {
    struct Data {
        ImageHandle src, dst;
    };
    return graph
        .addPass<Data>(
            name, PassKind::Compute,
            [&](PassBuilder& b, Data& d) {
                d.src = b.sample(src, VK_SHADER_STAGE_COMPUTE_BIT);
                d.dst = b.storageWrite(dst, Subresource::mip(level));
            },
            [&pipeline, sampler, push, level](const PassResources& res, const Data& d,
                                              VkCommandBuffer cmd) {
                pipeline.bind(cmd);
                VkDescriptorImageInfo in{sampler, res.view(d.src),
                                         VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
                VkDescriptorImageInfo out{VK_NULL_HANDLE, res.storageView(d.dst, level),
                                          VK_IMAGE_LAYOUT_GENERAL};
                VkWriteDescriptorSet writes[] = {
                    imageWrite(0, &in), imageWrite(1, &out, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE)};
                pipeline.push(cmd, writes);
                pipeline.pushConstants(cmd, push);
                const uint32_t groups = (uint32_t(push.size) + 7) / 8;
                vkCmdDispatch(cmd, groups, groups, 6);
            })
        .dst;
}

ImageHandle importSampled(RenderGraph& graph, const Image& image) {
    return graph.importImage(image.name(), external(image),
                             ImageState::after(Access::SampledFragment));
}

} // namespace

std::vector<DescriptorBinding> environmentDescriptorBindings(VkShaderStageFlags stages,
                                                             uint32_t base) {
    return {{base, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, stages},
            {base + 1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, stages},
            {base + 2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, stages},
            {base + 3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, stages},
            {base + 4, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, stages}};
}

void readEnvironment(PassBuilder& b, const EnvironmentResources& env) {
    b.read(env.uniforms, Access::UniformGraphics);
    b.sample(env.cube);
    b.sample(env.latLong);
    b.sample(env.sphereMap);
    b.sample(env.prefiltered);
}

EnvironmentWrites::EnvironmentWrites(const PassResources& res, const EnvironmentResources& env) {
    const VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    images[0] = {env.cubeSampler, res.view(env.cube), layout};
    images[1] = {env.mapSampler, res.view(env.latLong), layout};
    images[2] = {env.mapSampler, res.view(env.sphereMap), layout};
    images[3] = {env.cubeSampler, res.view(env.prefiltered), layout};
    buffer = {res.buffer(env.uniforms), 0, sizeof(EnvironmentUniforms)};
    writes[0] = bufferWrite(kEnvironmentBinding, &buffer);
    for (uint32_t i = 0; i < kEnvironmentBindingCount - 1; ++i)
        writes[i + 1] = imageWrite(kEnvironmentBinding + 1 + i, &images[i]);
}

EnvironmentMap::EnvironmentMap(Context& ctx, Allocator& allocator, SamplerCache& samplers,
                               const Environment& env, const MipChainRecorder& mips,
                               VkSamplerMipmapMode frameCubeMip)
    : env_(env) {
    const EnvironmentSource source =
        loadEnvironmentSource(env, std::min(ctx.features().maxImageDimension2D,
                                            4 * ctx.features().maxImageDimensionCube));
    const uint32_t s = source.faceSize;
    cube_ = makeImage(allocator, mips, ImageKind::Cube, s, s, "environment cube");
    const bool fromLatLong = source.kind == EnvironmentSource::Kind::LatLong;
    latLong_ = fromLatLong ? makeImage(allocator, mips, ImageKind::Image2D, source.latLong.width,
                                       source.latLong.height, "environment lat-long")
                           : makeImage(allocator, mips, ImageKind::Image2D, 4 * s, 2 * s,
                                       "environment lat-long");
    sphereMap_ =
        makeImage(allocator, mips, ImageKind::Image2D, 2 * s, 2 * s, "environment sphere map");
    {
        ImageDesc desc{ImageKind::Cube, kEnvFormat, s, s};
        // Down to 8x8 faces at most (a wide lobe still varies across a face), so a small cube
        // has fewer, coarser roughness steps.
        const uint32_t toEight = fullMipCount(s, s) > 3 ? fullMipCount(s, s) - 3 : 1;
        desc.mipLevels = std::min(kPrefilteredLevels, toEight);
        desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT;
        prefiltered_ = Image(allocator, resolvedDesc(desc), "environment prefiltered");
    }

    SamplerDesc cubeSampler;
    cubeSampler.addressMode = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    cubeSampler_ = samplers.get(cubeSampler);
    cubeSampler.mipmapMode = frameCubeMip;
    frameCubeSampler_ = samplers.get(cubeSampler);
    mapSampler_ = samplers.get(SamplerDesc{}); // REPEAT: u wraps across the lat-long seam

    // The files' texels: the cube's faces, or the lat-long map, with their mips.
    {
        RenderGraph graph;
        Uploader uploader(allocator);
        if (fromLatLong)
            uploader.uploadImage(graph, latLong_,
                                 texel::convert(source.latLong, PixelType::F16, ColorSpace::Linear),
                                 mips);
        else
            uploader.uploadImage(
                graph, cube_, texel::convert(source.cubeLayers, PixelType::F16, ColorSpace::Linear),
                mips);
        graph.run(ctx, allocator, {});
    }
    // What is made from them: lat-long -> cube, or cube -> lat-long; cube -> sphere map.
    const Pipeline toCube = computePipeline(ctx, "environment lat-long to cube",
                                            spirvOf(spv_envmap_latlong_to_cube_comp), 4);
    const Pipeline toLatLong = computePipeline(ctx, "environment cube to lat-long",
                                               spirvOf(spv_envmap_cube_to_map_comp), 8, 0);
    const Pipeline toSphere = computePipeline(ctx, "environment cube to sphere map",
                                              spirvOf(spv_envmap_cube_to_map_comp), 8, 1);
    RenderGraph graph;
    ImageHandle cube = fromLatLong ? graph.importImage(cube_.name(), external(cube_))
                                   : importSampled(graph, cube_);
    ImageHandle latLong = fromLatLong ? importSampled(graph, latLong_)
                                      : graph.importImage(latLong_.name(), external(latLong_));
    if (fromLatLong) {
        cube = convertPass(graph, "environment lat-long to cube", toCube, mapSampler_, latLong,
                           cube, cube_.desc(), int32_t(s));
        cube = mips.record(graph, cube, cube_.desc(), cube_.name());
    } else {
        latLong = convertPass(graph, "environment cube to lat-long", toLatLong, cubeSampler_, cube,
                              latLong, latLong_.desc(),
                              glm::ivec2(latLong_.desc().width, latLong_.desc().height));
        latLong = mips.record(graph, latLong, latLong_.desc(), latLong_.name());
    }
    ImageHandle sphere = graph.importImage(sphereMap_.name(), external(sphereMap_));
    sphere = convertPass(graph, "environment cube to sphere map", toSphere, cubeSampler_, cube,
                         sphere, sphereMap_.desc(), glm::ivec2(2 * s, 2 * s));
    sphere = mips.record(graph, sphere, sphereMap_.desc(), sphereMap_.name());
    // The roughness levels, each from the finished cube (its mips serve the wide lobes).
    const Pipeline prefilter = computePipeline(ctx, "environment GGX prefilter",
                                               spirvOf(spv_envmap_prefilter_ggx_comp), 16);
    ImageHandle rough = graph.importImage(prefiltered_.name(), external(prefiltered_));
    const uint32_t levels = prefiltered_.desc().mipLevels;
    for (uint32_t k = 0; k < levels; ++k) {
        struct Push {
            int32_t size, sourceSize, sampleCount;
            float roughness;
        } push{int32_t(mipSize(s, k)), int32_t(s), int32_t(kPrefilterSamples),
               levels > 1 ? float(k) / float(levels - 1) : 0.0f};
        rough = prefilterPass(graph, "environment GGX prefilter level " + std::to_string(k),
                              prefilter, cubeSampler_, cube, rough, k, push);
    }
    graph.exportImage(rough, Access::SampledFragment);
    graph.exportImage(cube, Access::SampledFragment);
    graph.exportImage(latLong, Access::SampledFragment);
    graph.exportImage(sphere, Access::SampledFragment);
    // Timed (a timestamp pair per pass: nothing next to the work) for texel-bench-envmap.
    RunOptions timed;
    timed.timings = true;
    makeTimings_ = graph.run(ctx, allocator, timed);

    EnvironmentUniforms u;
    const float radians = env.rotation * 3.14159265358979f / 180.0f;
    u.rotation = glm::vec4(std::cos(radians), std::sin(radians), 0, 0);
    u.params = glm::vec4(env.intensity, float(cube_.desc().mipLevels),
                         float(prefiltered_.desc().mipLevels - 1), 0);
    uniforms_ = Buffer(allocator, sizeof(u), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                       MemoryUsage::Upload, "environment uniforms");
    uniforms_.write(&u, sizeof(u));
    uniformValues_ = u;
}

EnvironmentResources EnvironmentMap::import(RenderGraph& graph) const {
    EnvironmentResources r;
    r.cube = importSampled(graph, cube_);
    r.latLong = importSampled(graph, latLong_);
    r.sphereMap = importSampled(graph, sphereMap_);
    r.prefiltered = importSampled(graph, prefiltered_);
    r.uniforms = graph.importBuffer(uniforms_.name(), uniforms_.handle(), uniforms_.size(),
                                    BufferState::after(Access::UniformGraphics));
    r.cubeSampler = frameCubeSampler_;
    r.mapSampler = mapSampler_;
    r.mipLevels = cube_.desc().mipLevels;
    r.faceSize = cube_.desc().width;
    r.rotation = glm::vec2(uniformValues_.rotation);
    r.background = env_.background;
    return r;
}

} // namespace texel
