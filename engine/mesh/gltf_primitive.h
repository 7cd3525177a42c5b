#pragma once
// One glTF mesh primitive as a texel Mesh (triangle list): modes converted, attributes read
// through gltf_accessors.h, missing normals and tangents generated. Internal to engine/mesh's
// glTF loader (gltf_loader.h states the conventions).
#include "engine/mesh/mesh.h"

#include <tiny_gltf.h>

#include <glm/glm.hpp>

#include <string>

namespace texel::gltf {

// The texture coordinate a primitive's Mesh::uv holds: TEXCOORD_<set>, mapped through the
// KHR_texture_transform of the texture that chose it (uvChoiceOf), uv' = transform * (uv, 1).
struct UvChoice {
    int set = 0;
    glm::mat3 transform{1.0f}; // affine: the third row is (0, 0, 1)
    bool operator==(const UvChoice&) const = default;
};

// The uv of a texture reference: its texCoord, or its KHR_texture_transform's texCoord, and
// that extension's transform (identity without it). InputError "FILE: WHAT: ..." for a
// transform whose offset, rotation or scale is not finite numbers of the right count.
UvChoice uvChoiceOf(const tinygltf::TextureInfo& info, const std::string& file,
                    const std::string& what);
UvChoice uvChoiceOf(const tinygltf::NormalTextureInfo& info, const std::string& file,
                    const std::string& what);
UvChoice uvChoiceOf(const tinygltf::OcclusionTextureInfo& info, const std::string& file,
                    const std::string& what);

// KHR_texture_transform's matrix T(offset) * R(rotation) * S(scale) with the rotation as the
// extension's prose and sample model have it (counter-clockwise in glTF's v-down uv space:
// u' = cos r u + sin r v, v' = -sin r u + cos r v; the transpose of the README's GLSL listing,
// which is wrong in v-down space: KhronosGroup/glTF issue 1563).
glm::mat3 textureTransformMatrix(glm::vec2 offset, float rotation, glm::vec2 scale);

struct PrimitiveNotes {
    bool flatNormals = false;       // NORMAL was absent
    bool generatedTangents = false; // TANGENT was absent and the primitive has uvs
};

// InputError "FILE: WHAT: ..." for points/lines, a bad or missing accessor, attributes of
// different lengths, an index out of range, no triangles, a uv set `uv` names that is absent.
// The uv is `uv`'s set through its transform (tangents are generated from that uv).
Mesh buildPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& prim,
                    const std::string& file, const std::string& what, PrimitiveNotes& notes,
                    const UvChoice& uv = {});

// The triangle list of `mode`'s primitive over `order` (indices, or 0..n-1), glTF 2.0 spec
// 3.7.2.1: strips alternate their winding so every triangle keeps the first one's; fans share
// their first vertex. Empty for a mode that is not triangles, strip or fan.
std::vector<uint32_t> triangleList(int mode, const std::vector<uint32_t>& order);

} // namespace texel::gltf
