#include "engine/render/gpu_scene.h"

#include "engine/io/load_image.h"
#include "engine/mesh/obj_loader.h"
#include "engine/mesh/shapes.h"
#include "engine/mesh/teapot.h"
#include "engine/render/builtin_textures.h"
#include "engine/render/upload.h"

namespace texel {
namespace {

// Function textures are evaluated per fragment; they share one placeholder image so the
// descriptor set is the same for every draw.
const std::string kFunctionTexture = "function texture placeholder";

ImageData loadMaterialTexture(const Context& ctx, const std::string& texture) {
    if (texture == kFunctionTexture) return makeBuiltinTexture("white", 1);
    // Color maps are sRGB-encoded; the GPU decodes them when sampling an _SRGB format.
    LoadOptions options;
    options.type = PixelType::U8;
    options.colorSpace = ColorSpace::SRGB;
    options.channels = 4;
    options.maxDimension = ctx.features().maxImageDimension2D;
    return loadImage(texture, options);
}

} // namespace

GpuScene::GpuScene(Context& ctx, Allocator& allocator, const Scene& scene) : scene_(scene) {
    RenderGraph graph;
    Uploader uploader(allocator);

    for (const MeshInstance& instance : scene_.meshes) {
        // The teapot is built here rather than in makeShape: it is Newell's patch data
        // tessellated without UVs, for the projection mappings (engine/mesh/teapot.h).
        Mesh mesh = !instance.file.empty() ? loadObj(instance.file)
                    : instance.shape == "teapot" ? makeTeapot(8, false)
                                                 : makeShape(instance.shape);
        const std::string name = mesh.name.empty() ? instance.shape : mesh.name;
        auto gpu = std::make_unique<GpuMesh>();
        const VkDeviceSize vbytes = mesh.vertices.size() * sizeof(Vertex);
        const VkDeviceSize ibytes = mesh.indices.size() * sizeof(uint32_t);
        gpu->vertices = Buffer(allocator, vbytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                               MemoryUsage::DeviceLocal, name + " vertices");
        gpu->indices = Buffer(allocator, ibytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                              MemoryUsage::DeviceLocal, name + " indices");
        gpu->indexCount = uint32_t(mesh.indices.size());
        uploader.uploadBuffer(graph, gpu->vertices, mesh.vertices.data(), vbytes, Access::VertexBuffer);
        uploader.uploadBuffer(graph, gpu->indices, mesh.indices.data(), ibytes, Access::IndexBuffer);

        const std::string& texName =
            isBuiltinTexture(instance.material.texture) ? kFunctionTexture : instance.material.texture;
        if (!textures_.count(texName)) {
            ImageData data = loadMaterialTexture(ctx, texName);
            ImageDesc desc;
            desc.format = vkFormatFor(data);
            desc.width = data.width;
            desc.height = data.height;
            desc.mipLevels = 0; // full chain
            desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                         VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
            auto image = std::make_unique<Image>(allocator, desc, texName);
            uploader.uploadImage(graph, *image, data);
            textures_.emplace(texName, std::move(image));
        }
        const MappingUniforms mapping = makeMappingUniforms(instance.material);
        auto mappingBuffer = std::make_unique<Buffer>(
            allocator, sizeof(MappingUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
            MemoryUsage::DeviceLocal, name + " mapping");
        uploader.uploadBuffer(graph, *mappingBuffer, &mapping, sizeof(mapping), Access::UniformGraphics);
        draws_.push_back({gpu.get(), textures_.at(texName).get(), mappingBuffer.get(), makeDrawConstants(instance),
                          &instance});
        mappings_.push_back(std::move(mappingBuffer));
        meshes_.push_back(std::move(gpu));
    }
    graph.run(ctx, allocator, {});
}

} // namespace texel
