// libFuzzer target: the glTF loader on the bytes of a .gltf or .glb in memory (loadGltfBytes,
// what loadGltf runs on the file's contents). The model's folder does not exist, so relative
// URIs read nothing; data: URIs and a .glb's BIN chunk are the fuzzed buffers.
// Contract: InputError, or a model with at least one draw, each naming a mesh and a material
// that exist, finite node transforms, meshes of whole triangles whose indices name their
// vertices, finite attributes, unit normals, unit tangents orthogonal to them with w = +-1,
// a decoded RGBA image for every texture a material uses, and material factors in [0, 1].
#include "engine/mesh/gltf_loader.h"
#include "fuzz/fuzz_contract.h"
#include "fuzz/mesh_contract.h"

namespace texel::fuzz {
namespace {

void checkImage(const GltfModel& model, int index, const std::string& what) {
    if (index < 0) return;
    require(size_t(index) < model.images.size(), what + " names no image");
    const ImageData& image = model.images[size_t(index)];
    require(!image.empty() && image.channels == 4 && image.type == PixelType::U8 &&
                image.bytes.size() == image.byteSize(),
            what + ": image not decoded to RGBA8");
}

void checkModel(const GltfModel& model) {
    require(!model.draws.empty(), "a model without draws");
    for (const Mesh& mesh : model.meshes)
        checkMesh(mesh);
    for (const GltfDraw& d : model.draws) {
        require(d.mesh < model.meshes.size(), "a draw names no mesh");
        require(d.material < int(model.materials.size()), "a draw names no material");
        for (int k = 0; k < 16; ++k)
            requireFinite((&d.transform[0][0])[k], "a draw's transform");
        if (d.material >= 0) {
            const GltfMaterial& m = model.materials[size_t(d.material)];
            checkImage(model, m.baseColorImage, "baseColorTexture");
            checkImage(model, m.normalImage, "normalTexture");
            checkImage(model, m.occlusionImage, "occlusionTexture");
            checkImage(model, m.emissiveImage, "emissiveTexture");
            // The ranges gltfMaterial hands to forward's parameters unchecked.
            auto unit = [](float f) { return f >= 0 && f <= 1; };
            require(unit(m.alphaCutoff) && unit(m.occlusionStrength) && unit(m.metallic) &&
                        unit(m.roughness) && unit(m.baseColorFactor.a) &&
                        unit(m.emissiveFactor.r) && unit(m.emissiveFactor.g) &&
                        unit(m.emissiveFactor.b),
                    "a material factor outside [0, 1]");
        }
    }
}

} // namespace
} // namespace texel::fuzz

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace texel;
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    fuzz::inputErrorOrValid(
        [&] { fuzz::checkModel(loadGltfBytes("/nonexistent-texel-fuzz/model.gltf", bytes)); });
    return 0;
}
