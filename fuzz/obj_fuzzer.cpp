// libFuzzer target: the OBJ loader on OBJ text in memory (loadObjText, what loadObj runs on
// the file's contents).
// Contract: InputError, or a Mesh of whole triangles whose indices name its vertices, with
// finite positions within the documented 1e9, unit normals, unit tangents orthogonal to them
// with w = +-1, finite uvs (zero when the mesh has none).
#include "engine/mesh/obj_loader.h"
#include "fuzz/fuzz_contract.h"
#include "fuzz/mesh_contract.h"

namespace texel::fuzz {
namespace {

// The mesh contract, and a mesh without uvs has zero uvs.
void checkObjMesh(const Mesh& mesh) {
    checkMesh(mesh);
    for (size_t i = 0; i < mesh.vertices.size(); ++i)
        require(mesh.hasUVs || mesh.vertices[i].uv == glm::vec2(0.0f),
                "vertex " + std::to_string(i) + ": uv set on a mesh without uvs");
}

} // namespace
} // namespace texel::fuzz

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace texel;
    const std::string text(reinterpret_cast<const char*>(data), size);
    fuzz::inputErrorOrValid([&] { fuzz::checkObjMesh(loadObjText("fuzz.obj", text)); });
    return 0;
}
