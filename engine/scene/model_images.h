#pragma once
// Names for images that live inside a loaded model file rather than in an image file of their
// own (a glTF's embedded or buffer-view images, and its external ones, decoded at scene load):
// "gltf:/abs/model.glb#image=N" -- as a Material::texture or an Image technique parameter's
// value. GpuScene finds the pixels in the MeshInstance's model; an optional
// "&normal_scale=S" asks for glTF's normalTexture.scale applied to a normal map
// (n' = normalize(n.x * S, n.y * S, n.z), glTF 2.0 spec 3.9.3), baked into the uploaded map;
// an optional "&wrap=S,T" the glTF sampler's wrapS/wrapT (GL enums) for a base colour texture
// (passes/material's sampler takes them; absent: REPEAT, REPEAT), and an optional
// "&filter=nearest" or "&filter=bilinear" its filters for a normal, occlusion or emissive map.
#include <filesystem>
#include <optional>
#include <string>

namespace texel {

inline constexpr const char* kModelImagePrefix = "gltf:";

// glTF's sampler wrap modes (its GL enums).
inline constexpr int kGlRepeat = 10497, kGlMirroredRepeat = 33648, kGlClampToEdge = 33071;

struct ModelImageName {
    std::filesystem::path model; // absolute
    int image = 0;               // GltfModel::images index
    float normalScale = 1;
    int wrapS = kGlRepeat, wrapT = kGlRepeat;
    // "&filter=nearest|bilinear": the glTF sampler's filters as texel's names, for a map other
    // than the base colour (whose filter is Material::filter); absent: trilinear.
    std::string filter = "trilinear";
};

std::string modelImageName(const ModelImageName& name);
// Nullopt for any string not made by modelImageName.
std::optional<ModelImageName> parseModelImageName(const std::string& text);
inline bool isModelImageName(const std::string& text) {
    return parseModelImageName(text).has_value();
}

} // namespace texel
