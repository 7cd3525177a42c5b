#include "engine/mesh/gltf_loader.h"

#include "engine/core/error.h"
#include "engine/core/input_file.h"
#include "engine/mesh/gltf_accessors.h"
#include "engine/mesh/gltf_images.h"
#include "engine/mesh/gltf_primitive.h"
#include "engine/mesh/gltf_schema.h"

#include <tiny_gltf.h>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>

namespace texel {
namespace {

namespace fs = std::filesystem;

// The glTF extensions texel draws (the others are ignored with a note, or refused when
// required).
bool isSupportedExtension(const std::string& name) {
    return name == "KHR_texture_transform";
}

// Beyond this many drawn primitives a scene is refused: every draw costs a GPU draw call.
constexpr size_t kMaxGltfDraws = 1u << 16;

std::string firstLine(const std::string& s) {
    std::string line = s.substr(0, s.find('\n'));
    while (!line.empty() && (line.back() == '\r' || line.back() == ' '))
        line.pop_back();
    return line.empty() ? "unknown error" : line;
}

// tinygltf's image callback: keep the encoded bytes (as_is); decodeImage decodes the ones used.
bool keepEncoded(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                 const unsigned char* bytes, int size, void*) {
    image->image.assign(bytes, bytes + size);
    image->as_is = true;
    return true;
}

// File access for tinygltf: through readInputFile (regular files, size limits); no shell-style
// path expansion (tinygltf's default runs wordexp on every URI).
bool fileExists(const std::string& path, void*) {
    std::error_code ec;
    return fs::is_regular_file(path, ec);
}
std::string expandNothing(const std::string& path, void*) {
    return path;
}
bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                   void*) {
    try {
        const std::string bytes = readInputFile(path, "a file a glTF names", kMaxGltfFileBytes);
        out->assign(bytes.begin(), bytes.end());
        return true;
    } catch (const InputError& e) {
        if (err) *err += std::string(e.what()) + "\n";
        return false;
    }
}
bool writeNothing(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err += "texel does not write glTF files\n";
    return false;
}

glm::mat4 localTransform(const tinygltf::Node& node) {
    if (node.matrix.size() == 16) {
        glm::mat4 m;
        for (int i = 0; i < 16; ++i)
            glm::value_ptr(m)[i] = float(node.matrix[size_t(i)]); // column-major, as glTF's
        return m;
    }
    glm::mat4 m(1.0f);
    if (node.translation.size() == 3)
        m = glm::translate(
            m, glm::vec3(node.translation[0], node.translation[1], node.translation[2]));
    if (node.rotation.size() == 4) // glTF: (x, y, z, w); glm::quat takes w first
        m *= glm::mat4_cast(
            glm::normalize(glm::quat(float(node.rotation[3]), float(node.rotation[0]),
                                     float(node.rotation[1]), float(node.rotation[2]))));
    if (node.scale.size() == 3)
        m = glm::scale(m, glm::vec3(node.scale[0], node.scale[1], node.scale[2]));
    return m;
}

GltfSampler samplerOf(const tinygltf::Model& model, int textureIndex, const std::string& file) {
    GltfSampler s;
    const int index = model.textures[size_t(textureIndex)].sampler;
    if (index < 0 || size_t(index) >= model.samplers.size()) return s;
    const tinygltf::Sampler& g = model.samplers[size_t(index)];
    for (int wrap : {g.wrapS, g.wrapT})
        if (wrap != TINYGLTF_TEXTURE_WRAP_REPEAT && wrap != TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT &&
            wrap != TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE)
            throw InputError(file + ": sampler " + std::to_string(index) + ": wrap mode " +
                             std::to_string(wrap) +
                             " is not one of glTF's (10497 REPEAT, 33648 MIRRORED_REPEAT, "
                             "33071 CLAMP_TO_EDGE)");
    s.wrapS = g.wrapS;
    s.wrapT = g.wrapT;
    // texel's names: nearest = no interpolation, no mips; bilinear = linear, no mips; trilinear =
    // linear with mips. A mipmapped NEAREST min filter becomes trilinear (the nearest there is).
    const bool mipmapped =
        g.minFilter == -1 || g.minFilter >= TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST;
    if (g.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST &&
        (g.minFilter == TINYGLTF_TEXTURE_FILTER_NEAREST || g.minFilter == -1))
        s.filter = "nearest";
    else if (!mipmapped)
        s.filter = "bilinear";
    return s;
}

class Loader {
  public:
    Loader(const fs::path& path, tinygltf::Model& model)
        : path_(path), file_(path.string()), m_(model) {}

    GltfModel load(int sceneIndex) {
        out_.path = path_;
        const tinygltf::Scene& scene = pickScene(sceneIndex);
        for (int root : scene.nodes)
            visit(root, glm::mat4(1.0f));
        if (out_.draws.empty())
            fail("the scene draws nothing (no node of scene " + std::to_string(sceneIndex_) +
                 " has a mesh with triangles)");
        out_.cameras.resize(m_.cameras.size());
        readMaterials();
        noteIgnored();
        return std::move(out_);
    }

  private:
    [[noreturn]] void fail(const std::string& why) const { throw InputError(file_ + ": " + why); }

    const tinygltf::Scene& pickScene(int index) {
        if (m_.scenes.empty()) fail("the file has no scene to draw");
        sceneIndex_ = index >= 0 ? index : std::max(m_.defaultScene, 0);
        if (size_t(sceneIndex_) >= m_.scenes.size())
            fail("scene " + std::to_string(sceneIndex_) + " does not exist (the file has " +
                 std::to_string(m_.scenes.size()) + ")");
        return m_.scenes[size_t(sceneIndex_)];
    }

    // Depth first; `path` holds the ancestors, so a node that is its own ancestor is a cycle
    // (glTF requires a forest: spec 3.5.3) and ends the load instead of recursing forever.
    void visit(int index, const glm::mat4& parent) {
        if (index < 0 || size_t(index) >= m_.nodes.size())
            fail("node " + std::to_string(index) + " does not exist (the file has " +
                 std::to_string(m_.nodes.size()) + " nodes)");
        if (std::find(ancestors_.begin(), ancestors_.end(), index) != ancestors_.end()) {
            std::string cycle;
            for (auto it = std::find(ancestors_.begin(), ancestors_.end(), index);
                 it != ancestors_.end(); ++it)
                cycle += std::to_string(*it) + " -> ";
            fail("the node hierarchy has a cycle (" + cycle + std::to_string(index) + ")");
        }
        // A forest (spec 3.5.3): a node reached twice has two parents, and a hierarchy of such
        // nodes would be walked an exponential number of times.
        if (!visited_.insert(index).second)
            fail("node " + std::to_string(index) +
                 " has more than one parent (glTF nodes form disjoint trees)");
        const tinygltf::Node& node = m_.nodes[size_t(index)];
        const glm::mat4 world = parent * localTransform(node);
        for (int k = 0; k < 16; ++k)
            if (!(std::abs(glm::value_ptr(world)[k]) <= 1e9f))
                fail("node " + std::to_string(index) +
                     "'s transform (composed with its parents') is not finite or beyond 1e9");
        if (node.skin >= 0) ignored_.insert("skins");
        if (node.camera >= 0) placeCamera(index, node.camera, world);
        if (node.mesh >= 0) addMesh(index, node, world);
        ancestors_.push_back(index);
        for (int child : node.children)
            visit(child, world);
        ancestors_.pop_back();
    }

    void placeCamera(int nodeIndex, int camera, const glm::mat4& world) {
        if (size_t(camera) >= m_.cameras.size())
            fail("node " + std::to_string(nodeIndex) + " names camera " + std::to_string(camera) +
                 ", which does not exist");
        out_.cameras.resize(m_.cameras.size());
        GltfCamera& c = out_.cameras[size_t(camera)];
        if (c.placed) return;
        const tinygltf::Camera& g = m_.cameras[size_t(camera)];
        c.placed = true;
        c.transform = world;
        c.perspective = g.type != "orthographic";
        if (c.perspective) {
            c.yfov = float(g.perspective.yfov);
            c.znear = float(g.perspective.znear);
            c.zfar = float(g.perspective.zfar);
        }
    }

    void addMesh(int nodeIndex, const tinygltf::Node& node, const glm::mat4& world) {
        if (size_t(node.mesh) >= m_.meshes.size())
            fail("node " + std::to_string(nodeIndex) + " names mesh " + std::to_string(node.mesh) +
                 ", which does not exist");
        const tinygltf::Mesh& mesh = m_.meshes[size_t(node.mesh)];
        if (!mesh.weights.empty()) ignored_.insert("morph targets");
        for (size_t p = 0; p < mesh.primitives.size(); ++p) {
            const tinygltf::Primitive& prim = mesh.primitives[p];
            if (!prim.targets.empty()) ignored_.insert("morph targets");
            const std::string what = "mesh " + std::to_string(node.mesh) +
                                     (mesh.name.empty() ? "" : " '" + mesh.name + "'") +
                                     " primitive " + std::to_string(p);
            const auto key = std::pair(node.mesh, p);
            if (prim.material >= 0 && size_t(prim.material) >= m_.materials.size())
                fail(what + ": material " + std::to_string(prim.material) + " does not exist");
            auto it = meshIndex_.find(key);
            if (it == meshIndex_.end()) {
                gltf::PrimitiveNotes notes;
                Mesh built =
                    gltf::buildPrimitive(m_, prim, file_, what, notes, uvOfMaterial(prim.material));
                built.name = (mesh.name.empty() ? path_.stem().string() : mesh.name) +
                             (mesh.primitives.size() > 1 ? " " + std::to_string(p) : "");
                if (notes.flatNormals) flatNormals_.push_back(what);
                if (notes.generatedTangents) generatedTangents_.push_back(what);
                it = meshIndex_.emplace(key, uint32_t(out_.meshes.size())).first;
                out_.meshes.push_back(std::move(built));
            }
            if (out_.draws.size() >= kMaxGltfDraws)
                fail("the scene draws more than " + std::to_string(kMaxGltfDraws) + " primitives");
            const tinygltf::Node& n = m_.nodes[size_t(nodeIndex)];
            out_.draws.push_back({it->second, prim.material, world,
                                  "node " + std::to_string(nodeIndex) +
                                      (n.name.empty() ? "" : " '" + n.name + "'") + ", " + what});
        }
    }

    // The uv set and KHR_texture_transform a material's primitives are read with (their
    // Mesh::uv): the base colour texture's, else the normal texture's, else TEXCOORD_0 as is.
    gltf::UvChoice uvOfMaterial(int material) const {
        if (material < 0) return {};
        const tinygltf::Material& g = m_.materials[size_t(material)];
        const std::string what = "material " + std::to_string(material);
        if (g.pbrMetallicRoughness.baseColorTexture.index >= 0)
            return gltf::uvChoiceOf(g.pbrMetallicRoughness.baseColorTexture, file_,
                                    what + " baseColorTexture");
        if (g.normalTexture.index >= 0)
            return gltf::uvChoiceOf(g.normalTexture, file_, what + " normalTexture");
        return {};
    }

    // The image a texture index names, decoded once; -1 for none.
    int image(int textureIndex, const std::string& what) {
        if (textureIndex < 0) return -1;
        if (size_t(textureIndex) >= m_.textures.size())
            fail(what + ": texture " + std::to_string(textureIndex) + " does not exist");
        const int source = m_.textures[size_t(textureIndex)].source;
        if (source < 0 || size_t(source) >= m_.images.size())
            fail(what + ": texture " + std::to_string(textureIndex) + " has no image (source " +
                 std::to_string(source) + ")");
        ImageData& slot = out_.images[size_t(source)];
        if (slot.empty()) {
            const tinygltf::Image& img = m_.images[size_t(source)];
            const std::string label =
                file_ + ": image " + std::to_string(source) +
                (img.uri.empty() || img.uri.starts_with("data:") ? "" : " '" + img.uri + "'");
            if (img.image.empty() && !img.uri.empty() && !img.uri.starts_with("data:"))
                throw InputError(label + ": no such file next to the model, or it is unreadable");
            slot = gltf::decodeImage(img.image, label);
        }
        return source;
    }

    void readMaterials() {
        out_.images.resize(m_.images.size());
        std::set<int> used;
        for (const GltfDraw& d : out_.draws)
            if (d.material >= 0) used.insert(d.material);
        out_.materials.resize(m_.materials.size());
        for (int i : used) {
            const tinygltf::Material& g = m_.materials[size_t(i)];
            GltfMaterial& m = out_.materials[size_t(i)];
            const std::string what = "material " + std::to_string(i);
            m.name = g.name;
            const auto& pbr = g.pbrMetallicRoughness;
            if (pbr.baseColorFactor.size() == 4)
                m.baseColorFactor = glm::vec4(pbr.baseColorFactor[0], pbr.baseColorFactor[1],
                                              pbr.baseColorFactor[2], pbr.baseColorFactor[3]);
            m.baseColorImage = image(pbr.baseColorTexture.index, what + " baseColorTexture");
            m.baseColorTexCoord = pbr.baseColorTexture.texCoord;
            if (pbr.baseColorTexture.index >= 0)
                m.baseColorSampler = samplerOf(m_, pbr.baseColorTexture.index, file_);
            m.normalImage = image(g.normalTexture.index, what + " normalTexture");
            m.normalTexCoord = g.normalTexture.texCoord;
            m.normalScale = float(g.normalTexture.scale);
            if (g.normalTexture.index >= 0)
                m.normalSampler = samplerOf(m_, g.normalTexture.index, file_);
            m.doubleSided = g.doubleSided;
            // One uv per primitive (uvOfMaterial): a map on another set or transform than the
            // base colour's is not drawn.
            const gltf::UvChoice meshUv = uvOfMaterial(i);
            m.normalOnMeshUv = m.normalImage < 0 ||
                               gltf::uvChoiceOf(g.normalTexture, file_, what + " normalTexture") ==
                                   meshUv;
            if (!m.normalOnMeshUv)
                ignored_.insert("normal textures on another uv set or KHR_texture_transform than "
                                "the base colour's");
            readOcclusionAndEmission(g, m, what, meshUv);
            m.metallic = float(pbr.metallicFactor);
            m.roughness = float(pbr.roughnessFactor);
            if (pbr.metallicRoughnessTexture.index >= 0)
                ignored_.insert("metallic-roughness textures (their factors are used)");
            readAlpha(g, m, what);
        }
    }

    // occlusionTexture and emissiveTexture: decoded when they are on the mesh's uv (the set
    // and transform uvOfMaterial chose), else ignored with a note.
    void readOcclusionAndEmission(const tinygltf::Material& g, GltfMaterial& m,
                                  const std::string& what, const gltf::UvChoice& meshUv) {
        auto onMeshUv = [&](const auto& info, const char* name) {
            if (info.index < 0) return false;
            if (gltf::uvChoiceOf(info, file_, what + " " + name) == meshUv) return true;
            ignored_.insert(std::string(name) +
                            "s on another uv set or KHR_texture_transform than the base colour's");
            return false;
        };
        if (onMeshUv(g.occlusionTexture, "occlusionTexture")) {
            m.occlusionImage = image(g.occlusionTexture.index, what + " occlusionTexture");
            m.occlusionSampler = samplerOf(m_, g.occlusionTexture.index, file_);
        }
        m.occlusionStrength = float(g.occlusionTexture.strength);
        if (!(m.occlusionStrength >= 0 && m.occlusionStrength <= 1))
            fail(what + ": occlusionTexture.strength must be in [0, 1]");
        if (onMeshUv(g.emissiveTexture, "emissiveTexture")) {
            m.emissiveImage = image(g.emissiveTexture.index, what + " emissiveTexture");
            m.emissiveSampler = samplerOf(m_, g.emissiveTexture.index, file_);
        }
        if (g.emissiveFactor.size() == 3)
            m.emissiveFactor =
                glm::vec3(g.emissiveFactor[0], g.emissiveFactor[1], g.emissiveFactor[2]);
        // glTF 2.0 5.19: each component in [0, 1] (KHR_materials_emissive_strength goes
        // further; it is ignored with a note like any other extension).
        for (int c = 0; c < 3; ++c)
            if (!(m.emissiveFactor[c] >= 0 && m.emissiveFactor[c] <= 1))
                fail(what + ": emissiveFactor components must be in [0, 1]");
    }

    void readAlpha(const tinygltf::Material& g, GltfMaterial& m, const std::string& what) {
        if (g.alphaMode == "MASK")
            m.alphaMode = GltfMaterial::Alpha::Mask;
        else if (g.alphaMode == "BLEND")
            m.alphaMode = GltfMaterial::Alpha::Blend;
        else if (!g.alphaMode.empty() && g.alphaMode != "OPAQUE")
            fail(what + ": alphaMode '" + g.alphaMode + "' is not OPAQUE, MASK or BLEND");
        m.alphaCutoff = float(g.alphaCutoff);
        if (!(m.alphaCutoff >= 0 && m.alphaCutoff <= 1))
            fail(what + ": alphaCutoff must be in [0, 1] (texel's alpha_cutoff range)");
        for (float f : {m.baseColorFactor.r, m.baseColorFactor.g, m.baseColorFactor.b,
                        m.baseColorFactor.a, m.metallic, m.roughness})
            if (!(f >= 0 && f <= 1))
                fail(what + ": baseColorFactor, metallicFactor and roughnessFactor must be in "
                            "[0, 1]");
    }

    void noteIgnored() {
        if (!m_.animations.empty()) ignored_.insert("animations");
        // A required extension texel lacks is refused before this.
        for (const std::string& e : m_.extensionsUsed)
            if (!isSupportedExtension(e)) ignored_.insert("extension " + e);
        if (!flatNormals_.empty())
            out_.notes.push_back("NORMAL absent in " + flatNormals_.front() +
                                 (flatNormals_.size() > 1
                                      ? " and " + std::to_string(flatNormals_.size() - 1) + " more"
                                      : "") +
                                 ": flat normals generated, as glTF 2.0 asks");
        if (!generatedTangents_.empty())
            out_.notes.push_back(
                "TANGENT absent in " + generatedTangents_.front() +
                (generatedTangents_.size() > 1
                     ? " and " + std::to_string(generatedTangents_.size() - 1) + " more"
                     : "") +
                ": MikkTSpace tangents generated");
        if (!ignored_.empty()) {
            std::string list;
            for (const std::string& s : ignored_)
                list += (list.empty() ? "" : ", ") + s;
            out_.notes.push_back("ignored (not supported yet): " + list);
        }
    }

    fs::path path_;
    std::string file_;
    tinygltf::Model& m_;
    GltfModel out_;
    int sceneIndex_ = 0;
    std::vector<int> ancestors_;
    std::set<int> visited_;
    std::map<std::pair<int, size_t>, uint32_t> meshIndex_;
    std::vector<std::string> flatNormals_, generatedTangents_;
    std::set<std::string> ignored_;
};

} // namespace

bool isGltfFile(const fs::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    return ext == ".gltf" || ext == ".glb";
}

GltfModel loadGltfBytes(const fs::path& path, const std::string& bytes, int scene) {
    gltf::checkSchema(gltf::jsonOf(bytes, path.string()), path.string());
    tinygltf::TinyGLTF parser;
    parser.SetImageLoader(keepEncoded, nullptr);
    parser.SetFsCallbacks({fileExists, expandNothing, readWholeFile, writeNothing, nullptr});
    tinygltf::Model model;
    std::string err, warn;
    const std::string base = path.parent_path().empty() ? "." : path.parent_path().string();
    const bool binary = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
    if (bytes.size() > std::numeric_limits<unsigned int>::max())
        throw InputError(path.string() + ": larger than 4 GiB");
    const bool ok =
        binary ? parser.LoadBinaryFromMemory(&model, &err, &warn,
                                             reinterpret_cast<const unsigned char*>(bytes.data()),
                                             unsigned(bytes.size()), base)
               : parser.LoadASCIIFromString(&model, &err, &warn, bytes.data(),
                                            unsigned(bytes.size()), base);
    if (!ok) throw InputError(path.string() + ": not a valid glTF 2.0 file: " + firstLine(err));
    std::string unsupported;
    for (const std::string& e : model.extensionsRequired)
        if (!isSupportedExtension(e)) unsupported += (unsupported.empty() ? "" : ", ") + e;
    if (!unsupported.empty()) {
        const std::string& list = unsupported;
        throw InputError(path.string() + ": requires extensions texel does not support: " + list);
    }
    return Loader(path, model).load(scene);
}

GltfModel loadGltf(const fs::path& path, int scene) {
    return loadGltfBytes(path, readInputFile(path, "a glTF file", kMaxGltfFileBytes), scene);
}

Bounds gltfBounds(const GltfModel& model, const glm::mat4& transform) {
    Bounds b;
    bool first = true;
    for (const GltfDraw& d : model.draws) {
        const glm::mat4 m = transform * d.transform;
        for (const Vertex& v : model.meshes[d.mesh].vertices) {
            const glm::vec3 p(m * glm::vec4(v.position, 1.0f));
            b.min = first ? p : glm::min(b.min, p);
            b.max = first ? p : glm::max(b.max, p);
            first = false;
        }
    }
    return b;
}

} // namespace texel
