#pragma once
// CPU reference geometry of a glTF file for the glTF conformance tests, built without texel's
// loader: tinygltf only parses the JSON and buffers; the node walk, the TRS/matrix composition,
// the accessor reads (float positions and uvs, u8/u16/u32 indices, triangle lists only), the
// base colour texture's uv set and KHR_texture_transform, and the world-space placement are written
// here again, simply and separately, so a mistake in engine/mesh/gltf_* is not mirrored by the
// reference. The result is one world-space Mesh for MeshRaycaster (mapping_raycast.h).
#include "engine/mesh/mesh.h"

#include <tiny_gltf.h>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace texel::test {

inline bool ignoreImage(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                        const unsigned char*, int, void*) {
    return true;
}

class GltfReference {
  public:
    explicit GltfReference(const std::filesystem::path& path) {
        tinygltf::TinyGLTF parser;
        parser.SetImageLoader(ignoreImage, nullptr);
        std::string err, warn;
        const bool ok = path.extension() == ".glb"
                            ? parser.LoadBinaryFromFile(&model_, &err, &warn, path.string())
                            : parser.LoadASCIIFromFile(&model_, &err, &warn, path.string());
        if (!ok) throw std::runtime_error(path.string() + ": " + err);
        const tinygltf::Scene& scene = model_.scenes.at(size_t(std::max(model_.defaultScene, 0)));
        for (int node : scene.nodes)
            walk(node, glm::dmat4(1.0));
        world.hasUVs = true;
    }

    Mesh world; // every drawn triangle in world space (before the [[mesh]]'s own transform)

  private:
    // Column-major 4x4 from "matrix", else T * R * S (glTF 2.0 spec 3.5.3).
    glm::dmat4 local(const tinygltf::Node& n) const {
        glm::dmat4 m(1.0);
        if (n.matrix.size() == 16) {
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r)
                    m[c][r] = n.matrix[size_t(c * 4 + r)];
            return m;
        }
        glm::dmat4 t(1.0), r(1.0), s(1.0);
        if (n.translation.size() == 3)
            t[3] = glm::dvec4(n.translation[0], n.translation[1], n.translation[2], 1.0);
        if (n.rotation.size() == 4) {
            // The unit quaternion's rotation matrix, written out.
            const double x = n.rotation[0], y = n.rotation[1], z = n.rotation[2], w = n.rotation[3];
            r[0] = glm::dvec4(1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w), 0);
            r[1] = glm::dvec4(2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w), 0);
            r[2] = glm::dvec4(2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y), 0);
        }
        if (n.scale.size() == 3) {
            s[0][0] = n.scale[0];
            s[1][1] = n.scale[1];
            s[2][2] = n.scale[2];
        }
        return t * r * s;
    }

    template <class T> T read(const tinygltf::Accessor& a, size_t i, size_t component) const {
        const tinygltf::BufferView& v = model_.bufferViews.at(size_t(a.bufferView));
        const size_t element = sizeof(T) * size_t(tinygltf::GetNumComponentsInType(a.type));
        const size_t stride = v.byteStride ? v.byteStride : element;
        const size_t at = v.byteOffset + a.byteOffset + i * stride + component * sizeof(T);
        const std::vector<unsigned char>& data = model_.buffers.at(size_t(v.buffer)).data;
        if (at + sizeof(T) > data.size()) throw std::runtime_error("reference: read past buffer");
        T value;
        std::memcpy(&value, data.data() + at, sizeof value);
        return value;
    }

    uint32_t index(const tinygltf::Accessor& a, size_t i) const {
        switch (a.componentType) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return read<uint8_t>(a, i, 0);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return read<uint16_t>(a, i, 0);
        default:
            return read<uint32_t>(a, i, 0);
        }
    }

    // The uv the base colour texture reads: its texCoord (or KHR_texture_transform's), mapped
    // by the extension as its prose and the TextureTransformTest sample define it: scale, then
    // a rotation counter-clockwise in v-down uv space, then the offset.
    struct UvMap {
        int set = 0;
        double ox = 0, oy = 0, rotation = 0, sx = 1, sy = 1;
        glm::vec2 apply(double u, double v) const {
            const double su = sx * u, sv = sy * v, c = std::cos(rotation), s = std::sin(rotation);
            return glm::vec2(ox + c * su + s * sv, oy - s * su + c * sv);
        }
    };
    UvMap uvMapOf(int material) const {
        UvMap m;
        if (material < 0) return m;
        const tinygltf::TextureInfo& info =
            model_.materials.at(size_t(material)).pbrMetallicRoughness.baseColorTexture;
        m.set = info.texCoord;
        const auto it = info.extensions.find("KHR_texture_transform");
        if (it == info.extensions.end()) return m;
        const tinygltf::Value& e = it->second;
        if (e.Has("offset"))
            m.ox = e.Get("offset").Get(0).GetNumberAsDouble(),
            m.oy = e.Get("offset").Get(1).GetNumberAsDouble();
        if (e.Has("scale"))
            m.sx = e.Get("scale").Get(0).GetNumberAsDouble(),
            m.sy = e.Get("scale").Get(1).GetNumberAsDouble();
        if (e.Has("rotation")) m.rotation = e.Get("rotation").GetNumberAsDouble();
        if (e.Has("texCoord")) m.set = e.Get("texCoord").GetNumberAsInt();
        return m;
    }

    void walk(int nodeIndex, const glm::dmat4& parent) {
        const tinygltf::Node& node = model_.nodes.at(size_t(nodeIndex));
        const glm::dmat4 m = parent * local(node);
        if (node.mesh >= 0)
            for (const tinygltf::Primitive& p : model_.meshes.at(size_t(node.mesh)).primitives) {
                if (p.mode != -1 && p.mode != TINYGLTF_MODE_TRIANGLES)
                    throw std::runtime_error("reference: only triangle lists");
                const tinygltf::Accessor& pos =
                    model_.accessors.at(size_t(p.attributes.at("POSITION")));
                const UvMap uvMap = uvMapOf(p.material);
                const auto uvIt = p.attributes.find("TEXCOORD_" + std::to_string(uvMap.set));
                const uint32_t base = uint32_t(world.vertices.size());
                for (size_t i = 0; i < pos.count; ++i) {
                    Vertex v;
                    const glm::dvec4 q(read<float>(pos, i, 0), read<float>(pos, i, 1),
                                       read<float>(pos, i, 2), 1.0);
                    v.position = glm::vec3(m * q);
                    if (uvIt != p.attributes.end()) {
                        const tinygltf::Accessor& uv = model_.accessors.at(size_t(uvIt->second));
                        if (uv.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
                            throw std::runtime_error("reference: float uvs only");
                        v.uv = uvMap.apply(read<float>(uv, i, 0), read<float>(uv, i, 1));
                    }
                    world.vertices.push_back(v);
                }
                if (p.indices >= 0) {
                    const tinygltf::Accessor& ia = model_.accessors.at(size_t(p.indices));
                    for (size_t i = 0; i < ia.count; ++i)
                        world.indices.push_back(base + index(ia, i));
                } else {
                    for (uint32_t i = 0; i < pos.count; ++i)
                        world.indices.push_back(base + i);
                }
            }
        for (int child : node.children)
            walk(child, m);
    }

    tinygltf::Model model_;
};

} // namespace texel::test
