#include "engine/render/gpu_scene.h"

#include "engine/core/error.h"
#include "engine/io/convert.h"
#include "engine/io/load_image.h"
#include "engine/io/load_pattern.h"
#include "engine/mesh/gltf_loader.h"
#include "engine/mesh/obj_loader.h"
#include "engine/mesh/shapes.h"
#include "engine/mesh/teapot.h"
#include "engine/render/builtin_textures.h"
#include "engine/render/instance_mesh.h"
#include "engine/render/sampled_image.h"
#include "engine/render/upload.h"
#include "engine/scene/model_images.h"
#include "engine/scene/solid_texture.h"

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

// How a material's colour texture is stored (engine/render/color_texture_storage.h): filter =
// anisotropic reads it as linear RGBA16F, every other filter as 8-bit sRGB; the function
// textures' placeholder is always the 8-bit one. `forced`: the renderer's override (Auto: none).
ColorTextureStorage storageOf(const Material& material, const std::string& texName,
                              ColorTextureStorage forced) {
    // sat builds its table from the 8-bit sRGB image (GpuScene::buildDraw looks it up by name).
    if (texName == kFunctionTexture || material.filter == "sat") return ColorTextureStorage::Srgb8;
    if (forced != ColorTextureStorage::Auto) return forced;
    return material.filter == "anisotropic" ? ColorTextureStorage::LinearF16
                                            : ColorTextureStorage::Srgb8;
}

// The key of a material's colour texture among GpuScene's uploaded images: its name, and its
// storage when that is not 8-bit sRGB (one file may be uploaded both ways).
std::string textureKeyOf(const Material& material, const std::string& texName,
                         ColorTextureStorage forced) {
    switch (storageOf(material, texName, forced)) {
    case ColorTextureStorage::LinearF16:
        return texName + " (linear RGBA16F)";
    case ColorTextureStorage::LinearF32:
        return texName + " (linear RGBA32F)";
    case ColorTextureStorage::Unorm8Raw:
        return texName + " (raw UNORM8)";
    default:
        return texName;
    }
}

ImageData loadMaterialTexture(const Context& ctx, const MeshInstance& instance,
                              const std::string& texture, ColorTextureStorage forced) {
    if (texture == kFunctionTexture) return makeBuiltinTexture("white", 1);
    ImageData image;
    if (isModelImageName(texture)) {
        image = modelImage(ctx, instance, texture, ColorSpace::SRGB);
    } else if (isBakedTexture(texture)) {
        image = makeBuiltinTexture(texture.substr(kBakedTexturePrefix.size()), kBakedTextureSize);
    } else {
        // Color maps are sRGB-encoded; the GPU decodes them when sampling an _SRGB format.
        LoadOptions options;
        options.type = PixelType::U8;
        options.colorSpace = ColorSpace::SRGB;
        options.channels = 4;
        options.maxDimension = ctx.features().maxImageDimension2D;
        image = loadImage(texture, options);
    }
    switch (storageOf(instance.material, texture, forced)) {
    case ColorTextureStorage::LinearF16:
        // Decoded here with the exact sRGB curve; half floats keep every decoded 8-bit value
        // within 2^-11 relative (the darkest, 1/255 / 12.92, is a normal half), and the mip
        // chain is then averaged in linear light without re-quantizing each level to 8 bits.
        return convert(image, PixelType::F16, ColorSpace::SRGB);
    case ColorTextureStorage::LinearF32:
        return convert(image, PixelType::F32, ColorSpace::SRGB);
    case ColorTextureStorage::Unorm8Raw:
        image.colorSpace = ColorSpace::Linear; // the bytes read as values (measurement only)
        return image;
    default:
        return image;
    }
}

// A technique parameter's image file, stored as data (engine/scene/technique_params.h).
ImageData loadParamImage(const Context& ctx, const MeshInstance& instance,
                         const ParamImage& image) {
    if (isModelImageName(image.path.string())) {
        // RGBA8 either way: a normal or occlusion map as data, an emissive map as sRGB colour.
        if (image.kind == MapKind::Height)
            throw InputError(image.path.string() +
                             ": a model's image serves as a normal, occlusion or colour map, "
                             "not a height field");
        return modelImage(ctx, instance, image.path.string(),
                          image.kind == MapKind::Pattern ? ColorSpace::SRGB : ColorSpace::Linear);
    }
    LoadOptions options;
    options.colorSpace = ColorSpace::Linear;
    options.fileIsSRGB = false;
    options.maxDimension = ctx.features().maxImageDimension2D;
    if (image.kind == MapKind::Pattern) return loadPatternImage(image.path, options.maxDimension);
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

// `key` is set to the mesh's upload key; `handles` to the buffers' handles in `graph` when
// this call uploads them (left as they are for a mesh uploaded before).
const GpuMesh& uploadMesh(std::map<std::string, std::unique_ptr<GpuMesh>>& meshes,
                          Allocator& allocator, Uploader& uploader, RenderGraph& graph,
                          const MeshInstance& instance, std::string& key,
                          std::pair<BufferHandle, BufferHandle>& handles) {
    // A glTF primitive is keyed by its model's mesh (GltfModel::meshes): the nodes that draw the
    // same primitive share one upload.
    const GltfDraw* gltf =
        instance.model ? &instance.model->draws.at(size_t(instance.modelDraw)) : nullptr;
    key = gltf ? "gltf:" + instance.file.string() + "#scene=" + std::to_string(instance.gltfScene) +
                     "#mesh=" + std::to_string(gltf->mesh)
          : instance.file.empty() ? "shape:" + instance.shape
                                  : "file:" + instance.file.string();
    if (meshes.count(key)) return *meshes.at(key);
    // The teapot is Newell's patch data, each patch with its own (u, v) as texture coordinates
    // (instanceMesh, engine/mesh/teapot.h); its control points are uploaded too.
    const bool teapot = instance.file.empty() && instance.shape == "teapot";
    Mesh mesh = instanceMesh(instance);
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
    gpu->planarUv = planarUvOf(mesh);
    handles.first = uploader.uploadBuffer(graph, gpu->vertices, mesh.vertices.data(), vbytes,
                                          Access::VertexBuffer);
    handles.second = uploader.uploadBuffer(graph, gpu->indices, mesh.indices.data(), ibytes,
                                           Access::IndexBuffer);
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

std::string paramImageKey(const ParamImage& p) {
    return (p.kind == MapKind::Height   ? "height:"
            : p.kind == MapKind::Normal ? "normal:"
                                        : "pattern:") +
           p.path.string();
}

const std::string& textureNameOf(const Material& material) {
    return isFunctionTexture(material.texture) || isSolidTexture(material.texture)
               ? kFunctionTexture
               : material.texture;
}

// A parameter image's load error as one line naming the key as well as the file.
ImageData loadParamImageFor(const Context& ctx, const MeshInstance& instance, const ParamImage& p,
                            size_t mesh) {
    try {
        return loadParamImage(ctx, instance, p);
    } catch (const InputError& e) {
        throw InputError("'mesh." + std::to_string(mesh) + ".material." + p.param + "': " +
                         e.what());
    }
}

} // namespace

struct GpuScene::Upload {
    explicit Upload(Allocator& allocator) : uploader(allocator) {}
    RenderGraph graph;
    Uploader uploader;
    bool recorded = false;                          // anything to run
    std::map<std::string, ImageHandle> textures;    // this graph's handle of each texture
    std::map<const Image*, ImageHandle> params;     // ... and of each parameter image
    // ... and of each mesh's vertex and index buffers (for images baked over a mesh's uv)
    std::map<const GpuMesh*, std::pair<BufferHandle, BufferHandle>> meshes;
};

GpuScene::GpuScene(Context& ctx, Allocator& allocator, const Scene& scene,
                   const MipChainRecorder& mips, const SatRecorder& satRecorder,
                   const std::vector<DerivedImageRecorder>& derivedRecorders,
                   ColorTextureStorage colorStorage)
    : ctx_(ctx), allocator_(allocator), colorStorage_(colorStorage), scene_(scene) {
    Upload up(allocator);
    // Every draw binds a SAT; draws that do not filter with one get this zero placeholder.
    noSat_ = makeSatBuffers(allocator, 16, "no");
    const float zeros[4] = {0, 0, 0, 0};
    up.uploader.uploadBuffer(up.graph, noSat_->table, zeros, 16, Access::StorageBufferReadGraphics);
    up.uploader.uploadBuffer(up.graph, noSat_->mean, zeros, 16, Access::StorageBufferReadGraphics);
    // The material module's 3D texture binding holds this until solid textures exist.
    {
        ImageDesc desc;
        desc.kind = ImageKind::Image3D;
        desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
        solidPlaceholder_ = std::make_unique<Image>(allocator, desc, "solid texture placeholder");
        up.uploader.uploadImage(up.graph, *solidPlaceholder_, makeBuiltinTexture("white", 1));
    }

    Preloaded none; // the constructor decodes each file as it comes to it
    draws_.resize(scene_.meshes.size());
    for (size_t i = 0; i < scene_.meshes.size(); ++i)
        buildDraw(up, none, i, draws_[i], nullptr, mips, satRecorder, derivedRecorders);
    up.graph.run(ctx, allocator, {});
}

void GpuScene::checkSatSize(const std::string& texName, uint32_t width, uint32_t height) const {
    // float32 sums of 4096^2 texels keep ~1e-3 of a texel's value (docs/filtering.md).
    if (uint64_t(width) * height > 4096ull * 4096ull)
        throw InputError("material.filter 'sat': texture '" + texName +
                         "' has more than 4096x4096 texels");
    const VkDeviceSize bytes = VkDeviceSize(width) * height * 16;
    // The forward pass reads the table through one storage-buffer binding.
    if (bytes > ctx_.features().maxStorageBufferRange)
        throw InputError("material.filter 'sat': the table of texture '" + texName + "' (" +
                         std::to_string(bytes >> 20) +
                         " MiB) exceeds this device's storage-buffer range of " +
                         std::to_string(ctx_.features().maxStorageBufferRange >> 20) + " MiB");
}

void GpuScene::preload(const MeshInstance& instance, size_t index, Preloaded& out) const {
    const std::string& texName = textureNameOf(instance.material);
    const std::string texKey = textureKeyOf(instance.material, texName, colorStorage_);
    if (!textures_.count(texKey) && !out.textures.count(texKey))
        out.textures[texKey] = loadMaterialTexture(ctx_, instance, texName, colorStorage_);
    for (const ParamImage& p : instance.material.params.images()) {
        const std::string key = paramImageKey(p);
        if (!paramImages_.count(key) && !out.params.count(key))
            out.params[key] = loadParamImageFor(ctx_, instance, p, index);
    }
    if (instance.material.filter == "sat" && texName != kFunctionTexture && !sats_.count(texName)) {
        if (textures_.count(texName))
            checkSatSize(texName, textures_.at(texName)->desc().width,
                         textures_.at(texName)->desc().height);
        else
            checkSatSize(texName, out.textures.at(texName).width, out.textures.at(texName).height);
    }
}

void GpuScene::buildDraw(Upload& up, Preloaded& preloaded, size_t index, GpuDraw& draw,
                         Buffer* mapping, const MipChainRecorder& mips,
                         const SatRecorder& satRecorder,
                         const std::vector<DerivedImageRecorder>& derivedRecorders) {
    const MeshInstance& instance = scene_.meshes[index];
    RenderGraph& graph = up.graph;
    std::string meshKey;
    std::pair<BufferHandle, BufferHandle> meshHandles;
    const GpuMesh& gpu =
        uploadMesh(meshes_, allocator_, up.uploader, graph, instance, meshKey, meshHandles);
    if (meshHandles.first.valid()) up.meshes[&gpu] = meshHandles;
    const std::string name = gpu.vertices.name().substr(0, gpu.vertices.name().rfind(' '));

    const std::string& texName = textureNameOf(instance.material);
    // A sat material's texture is 8-bit sRGB (storageOf), so its key is texName below.
    const std::string texKey = textureKeyOf(instance.material, texName, colorStorage_);
    if (!textures_.count(texKey)) {
        auto it = preloaded.textures.find(texKey);
        const ImageData data = it != preloaded.textures.end()
                                   ? std::move(it->second)
                                   : loadMaterialTexture(ctx_, instance, texName, colorStorage_);
        up.textures[texKey] = uploadSampledImage(allocator_, up.uploader, graph, mips, data, texKey,
                                                 textures_[texKey]);
        up.recorded = true;
    }
    std::map<std::string, const Image*> images;
    for (const ParamImage& p : instance.material.params.images()) {
        const std::string key = paramImageKey(p);
        if (!paramImages_.count(key)) {
            auto it = preloaded.params.find(key);
            const ImageData data = it != preloaded.params.end()
                                       ? std::move(it->second)
                                       : loadParamImageFor(ctx_, instance, p, index);
            const ImageHandle h =
                uploadSampledImage(allocator_, up.uploader, graph, mips, data,
                                   isModelImageName(p.path.string())
                                       ? instance.file.filename().string() + " " + p.param
                                       : p.path.filename().string(),
                                   paramImages_[key]);
            up.params[paramImages_.at(key).get()] = h;
            up.recorded = true;
        }
        images[p.param] = paramImages_.at(key).get();
    }
    // Derived images: precomputed once here, in the upload, from the images above.
    const auto height = images.find("height");
    const Image* heightImage = height != images.end() ? height->second : nullptr;
    // A DerivedImage whose param is "height" (a procedural height baked at upload by the first
    // recorder, passes/procedural/procedural_height.h) is the height image of the recorders
    // after it: they derive from it.
    // An image's handle in this graph: its upload's, or it is imported as an earlier graph left
    // it.
    auto handleOf = [&](const Image* image) {
        auto it = up.params.find(image);
        return it != up.params.end()
                   ? it->second
                   : up.params[image] =
                         graph.importImage(image->name(), external(*image),
                                           ImageState::after(Access::SampledFragment));
    };
    DerivedMesh derivedMesh{meshKey, &gpu, {}, {}, {}};
    derivedMesh.image = [&](const std::string& param) {
        auto it = images.find(param);
        if (it == images.end())
            throw Error("GpuScene: a derived image reads the draw's '" + param +
                        "' image, which no recorder before it made");
        return handleOf(it->second);
    };
    std::string heightKey; // a derived height's key: what the images derived from it depend on
    for (const DerivedImageRecorder& derived : derivedRecorders)
        if (std::optional<DerivedImage> d =
                derived.plan(instance.material, heightImage, derivedMesh)) {
            // An image derived from a derived height (the normal map or the quadtree of a
            // height baked over the mesh's uv) depends on all that height depends on.
            if (!heightKey.empty() && d->param != "height") d->key += " [" + heightKey + "]";
            if (!derivedImages_.count(d->key)) {
                // The mesh's buffers, uploaded by an earlier graph, are imported as they were left.
                if (!up.meshes.count(&gpu))
                    up.meshes[&gpu] = {graph.importBuffer(gpu.vertices.name(),
                                                          gpu.vertices.handle(),
                                                          gpu.vertices.size(),
                                                          BufferState::after(Access::VertexBuffer)),
                                       graph.importBuffer(gpu.indices.name(), gpu.indices.handle(),
                                                          gpu.indices.size(),
                                                          BufferState::after(Access::IndexBuffer))};
                derivedMesh.vertices = up.meshes.at(&gpu).first;
                derivedMesh.indices = up.meshes.at(&gpu).second;
                const ImageHandle heightHandle =
                    heightImage ? handleOf(heightImage) : ImageHandle{};
                auto image = std::make_unique<Image>(allocator_, d->desc, d->name);
                ImageHandle h = derived.record(graph, instance.material, heightHandle,
                                               graph.importImage(image->name(), external(*image)),
                                               d->desc, derivedMesh);
                graph.exportImage(h, Access::SampledFragment);
                up.params[image.get()] = h; // the recorders after this one may read it
                derivedImages_[d->key] = std::move(image);
                up.recorded = true;
            }
            images[d->param] = derivedImages_.at(d->key).get();
            if (d->param == "height") heightImage = images[d->param], heightKey = d->key;
        }
    const bool wantsSat = instance.material.filter == "sat" && texName != kFunctionTexture;
    if (wantsSat && !sats_.count(texName)) {
        const Image& image = *textures_.at(texName);
        checkSatSize(texName, image.desc().width, image.desc().height);
        const VkDeviceSize bytes = VkDeviceSize(image.desc().width) * image.desc().height * 16;
        if (!satRecorder) throw Error("GpuScene: a sat material needs a SatRecorder");
        auto sat = makeSatBuffers(allocator_, bytes, texName);
        ImageHandle texture;
        auto it = up.textures.find(texName);
        texture = it != up.textures.end()
                      ? it->second
                      : up.textures[texName] =
                            graph.importImage(image.name(), external(image),
                                              ImageState::after(Access::SampledFragment));
        // Precomputed once here, in the upload: frames only read it.
        satRecorder(graph, texture, image,
                    graph.importBuffer(sat->table.name(), sat->table.handle(), bytes),
                    graph.importBuffer(sat->mean.name(), sat->mean.handle(), 16));
        sats_.emplace(texName, std::move(sat));
        up.recorded = true;
    }
    // Host-visible, so a live change of a mapping value is a write, not an upload graph.
    const MappingUniforms uniforms = makeMappingUniforms(instance.material);
    if (!mapping) {
        auto buffer = std::make_unique<Buffer>(allocator_, sizeof(MappingUniforms),
                                               VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                               MemoryUsage::Upload, name + " mapping");
        mapping = buffer.get();
        mappings_.push_back(std::move(buffer));
    }
    mapping->write(&uniforms, sizeof(uniforms));
    const GpuSat* sat = wantsSat ? sats_.at(texName).get() : noSat_.get();
    const Image* texture = textures_.at(texKey).get();
    draw = {&gpu, texture, mapping, sat, makeDrawConstants(instance), &instance, std::move(images)};
}

void GpuScene::setSceneValues(const Scene& next) {
    std::vector<MeshInstance> meshes = std::move(scene_.meshes);
    scene_ = next;
    scene_.meshes = std::move(meshes); // the draws point at these; updateMeshes changes them
}

void GpuScene::updateMeshes(const Scene& next, const std::vector<uint32_t>& changed,
                            const MipChainRecorder& mips, const SatRecorder& sat,
                            const std::vector<DerivedImageRecorder>& derived) {
    for (uint32_t i : changed) {
        const MeshInstance &now = scene_.meshes.at(i), &then = next.meshes.at(i);
        if (now.shape != then.shape || now.file != then.file)
            throw Error("GpuScene::updateMeshes: mesh " + std::to_string(i) +
                        " changes its geometry (a new GpuScene's job)");
    }
    // Every file is decoded (and may fail) before anything changes.
    Preloaded preloaded;
    for (uint32_t i : changed)
        preload(next.meshes[i], i, preloaded);
    Upload up(allocator_);
    for (uint32_t i : changed) {
        scene_.meshes[i] = next.meshes[i]; // in place: draws_[i].instance stays valid
        Buffer* mapping = const_cast<Buffer*>(draws_[i].mapping);
        buildDraw(up, preloaded, i, draws_[i], mapping, mips, sat, derived);
    }
    if (up.recorded) {
        up.graph.run(ctx_, allocator_, {});
        ++uploadGraphs_;
    }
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
    const ImageHandle solid = image(*solidPlaceholder_);
    for (const GpuDraw& d : draws_) {
        DrawResources r;
        r.solid = solid;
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
        // A baked solid texture (passes/procedural/solid_volume.h) is the module's sampler3D.
        if (auto it = r.images.find(kSolidVolumeImage); it != r.images.end()) r.solid = it->second;
        // texture = "spectral" (passes/procedural/spectral_field.h) is the base texture.
        if (auto it = r.images.find(kSpectralFieldImage); it != r.images.end())
            r.texture = it->second;
        // So is a sweep's profile image (engine/scene/solid_texture.h).
        if (auto it = r.images.find(kSweepProfileImage); it != r.images.end())
            r.texture = it->second;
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
