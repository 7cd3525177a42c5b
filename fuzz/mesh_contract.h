#pragma once
// What every mesh loader's fuzz target asserts of a loaded mesh (OBJ, glTF): whole triangles
// whose indices name its vertices, finite attributes within the documented 1e9, unit normals,
// unit tangents orthogonal to them with w = +-1.
#include "engine/mesh/mesh.h"
#include "fuzz/fuzz_contract.h"

#include <glm/geometric.hpp>

#include <string>

namespace texel::fuzz {

inline bool nearlyUnit(const glm::vec3& v) {
    return std::abs(glm::length(v) - 1.0f) < 1e-3f;
}

inline void checkMesh(const Mesh& mesh) {
    require(!mesh.indices.empty() && mesh.indices.size() % 3 == 0, "not a list of triangles");
    for (uint32_t i : mesh.indices)
        require(i < mesh.vertices.size(), "index " + std::to_string(i) + " names no vertex");
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        const Vertex& v = mesh.vertices[i];
        const std::string at = "vertex " + std::to_string(i);
        for (int k = 0; k < 3; ++k) {
            requireFinite(v.position[k], at + " position");
            requireFinite(v.normal[k], at + " normal");
            requireFinite(v.tangent[k], at + " tangent");
        }
        requireFinite(v.uv.x, at + " uv");
        requireFinite(v.uv.y, at + " uv");
        require(nearlyUnit(v.normal), at + ": normal is not unit length");
        require(nearlyUnit(glm::vec3(v.tangent)), at + ": tangent is not unit length");
        require(std::abs(glm::dot(v.normal, glm::vec3(v.tangent))) < 1e-3f,
                at + ": tangent is not orthogonal to the normal");
        require(v.tangent.w == 1.0f || v.tangent.w == -1.0f, at + ": tangent.w is not +-1");
    }
}

} // namespace texel::fuzz
