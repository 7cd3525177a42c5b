#pragma once
// glTF 2.0 models (.gltf with its files, .gltf with data: URIs, .glb) through Debian's tinygltf,
// into what texel draws: one Mesh per (glTF mesh, primitive) and one draw per node that uses it,
// with the node hierarchy's transform, the primitive's material and the material's images.
//  - The scene drawn: the file's default scene, else the given one; a file with no scene, a
//    scene with nothing to draw and a node cycle are InputErrors.
//  - Primitives: triangles, strips and fans (converted to triangle lists, glTF 2.0 spec 3.7.2.1);
//    points and lines are refused. Indexed (u8/u16/u32) and non-indexed.
//  - Attributes: POSITION; NORMAL (absent: flat normals, as the spec asks); TEXCOORD_n (float or
//    normalized u8/u16), n the texCoord of the material's base colour texture (else of its
//    normal texture, else 0), mapped through that texture's KHR_texture_transform at load
//    (Mesh::uv is the transformed uv: an affine map commutes with interpolation); TANGENT
//    (absent: MikkTSpace tangents, computeMikkTSpaceTangents in tangents.h, which may split
//    vertices). glTF's uv already has v = 0 at the image's top row, as texel's.
//  - Tangent sign: glTF's bitangent w * cross(N, T) points up the image (the normal map's +Y,
//    towards -v); texel's points along +v (engine/mesh/mesh.h), so w is negated.
//  - Images: decoded through OpenImageIO (gltf_images.h), never by tinygltf's own decoder;
//    only those a material's base colour, normal, occlusion or emissive texture uses are
//    decoded.
// Every problem is one InputError line "FILE: what is wrong" (naming the accessor, primitive,
// node or image).
#include "engine/core/image_data.h"
#include "engine/mesh/mesh.h"

#include <glm/glm.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace texel {

// Input limits of glTF files (README "Input limits"): the .gltf/.glb file and each .bin or
// image it names.
inline constexpr uintmax_t kMaxGltfFileBytes = 1u << 30;

// A glTF sampler's filters as texel's filter names (nearest / bilinear / trilinear) and its wrap
// modes (GL enums: REPEAT, MIRRORED_REPEAT, CLAMP_TO_EDGE; another value is an InputError),
// which the base colour texture's sampler takes (engine/scene/model_images.h).
struct GltfSampler {
    std::string filter = "trilinear";
    int wrapS = 10497, wrapT = 10497; // GL enums; 10497 = REPEAT
};

struct GltfMaterial {
    std::string name;
    glm::vec4 baseColorFactor{1.0f};
    int baseColorImage = -1; // GltfModel::images index, -1 = none
    int baseColorTexCoord = 0;
    GltfSampler baseColorSampler;
    int normalImage = -1;
    int normalTexCoord = 0;
    // The normal texture reads the primitives' Mesh::uv (the base colour's set and transform,
    // or its own when there is no base colour texture); false: it is not drawn (a note).
    bool normalOnMeshUv = true;
    float normalScale = 1;
    GltfSampler normalSampler;
    // occlusionTexture (its red channel, linear) with its strength, and emissiveTexture (sRGB)
    // times emissiveFactor; like the normal texture, drawn only on the primitives' Mesh::uv.
    int occlusionImage = -1;
    float occlusionStrength = 1;
    GltfSampler occlusionSampler;
    glm::vec3 emissiveFactor{0.0f};
    int emissiveImage = -1;
    GltfSampler emissiveSampler;
    // pbrMetallicRoughness's factors (glTF's defaults 1, 1); the texture is not read.
    float metallic = 1, roughness = 1;
    enum class Alpha { Opaque, Mask, Blend } alphaMode = Alpha::Opaque;
    float alphaCutoff = 0.5f;
    bool doubleSided = false;
};

// One primitive drawn by one node.
struct GltfDraw {
    uint32_t mesh = 0;   // GltfModel::meshes index
    int material = -1;   // GltfModel::materials index, -1 = the glTF default material
    glm::mat4 transform; // the node's world transform (the hierarchy's composed)
    std::string name;    // "node NAME, mesh NAME primitive P" for messages
};

// One of the file's cameras (its `cameras` array), as placed by the first node of the drawn
// scene that uses it (depth first); a camera looks down its node's -Z with +Y up.
struct GltfCamera {
    bool placed = false;          // false: no node of the drawn scene uses it
    bool perspective = true;      // false: orthographic
    glm::mat4 transform{1.0f};    // the node's world transform
    float yfov = 0.8f;            // radians
    float znear = 0.1f, zfar = 0; // zfar 0: infinite
};

struct GltfModel {
    std::filesystem::path path;
    std::vector<Mesh> meshes; // one per (glTF mesh, primitive) the scene draws
    std::vector<GltfDraw> draws;
    std::vector<GltfMaterial> materials;
    std::vector<GltfCamera> cameras; // parallel to the file's `cameras`
    // Decoded images (RGBA, 8 bits, the file's encoding, labelled sRGB); empty for images no
    // drawn material uses.
    std::vector<ImageData> images;
    // One line each: what was generated or ignored ("NORMAL absent ...", "skins ignored").
    std::vector<std::string> notes;
};

// True for a path ending .gltf or .glb (any case).
bool isGltfFile(const std::filesystem::path& path);

// Loads `scene` (-1: the file's default scene, or scene 0 when it names none).
GltfModel loadGltf(const std::filesystem::path& path, int scene = -1);

// The same from the bytes of a .gltf or .glb already in memory (loadGltf reads the file and calls
// it); `path` names it in messages and locates the files it refers to.
GltfModel loadGltfBytes(const std::filesystem::path& path, const std::string& bytes,
                        int scene = -1);

// World-space bounds of every draw of `model` under `transform`.
Bounds gltfBounds(const GltfModel& model, const glm::mat4& transform = glm::mat4(1.0f));

} // namespace texel
