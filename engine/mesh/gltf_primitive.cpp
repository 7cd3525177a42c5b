#include "engine/mesh/gltf_primitive.h"

#include "engine/core/error.h"
#include "engine/mesh/gltf_accessors.h"
#include "engine/mesh/tangents.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <numeric>

namespace texel::gltf {
namespace {

const char* modeName(int mode) {
    switch (mode) {
    case TINYGLTF_MODE_POINTS:
        return "points";
    case TINYGLTF_MODE_LINE:
        return "lines";
    case TINYGLTF_MODE_LINE_LOOP:
        return "a line loop";
    case TINYGLTF_MODE_LINE_STRIP:
        return "a line strip";
    default:
        return "an unknown mode";
    }
}

int attribute(const tinygltf::Primitive& prim, const char* name) {
    auto it = prim.attributes.find(name);
    return it == prim.attributes.end() ? -1 : it->second;
}

// Flat shading: every triangle gets its own three vertices with the face normal (glTF 2.0 spec
// 3.7.2.1: "client implementations MUST calculate flat normals" when NORMAL is absent).
void makeFlat(Mesh& mesh) {
    std::vector<Vertex> vertices;
    vertices.reserve(mesh.indices.size());
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        Vertex v[3] = {mesh.vertices[mesh.indices[t]], mesh.vertices[mesh.indices[t + 1]],
                       mesh.vertices[mesh.indices[t + 2]]};
        const glm::vec3 n =
            glm::cross(v[1].position - v[0].position, v[2].position - v[0].position);
        const float len = glm::length(n);
        for (Vertex& x : v) {
            x.normal = len > 0 ? n / len : glm::vec3(0, 1, 0);
            vertices.push_back(x);
        }
    }
    mesh.vertices = std::move(vertices);
    std::iota(mesh.indices.begin(), mesh.indices.end(), 0u);
}

template <class Info>
UvChoice uvChoiceFrom(const Info& info, const std::string& file, const std::string& what) {
    UvChoice c;
    c.set = info.texCoord;
    auto it = info.extensions.find("KHR_texture_transform");
    if (it == info.extensions.end()) return c;
    const tinygltf::Value& e = it->second;
    auto fail = [&](const std::string& why) {
        throw InputError(file + ": " + what + ": KHR_texture_transform " + why);
    };
    auto number = [&](const tinygltf::Value& v, const char* key) {
        if (!v.IsNumber() || !std::isfinite(v.GetNumberAsDouble()))
            fail(std::string(key) + " must be finite numbers");
        return float(v.GetNumberAsDouble());
    };
    auto vec2 = [&](const char* key, glm::vec2 fallback) {
        if (!e.Has(key)) return fallback;
        const tinygltf::Value& v = e.Get(key);
        if (!v.IsArray() || v.ArrayLen() != 2) fail(std::string(key) + " must be 2 numbers");
        return glm::vec2(number(v.Get(0), key), number(v.Get(1), key));
    };
    const glm::vec2 offset = vec2("offset", glm::vec2(0.0f)), scale = vec2("scale", glm::vec2(1));
    const float rotation = e.Has("rotation") ? number(e.Get("rotation"), "rotation") : 0.0f;
    if (e.Has("texCoord")) {
        const tinygltf::Value& t = e.Get("texCoord");
        if (!t.IsInt() || t.GetNumberAsInt() < 0) fail("texCoord must be an integer >= 0");
        c.set = t.GetNumberAsInt();
    }
    c.transform = textureTransformMatrix(offset, rotation, scale);
    return c;
}

} // namespace

glm::mat3 textureTransformMatrix(glm::vec2 offset, float rotation, glm::vec2 scale) {
    const float c = std::cos(rotation), s = std::sin(rotation);
    // Columns (glm is column-major): R = [c s; -s c] as rows, times diag(scale), then offset.
    return glm::mat3(glm::vec3(c * scale.x, -s * scale.x, 0),
                     glm::vec3(s * scale.y, c * scale.y, 0), glm::vec3(offset, 1));
}

UvChoice uvChoiceOf(const tinygltf::TextureInfo& info, const std::string& file,
                    const std::string& what) {
    return uvChoiceFrom(info, file, what);
}
UvChoice uvChoiceOf(const tinygltf::NormalTextureInfo& info, const std::string& file,
                    const std::string& what) {
    return uvChoiceFrom(info, file, what);
}
UvChoice uvChoiceOf(const tinygltf::OcclusionTextureInfo& info, const std::string& file,
                    const std::string& what) {
    return uvChoiceFrom(info, file, what);
}

std::vector<uint32_t> triangleList(int mode, const std::vector<uint32_t>& order) {
    std::vector<uint32_t> out;
    const size_t n = order.size();
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        out.assign(order.begin(), order.begin() + ptrdiff_t(n - n % 3));
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        for (size_t i = 0; i + 2 < n; ++i) { // {v_i, v_i+(1+i%2), v_i+(2-i%2)}
            out.push_back(order[i]);
            out.push_back(order[i + 1 + i % 2]);
            out.push_back(order[i + 2 - i % 2]);
        }
    } else if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
        for (size_t i = 0; i + 2 < n; ++i) { // {v_i+1, v_i+2, v_0}
            out.push_back(order[i + 1]);
            out.push_back(order[i + 2]);
            out.push_back(order[0]);
        }
    }
    return out;
}

Mesh buildPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& prim,
                    const std::string& file, const std::string& what, PrimitiveNotes& notes,
                    const UvChoice& uvChoice) {
    auto fail = [&](const std::string& why) { throw InputError(file + ": " + what + ": " + why); };
    const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
        mode != TINYGLTF_MODE_TRIANGLE_FAN)
        fail(std::string("draws ") + modeName(mode) +
             "; texel draws only triangles, triangle strips and fans");
    const int posIndex = attribute(prim, "POSITION");
    if (posIndex < 0) fail("has no POSITION attribute");
    const std::vector<float> pos = readFloats(model, posIndex, 3, file, what + " POSITION");
    const size_t count = pos.size() / 3;
    // Every attribute has one element per vertex (spec 3.7.2.1).
    auto perVertex = [&](const char* name, int components) {
        const int index = attribute(prim, name);
        if (index < 0) return std::vector<float>{};
        std::vector<float> v = readFloats(model, index, components, file, what + " " + name);
        if (v.size() / size_t(components) != count)
            fail(std::string(name) + " has " + std::to_string(v.size() / size_t(components)) +
                 " elements, POSITION " + std::to_string(count));
        return v;
    };
    const std::vector<float> normals = perVertex("NORMAL", 3);
    const std::string uvName = "TEXCOORD_" + std::to_string(uvChoice.set);
    if (uvChoice.set != 0 && attribute(prim, uvName.c_str()) < 0)
        fail("its material's texture reads " + uvName + ", which the primitive does not have");
    const std::vector<float> uvs = perVertex(uvName.c_str(), 2);
    const std::vector<float> tangents = perVertex("TANGENT", 4);

    Mesh mesh;
    mesh.vertices.resize(count);
    for (size_t i = 0; i < count; ++i) {
        Vertex& v = mesh.vertices[i];
        v.position = glm::vec3(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);
        if (!normals.empty()) {
            const glm::vec3 n(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]);
            v.normal = glm::length(n) > 0 ? glm::normalize(n) : glm::vec3(0, 1, 0);
        }
        if (!uvs.empty()) {
            v.uv = glm::vec2(uvChoice.transform * glm::vec3(uvs[2 * i], uvs[2 * i + 1], 1.0f));
            // The same limit as every attribute's (gltf_accessors.cpp).
            if (!(std::abs(v.uv.x) <= 1e9f) || !(std::abs(v.uv.y) <= 1e9f))
                fail(uvName + " " + std::to_string(i) +
                     " is beyond texel's limit of 1e9 after its KHR_texture_transform");
        }
        if (!tangents.empty() && !normals.empty()) {
            // glTF's bitangent (w * N x T) points up the image, texel's along +v: negate w.
            // T made orthogonal to N (Gram-Schmidt), as texel's Vertex promises.
            glm::vec3 t(tangents[4 * i], tangents[4 * i + 1], tangents[4 * i + 2]);
            t -= v.normal * glm::dot(v.normal, t);
            v.tangent =
                glm::vec4(glm::length(t) > 1e-6f ? glm::normalize(t) : anyOrthogonal(v.normal),
                          tangents[4 * i + 3] < 0 ? 1.0f : -1.0f);
        }
    }
    std::vector<uint32_t> order(count);
    if (prim.indices >= 0)
        order = readIndices(model, prim.indices, count, file, what + " indices");
    else
        std::iota(order.begin(), order.end(), 0u);
    if (mode == TINYGLTF_MODE_TRIANGLES && order.size() % 3 != 0)
        fail(std::to_string(order.size()) + (prim.indices >= 0 ? " indices" : " vertices") +
             " do not make whole triangles (not a multiple of 3)");
    mesh.indices = triangleList(mode, order);
    if (mesh.indices.empty()) fail("has no triangles");
    mesh.hasUVs = !uvs.empty();
    if (normals.empty()) {
        makeFlat(mesh);
        notes.flatNormals = true;
    }
    // Without NORMAL the file's tangents are ignored (spec 3.7.2.1): they belong to normals
    // the file does not give.
    if (!tangents.empty() && !normals.empty()) {
        mesh.hasTangents = true;
    } else if (mesh.hasUVs) {
        computeMikkTSpaceTangents(mesh); // glTF 2.0 spec 3.7.2.1 asks for MikkTSpace
        notes.generatedTangents = true;
    } else {
        for (Vertex& v : mesh.vertices)
            v.tangent = glm::vec4(anyOrthogonal(v.normal), 1.0f);
    }
    return mesh;
}

} // namespace texel::gltf
