#pragma once
// A Scene made ready for the GPU: meshes in device-local vertex/index buffers (one upload per
// distinct shape or file, shared by every draw of it), textures as sampled images with full mip
// chains (function textures are evaluated in the shader; "baked:" textures are generated
// images), summed-area tables of the images a `sat` material uses, and the per-draw constants
// and mapping uniforms. Uploading runs one render graph (transfer passes, compute passes for mip
// chains and the per-asset precomputation such as SATs), and the image files named by technique
// parameters (height and normal maps); afterwards every resource is in its
// sampled/vertex/storage-read state, and import() hands a frame's graph all of them at once.
#include "engine/mesh/mesh.h"
#include "engine/mesh/planar_uv.h"
#include "engine/render/color_texture_storage.h"
#include "engine/render/frame_data.h"
#include "engine/render/upload.h"
#include "engine/resources/buffer.h"
#include "engine/resources/image.h"
#include "engine/scene/scene.h"

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace texel {

struct GpuMesh {
    Buffer vertices;
    Buffer indices;
    uint32_t indexCount = 0;
    Bounds bounds;      // object space
    bool hasUVs = true; // false: an OBJ without texture coordinates (uv is zero)
    // A planar mesh's plane and affine uv map (engine/mesh/planar_uv.h), for the per-view bound
    // on its footprints' anisotropy (passes/material/footprint_anisotropy.h); nothing otherwise.
    std::optional<PlanarUv> planarUv;
    // The teapot only: its Bezier control points (teapotControlPoints(), storage buffer), and
    // how many consecutive vertices each patch has, so a shader finds a vertex's patch as
    // gl_VertexIndex / verticesPerPatch and can evaluate the exact surface there.
    Buffer patches;
    uint32_t verticesPerPatch = 0;
};

// Storage for the summed-area table of an image texture's linear values (filter = sat): float32
// RGBA per texel of (texel - mean), row-major, and the mean (vec4), as passes/sat writes them.
// Filled in the upload by the SatRecorder (the SAT of the stored sRGB bytes would average
// encoded values, so it is built from a linear RGBA32F copy of level 0; docs/filtering.md).
struct GpuSat {
    Buffer table;
    Buffer mean;
};

struct GpuDraw {
    const GpuMesh* mesh = nullptr;
    const Image* texture = nullptr;  // a 1x1 placeholder for function textures (not sampled)
    const Buffer* mapping = nullptr; // MappingUniforms, uniform buffer
    const GpuSat* sat = nullptr;     // the texture's SAT, or a 1-texel placeholder (not read)
    DrawConstants constants;
    const MeshInstance* instance = nullptr;
    // The material's Image technique parameters that name files (TechniqueParams::images()),
    // by parameter name: heights as R32_SFLOAT, normal maps as R8G8B8A8_UNORM, full mip chains;
    // and the images it derives (DerivedImageRecorder).
    std::map<std::string, const Image*> images;
};

// Records the passes filling a texture's SAT buffers from its (uploaded) level 0. The engine
// cannot depend on passes/, so passes/sat comes in from above (FrameRenderer supplies it).
using SatRecorder = std::function<void(RenderGraph&, ImageHandle texture, const Image& image,
                                       BufferHandle table, BufferHandle mean)>;

// An image a material derives on the GPU from its other inputs, once per asset in the upload
// (normal_map = "derived": a normal map from the height field, passes/normal; relief's max-mip
// quadtree, passes/parallax). The engine cannot depend on passes/, so FrameRenderer supplies the
// recorders; each may add one image per material.
struct DerivedImage {
    std::string param; // bound as GpuDraw::images[param]
    std::string key;   // materials with equal keys share one image
    std::string name;  // of the image, for debug labels
    ImageDesc desc;    // made by GpuScene with these usages, every level filled by record()
};
// The draw's mesh, for an image baked over its uv (passes/procedural/procedural_height.h: a
// solid height at the object point): its upload's key (equal keys are one upload) and buffers,
// and in record() their handles in the upload graph; and, in record(), the draw's images by
// parameter name, those an earlier recorder derived included (a solid height baked from the
// material's baked volume, kSolidVolumeImage), as handles of the upload graph.
struct DerivedMesh {
    std::string key;
    const GpuMesh* mesh = nullptr;
    BufferHandle vertices, indices; // valid in record() only
    // The draw's image `param` (imported on first use); Error if it has none. record() only.
    std::function<ImageHandle(const std::string& param)> image;
};
struct DerivedImageRecorder {
    // The image `material` derives, or nullopt; `height` is its uploaded height image or null.
    std::function<std::optional<DerivedImage>(const Material&, const Image* height,
                                              const DerivedMesh& mesh)>
        plan;
    // Records the passes filling every level of `target` (`height`: the height image's handle,
    // invalid without one); returns the final handle.
    std::function<ImageHandle(RenderGraph&, const Material&, ImageHandle height, ImageHandle target,
                              const ImageDesc&, const DerivedMesh& mesh)>
        record;
    explicit operator bool() const { return plan && record; }
};

// A draw's resources as handles of one frame's graph (GpuScene::import).
struct DrawResources {
    BufferHandle vertices, indices, mapping, satTable, satMean;
    ImageHandle texture;
    std::map<std::string, ImageHandle> images; // GpuDraw::images, by parameter name
    BufferHandle patches;                      // GpuMesh::patches; invalid for other meshes
    // The material module's sampler3D (binding 5): GpuScene's 1x1x1 placeholder until solid
    // textures exist (passes/material/surface_material.h).
    ImageHandle solid;
};
struct SceneResources {
    std::vector<DrawResources> draws; // parallel to GpuScene::draws()
};

class GpuScene {
  public:
    // Image textures get their mip chains from `mips` where it takes them (the compute box chain
    // of passes/mipgen, from FrameRenderer), otherwise from vkCmdBlitImage. Textures of `sat`
    // materials get their tables from `sat` (required when a material filters with one).
    // `colorStorage` other than Auto forces how every image colour texture is stored, now and
    // in updateMeshes (measurement and tests only: color_texture_storage.h).
    GpuScene(Context& ctx, Allocator& allocator, const Scene& scene,
             const MipChainRecorder& mips = {}, const SatRecorder& sat = {},
             const std::vector<DerivedImageRecorder>& derived = {},
             ColorTextureStorage colorStorage = ColorTextureStorage::Auto);

    const Scene& scene() const { return scene_; }

    // Live changes (FrameRenderer::apply), between frames: no frame using this scene may be in
    // flight. `next` is the whole scene after the change, already checked (checkTechniques).
    //
    // Everything but the meshes (camera, lights, output, decals, scene technique): values, the
    // next frame reads them.
    void setSceneValues(const Scene& next);
    // Each listed mesh takes `next.meshes[i]` (same shape or file: the geometry is not
    // re-uploaded). Its draw constants and mapping uniforms are rewritten in place (host
    // writes, no upload graph); textures and technique-parameter images it names that are not
    // uploaded yet are loaded, uploaded with their mip chains, SATs and derived images
    // (DerivedImageRecorder, planned again for the new material) in one graph, which runs only
    // when something was new. Every file is read and checked before any device object changes,
    // so an InputError (a file that does not decode, a SAT too large) leaves the scene as it
    // was. Images no draw names any more stay cached (switching back is free).
    void updateMeshes(const Scene& next, const std::vector<uint32_t>& meshes,
                      const MipChainRecorder& mips = {}, const SatRecorder& sat = {},
                      const std::vector<DerivedImageRecorder>& derived = {});
    // How many upload graphs updateMeshes has run (tests: a value change runs none).
    uint32_t uploadGraphsRun() const { return uploadGraphs_; }
    const std::vector<GpuDraw>& draws() const { return draws_; }
    // Imports every buffer and image the draws use into `graph`, each once, in the state the
    // upload left it in.
    SceneResources import(RenderGraph& graph) const;
    // World-space bounds of every draw (shadow maps are fitted to them).
    Bounds worldBounds() const;
    // The zero placeholder bound as the SAT of draws that do not filter with one.
    const GpuSat* noSat() const { return noSat_.get(); }
    FrameUniforms frameUniforms(float aspect) const { return makeFrameUniforms(scene_, aspect); }

  private:
    struct Upload; // one upload graph's state (gpu_scene.cpp)
    // Images decoded ahead of the graph (updateMeshes), by texture name or parameter key.
    struct Preloaded {
        std::map<std::string, ImageData> textures, params;
    };
    // Fills `draw` for `instance` (mesh index `index`), recording what is new into `up`.
    void buildDraw(Upload& up, Preloaded& preloaded, size_t index, GpuDraw& draw,
                   Buffer* mapping, const MipChainRecorder& mips, const SatRecorder& sat,
                   const std::vector<DerivedImageRecorder>& derived);
    // Decodes what `instance` names that is not uploaded yet and checks its SAT's size.
    void preload(const MeshInstance& instance, size_t index, Preloaded& out) const;
    void checkSatSize(const std::string& texture, uint32_t width, uint32_t height) const;

    Context& ctx_;
    Allocator& allocator_;
    const ColorTextureStorage colorStorage_;
    uint32_t uploadGraphs_ = 0;
    Scene scene_;
    std::map<std::string, std::unique_ptr<GpuMesh>> meshes_; // by shape name or file path
    std::vector<std::unique_ptr<Buffer>> mappings_;          // one MappingUniforms per draw
    std::map<std::string, std::unique_ptr<Image>> textures_; // by built-in name or path
    std::map<std::string, std::unique_ptr<Image>> paramImages_; // by kind and path
    std::map<std::string, std::unique_ptr<GpuSat>> sats_;    // by texture, for filter = sat
    std::unique_ptr<GpuSat> noSat_;                          // bound where no SAT is read
    std::unique_ptr<Image> solidPlaceholder_; // 1x1x1 3D, white: DrawResources::solid
    std::vector<GpuDraw> draws_;
    // By DerivedImage::key.
    std::map<std::string, std::unique_ptr<Image>> derivedImages_;
};

} // namespace texel
