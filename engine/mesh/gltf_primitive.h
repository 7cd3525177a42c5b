#pragma once
// One glTF mesh primitive as a texel Mesh (triangle list): modes converted, attributes read
// through gltf_accessors.h, missing normals and tangents generated. Internal to engine/mesh's
// glTF loader (gltf_loader.h states the conventions).
#include "engine/mesh/mesh.h"

#include <tiny_gltf.h>

#include <string>

namespace texel::gltf {

struct PrimitiveNotes {
    bool flatNormals = false;       // NORMAL was absent
    bool generatedTangents = false; // TANGENT was absent and the primitive has uvs
};

// InputError "FILE: WHAT: ..." for points/lines, a bad or missing accessor, attributes of
// different lengths, an index out of range, no triangles.
Mesh buildPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& prim,
                    const std::string& file, const std::string& what, PrimitiveNotes& notes);

// The triangle list of `mode`'s primitive over `order` (indices, or 0..n-1), glTF 2.0 spec
// 3.7.2.1: strips alternate their winding so every triangle keeps the first one's; fans share
// their first vertex. Empty for a mode that is not triangles, strip or fan.
std::vector<uint32_t> triangleList(int mode, const std::vector<uint32_t>& order);

} // namespace texel::gltf
