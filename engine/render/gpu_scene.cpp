#include "engine/render/gpu_scene.h"

#include "engine/core/error.h"
#include "engine/io/load_image.h"
#include "engine/io/load_pattern.h"
#include "engine/mesh/gltf_loader.h"
#include "engine/mesh/obj_loader.h"
#include "engine/mesh/shapes.h"
#include "engine/mesh/teapot.h"
#include "engine/render/builtin_textures.h"
#include "engine/render/sampled_image.h"
#include "engine/render/upload.h"
#include "engine/scene/model_images.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace texel {
namespace {

// Function textures are evaluated per fragment; they share one placeholder image so the
// descriptor set is the same for every draw.
const std::string kFunctionTexture = "function texture placeholder";

// Baked textures: a function texture's pattern as a 256x256 image (texel count small enough that
// the lecture's effects show on a plane receding to the horizon, with no file needed).
constexpr uint32_t kBakedTextureSize = 256;

// An image a loaded model holds (engine/scene/model_images.h), as `space`: a glTF's images are
// decoded at scene load as RGBA8 of the file's bytes, so only the label changes; a normal map
// gets its normal_scale baked in (glTF 2.0 spec 3.9.3: n = normalize(n.xy * scale, n.z)).
ImageData modelImage(const Context& ctx, const MeshInstance& instance, const std::string& text,
                     ColorSpace space) {
    const std::optional<ModelImageName> name = parseModelImageName(text);
    if (!instance.model || instance.model->path != name->model ||
        size_t(name->image) >= instance.model->images.size() ||
        instance.model->images[size_t(name->image)].empty())
        throw InputError("'" + text +
                         "' names no image of this mesh's glTF model (a model's "
                         "images serve only the meshes loaded from it)");
    ImageData image = instance.model->images[size_t(name->image)];
    image.colorSpace = space;
    const uint32_t limit = ctx.features().maxImageDimension2D;
    if (image.width > limit || image.height > limit)
        throw InputError(text + ": " + std::to_string(image.width) + "x" +
                         std::to_string(image.height) + " exceeds the device limit of " +
                         std::to_string(limit));
    if (name->normalScale != 1) {
        for (size_t t = 0; t + 3 < image.bytes.size(); t += 4) {
            uint8_t* px = image.data<uint8_t>() + t;
            glm::vec3 n = glm::vec3(px[0], px[1], px[2]) / 127.5f - 1.0f;
            n = glm::vec3(n.x * name->normalScale, n.y * name->normalScale, n.z);
            n = glm::length(n) > 0 ? glm::normalize(n) : glm::vec3(0, 0, 1);
            for (int c = 0; c < 3; ++c)
                px[c] = uint8_t(std::lround(std::clamp(n[c] * 0.5f + 0.5f, 0.0f, 1.0f) * 255.0f));
        }
    }
    return image;
}

ImageData loadMaterialTexture(const Context& ctx, const MeshInstance& instance,
                              const std::string& texture) {
    if (texture == kFunctionTexture) return makeBuiltinTexture("white", 1);
    if (isModelImageName(texture)) return modelImage(ctx, instance, texture, ColorSpace::SRGB);
    if (isBakedTexture(texture))
        return makeBuiltinTexture(texture.substr(kBakedTexturePrefix.size()), kBakedTextureSize);
    // Color maps are sRGB-encoded; the GPU decodes them when sampling an _SRGB format.
    LoadOptions options;
    options.type = PixelType::U8;
    options.colorSpace = ColorSpace::SRGB;
    options.channels = 4;
    options.maxDimension = ctx.features().maxImageDimension2D;
    return loadImage(texture, options);
}

// A technique parameter's image file, stored as data (engine/scene/technique_params.h).
ImageData loadParamImage(const Context& ctx, const MeshInstance& instance,
                         const ParamImage& image) {
    if (isModelImageName(image.path.string())) {
        if (image.kind != MapKind::Normal)
            throw InputError(image.path.string() + ": a model's image serves only as a normal map");
        return modelImage(ctx, instance, image.path.string(), ColorSpace::Linear);
    }
    LoadOptions options;
    options.colorSpace = ColorSpace::Linear;
    options.fileIsSRGB = false;
    options.maxDimension = ctx.features().maxImageDimension2D;
    if (image.kind == MapKind::Pattern)
        return patternTexture(loadPatternImage(image.path, options.maxDimension));
    if (image.kind == MapKind::Height) {
        options.type = PixelType::F32; // 16-bit height maps keep their precision
        options.channels = 1;          // a colour file's red channel
    } else {
        options.type = PixelType::U8;
        options.channels = 4;
    }
    return loadImage(image.path, options);
}

// The SAT's buffers; the SatRecorder fills them in the upload.
std::unique_ptr<GpuSat> makeSatBuffers(Allocator& allocator, VkDeviceSize tableBytes,
                                       const std::string& name) {
    auto sat = std::make_unique<GpuSat>();
    const VkBufferUsageFlags usage =
        VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    sat->table = Buffer(allocator, tableBytes, usage, MemoryUsage::DeviceLocal, name + " SAT");
    sat->mean = Buffer(allocator, 16, usage, MemoryUsage::DeviceLocal, name + " SAT mean");
    return sat;
}

const GpuMesh& uploadMesh(std::map<std::string, std::unique_ptr<GpuMesh>>& meshes,
                          Allocator& allocator, Uploader& uploader, RenderGraph& graph,
                          const MeshInstance& instance) {
    // A glTF primitive is keyed by its model's mesh (GltfModel::meshes): the nodes that draw the
    // same primitive share one upload.
    const GltfDraw* gltf =
        instance.model ? &instance.model->draws.at(size_t(instance.modelDraw)) : nullptr;
    const std::string key = gltf ? "gltf:" + instance.file.string() +
                                       "#scene=" + std::to_string(instance.gltfScene) +
                                       "#mesh=" + std::to_string(gltf->mesh)
                            : instance.file.empty() ? "shape:" + instance.shape
                                                    : "file:" + instance.file.string();
    if (meshes.count(key)) return *meshes.at(key);
    // The teapot is built here rather than in makeShape: it is Newell's patch data, each patch
    // with its own (u, v) as texture coordinates (engine/mesh/teapot.h).
    const bool teapot = instance.file.empty() && instance.shape == "teapot";
    Mesh mesh = gltf                     ? instance.model->meshes.at(gltf->mesh)
                : !instance.file.empty() ? loadObj(instance.file)
                : teapot                 ? makeTeapot(kTeapotSegments, true)
                                         : makeShape(instance.shape);
    const std::string name = mesh.name.empty() ? instance.shape : mesh.name;
    auto gpu = std::make_unique<GpuMesh>();
    const VkDeviceSize vbytes = mesh.vertices.size() * sizeof(Vertex);
    const VkDeviceSize ibytes = mesh.indices.size() * sizeof(uint32_t);
    gpu->vertices = Buffer(allocator, vbytes,
                           VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                           MemoryUsage::DeviceLocal, name + " vertices");
    gpu->indices = Buffer(allocator, ibytes,
                          VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                          MemoryUsage::DeviceLocal, name + " indices");
    gpu->indexCount = uint32_t(mesh.indices.size());
    gpu->bounds = computeBounds(mesh);
    gpu->hasUVs = mesh.hasUVs;
    uploader.uploadBuffer(graph, gpu->vertices, mesh.vertices.data(), vbytes, Access::VertexBuffer);
    uploader.uploadBuffer(graph, gpu->indices, mesh.indices.data(), ibytes, Access::IndexBuffer);
    if (teapot) {
        const std::vector<glm::vec4> points = teapotControlPoints();
        const VkDeviceSize bytes = points.size() * sizeof(glm::vec4);
        gpu->patches = Buffer(allocator, bytes,
                              VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                              MemoryUsage::DeviceLocal, "teapot patches");
        gpu->verticesPerPatch = (kTeapotSegments + 1) * (kTeapotSegments + 1);
        uploader.uploadBuffer(graph, gpu->patches, points.data(), bytes,
                              Access::StorageBufferReadGraphics);
    }
    return *meshes.emplace(key, std::move(gpu)).first->second;
}

} // namespace

GpuScene::GpuScene(Context& ctx, Allocator& allocator, const Scene& scene,
                   const MipChainRecorder& mips, const SatRecorder& satRecorder,
                   const std::vector<DerivedImageRecorder>& derivedRecorders)
    : scene_(scene) {
    RenderGraph graph;
    Uploader uploader(allocator);
    // Every draw binds a SAT; draws that do not filter with one get this zero placeholder.
    noSat_ = makeSatBuffers(allocator, 16, "no");
    const float zeros[4] = {0, 0, 0, 0};
    uploader.uploadBuffer(graph, noSat_->table, zeros, 16, Access::StorageBufferReadGraphics);
    uploader.uploadBuffer(graph, noSat_->mean, zeros, 16, Access::StorageBufferReadGraphics);

    std::map<std::string, ImageHandle> uploaded; // this graph's handle of each texture
    std::map<const Image*, ImageHandle> uploadedParams; // ... and of each parameter image
    for (const MeshInstance& instance : scene_.meshes) {
        const GpuMesh& gpu = uploadMesh(meshes_, allocator, uploader, graph, instance);
        const std::string name = gpu.vertices.name().substr(0, gpu.vertices.name().rfind(' '));

        const std::string& texName = isFunctionTexture(instance.material.texture)
                                         ? kFunctionTexture
                                         : instance.material.texture;
        if (!textures_.count(texName))
            uploaded[texName] = uploadSampledImage(allocator, uploader, graph, mips,
                                                   loadMaterialTexture(ctx, instance, texName),
                                                   texName, textures_[texName]);
        std::map<std::string, const Image*> images;
        for (const ParamImage& p : instance.material.params.images()) {
            const std::string key = (p.kind == MapKind::Height   ? "height:"
                                     : p.kind == MapKind::Normal ? "normal:"
                                                                 : "pattern:") +
                                    p.path.string();
            if (!paramImages_.count(key)) {
                ImageData data;
                try {
                    data = loadParamImage(ctx, instance, p);
                } catch (const InputError& e) { // one line naming the key as well as the file
                    throw InputError("'mesh." + std::to_string(&instance - scene_.meshes.data()) +
                                     ".material." + p.param + "': " + e.what());
                }
                const ImageHandle h =
                    uploadSampledImage(allocator, uploader, graph, mips, data,
                                       isModelImageName(p.path.string())
                                           ? instance.file.filename().string() + " normal map"
                                           : p.path.filename().string(),
                                       paramImages_[key]);
                uploadedParams[paramImages_.at(key).get()] = h;
            }
            images[p.param] = paramImages_.at(key).get();
        }
        // Derived images: precomputed once here, in the upload, from the images above.
        const auto height = images.find("height");
        const Image* heightImage = height != images.end() ? height->second : nullptr;
        for (const DerivedImageRecorder& derived : derivedRecorders)
            if (std::optional<DerivedImage> d = derived.plan(instance.material, heightImage)) {
                if (!derivedImages_.count(d->key)) {
                    auto image = std::make_unique<Image>(allocator, d->desc, d->name);
                    ImageHandle h =
                        derived.record(graph, instance.material,
                                       heightImage ? uploadedParams.at(heightImage) : ImageHandle{},
                                       graph.importImage(image->name(), external(*image)), d->desc);
                    graph.exportImage(h, Access::SampledFragment);
                    derivedImages_[d->key] = std::move(image);
                }
                images[d->param] = derivedImages_.at(d->key).get();
            }
        const bool wantsSat = instance.material.filter == "sat" && texName != kFunctionTexture;
        if (wantsSat && !sats_.count(texName)) {
            const Image& image = *textures_.at(texName);
            // float32 sums of 4096^2 texels keep ~1e-3 of a texel's value (docs/filtering.md).
            if (uint64_t(image.desc().width) * image.desc().height > 4096ull * 4096ull)
                throw InputError("material.filter 'sat': texture '" + texName +
                                 "' has more than 4096x4096 texels");
            const VkDeviceSize bytes = VkDeviceSize(image.desc().width) * image.desc().height * 16;
            // The forward pass reads the table through one storage-buffer binding.
            if (bytes > ctx.features().maxStorageBufferRange)
                throw InputError("material.filter 'sat': the table of texture '" + texName + "' (" +
                                 std::to_string(bytes >> 20) +
                                 " MiB) exceeds this device's storage-buffer range of " +
                                 std::to_string(ctx.features().maxStorageBufferRange >> 20) +
                                 " MiB");
            if (!satRecorder) throw Error("GpuScene: a sat material needs a SatRecorder");
            auto sat = makeSatBuffers(allocator, bytes, texName);
            // Precomputed once here, in the upload: frames only read it.
            satRecorder(graph, uploaded.at(texName), image,
                        graph.importBuffer(sat->table.name(), sat->table.handle(), bytes),
                        graph.importBuffer(sat->mean.name(), sat->mean.handle(), 16));
            sats_.emplace(texName, std::move(sat));
        }
        const MappingUniforms mapping = makeMappingUniforms(instance.material);
        auto mappingBuffer = std::make_unique<Buffer>(allocator, sizeof(MappingUniforms),
                                                      VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT |
                                                          VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                                      MemoryUsage::DeviceLocal, name + " mapping");
        uploader.uploadBuffer(graph, *mappingBuffer, &mapping, sizeof(mapping),
                              Access::UniformGraphics);
        const GpuSat* sat = wantsSat ? sats_.at(texName).get() : noSat_.get();
        draws_.push_back({&gpu, textures_.at(texName).get(), mappingBuffer.get(), sat,
                          makeDrawConstants(instance), &instance, std::move(images)});
        mappings_.push_back(std::move(mappingBuffer));
    }
    graph.run(ctx, allocator, {});
}

SceneResources GpuScene::import(RenderGraph& graph) const {
    std::map<const void*, BufferHandle> buffers;
    std::map<const Image*, ImageHandle> images;
    auto buffer = [&](const Buffer& b, Access state) {
        auto it = buffers.find(&b);
        if (it != buffers.end()) return it->second;
        return buffers[&b] =
                   graph.importBuffer(b.name(), b.handle(), b.size(), BufferState::after(state));
    };
    auto image = [&](const Image& i) {
        auto it = images.find(&i);
        if (it != images.end()) return it->second;
        return images[&i] = graph.importImage(i.name(), external(i),
                                              ImageState::after(Access::SampledFragment));
    };
    SceneResources out;
    for (const GpuDraw& d : draws_) {
        DrawResources r;
        r.vertices = buffer(d.mesh->vertices, Access::VertexBuffer);
        r.indices = buffer(d.mesh->indices, Access::IndexBuffer);
        r.mapping = buffer(*d.mapping, Access::UniformGraphics);
        r.satTable = buffer(d.sat->table, Access::StorageBufferReadGraphics);
        r.satMean = buffer(d.sat->mean, Access::StorageBufferReadGraphics);
        r.texture = image(*d.texture);
        if (d.mesh->verticesPerPatch)
            r.patches = buffer(d.mesh->patches, Access::StorageBufferReadGraphics);
        for (const auto& [param, img] : d.images)
            r.images[param] = image(*img);
        out.draws.push_back(r);
    }
    return out;
}

Bounds GpuScene::worldBounds() const {
    Bounds world;
    bool first = true;
    for (const GpuDraw& d : draws_) {
        const glm::mat4 model = d.constants.model;
        for (int corner = 0; corner < 8; ++corner) {
            const glm::vec3 c((corner & 1) ? d.mesh->bounds.max.x : d.mesh->bounds.min.x,
                              (corner & 2) ? d.mesh->bounds.max.y : d.mesh->bounds.min.y,
                              (corner & 4) ? d.mesh->bounds.max.z : d.mesh->bounds.min.z);
            const glm::vec3 p = glm::vec3(model * glm::vec4(c, 1.0f));
            world.min = first ? p : glm::min(world.min, p);
            world.max = first ? p : glm::max(world.max, p);
            first = false;
        }
    }
    return world;
}

} // namespace texel
