#include "engine/mesh/obj_loader.h"

#include "engine/core/error.h"
#include "engine/mesh/tangents.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <system_error>
#include <tuple>

namespace texel {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const fs::path& path, const std::string& problem) {
    std::string p = problem;
    std::replace(p.begin(), p.end(), '\n', ' ');
    while (!p.empty() && p.back() == ' ')
        p.pop_back();
    throw InputError(path.string() + ": " + p);
}

} // namespace

Mesh loadObj(const fs::path& path) {
    std::error_code ec;
    if (!fs::exists(path, ec)) fail(path, "no such file");
    if (fs::is_directory(path, ec)) fail(path, "is a directory, not an OBJ file");

    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    config.mtl_search_path = path.parent_path().string();
    tinyobj::ObjReader reader;
    if (!reader.ParseFromFile(path.string(), config))
        fail(path, "cannot parse OBJ: " +
                       (reader.Error().empty() ? std::string("unknown error") : reader.Error()));

    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    size_t positionCount = attrib.vertices.size() / 3;
    size_t normalCount = attrib.normals.size() / 3;
    size_t uvCount = attrib.texcoords.size() / 2;

    Mesh mesh;
    mesh.name = path.stem().string();
    mesh.hasUVs = true;
    std::vector<bool> needsNormal; // per vertex: the file gave no usable normal
    std::map<std::tuple<int, int, int>, uint32_t> shared;

    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        const tinyobj::mesh_t& m = shape.mesh;
        size_t offset = 0;
        for (size_t f = 0; f < m.num_face_vertices.size(); ++f) {
            size_t n = m.num_face_vertices[f];
            if (n != 3) { // lines/points or polygons tinyobj could not triangulate
                offset += n;
                continue;
            }
            for (size_t k = 0; k < 3; ++k) {
                const tinyobj::index_t& idx = m.indices[offset + k];
                if (idx.vertex_index < 0 || static_cast<size_t>(idx.vertex_index) >= positionCount)
                    fail(path, "face " + std::to_string(f + 1) + " of '" + shape.name +
                                   "' refers to a missing vertex (corrupt file)");
                if (idx.normal_index >= 0 && static_cast<size_t>(idx.normal_index) >= normalCount)
                    fail(path, "face " + std::to_string(f + 1) +
                                   " refers to a missing normal (corrupt file)");
                if (idx.texcoord_index >= 0 && static_cast<size_t>(idx.texcoord_index) >= uvCount)
                    fail(path, "face " + std::to_string(f + 1) +
                                   " refers to a missing texture coordinate (corrupt file)");
                if (idx.texcoord_index < 0) mesh.hasUVs = false;
                auto key = std::make_tuple(idx.vertex_index, idx.normal_index, idx.texcoord_index);
                auto [it, added] =
                    shared.try_emplace(key, static_cast<uint32_t>(mesh.vertices.size()));
                if (added) {
                    Vertex v;
                    bool missing = true;
                    size_t p = static_cast<size_t>(idx.vertex_index) * 3;
                    v.position = {attrib.vertices[p], attrib.vertices[p + 1],
                                  attrib.vertices[p + 2]};
                    if (idx.normal_index >= 0) {
                        size_t q = static_cast<size_t>(idx.normal_index) * 3;
                        glm::vec3 nv(attrib.normals[q], attrib.normals[q + 1],
                                     attrib.normals[q + 2]);
                        float len = glm::length(nv);
                        if (len > 0.0f && std::isfinite(len)) {
                            v.normal = nv / len;
                            missing = false;
                        }
                    }
                    if (idx.texcoord_index >= 0) {
                        size_t t = static_cast<size_t>(idx.texcoord_index) * 2;
                        v.uv = {attrib.texcoords[t],
                                1.0f - static_cast<float>(attrib.texcoords[t + 1])};
                    }
                    mesh.vertices.push_back(v);
                    needsNormal.push_back(missing);
                }
                mesh.indices.push_back(it->second);
            }
            offset += 3;
        }
    }
    if (mesh.indices.empty()) fail(path, "contains no triangles");
    for (const Vertex& v : mesh.vertices)
        if (!std::isfinite(v.position.x) || !std::isfinite(v.position.y) ||
            !std::isfinite(v.position.z))
            fail(path, "has a non-finite vertex position (corrupt file)");

    if (std::find(needsNormal.begin(), needsNormal.end(), true) != needsNormal.end()) {
        // Only vertices without a usable file normal take the generated one.
        Mesh generated = mesh;
        computeSmoothNormals(generated);
        for (size_t i = 0; i < mesh.vertices.size(); ++i)
            if (needsNormal[i]) mesh.vertices[i].normal = generated.vertices[i].normal;
    }
    if (!mesh.hasUVs)
        for (Vertex& v : mesh.vertices)
            v.uv = glm::vec2(0.0f);
    computeTangents(mesh);
    return mesh;
}

} // namespace texel
