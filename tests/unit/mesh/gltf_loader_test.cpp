// The glTF loader on small files written here (every mode, index width and attribute encoding
// the loader converts) and on Debian's assimp-testmodels (real files no one here wrote: the
// BoxTextured packagings load to the same mesh and image; the broken ones are refused).
#include "engine/core/error.h"
#include "engine/core/input_file.h"
#include "engine/mesh/gltf_loader.h"
#include "engine/mesh/gltf_primitive.h"
#include "engine/mesh/tangents.h"
#include "tests/harness/gltf_text.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace texel {
namespace {

const std::filesystem::path kModels = "/usr/share/assimp/models/glTF2";

#define SKIP_WITHOUT_MODELS()                                                                      \
    if (!std::filesystem::is_directory(kModels))                                                   \
    GTEST_SKIP() << kModels.string()                                                               \
                 << " is absent: install Debian's assimp-testmodels (tools/texel.sh does)"

using test::append;
using test::base64;

// A one-mesh glTF whose buffer is a data: URI: a unit quad as 4 positions (bytes 0-47),
// u16-normalized texcoords (48-63) and u8 indices (64-..), drawn in `mode` with `indices`.
// With `tangentW`, also a TANGENT (1, 0, 0, w) and a NORMAL (0, 0, 1) per vertex (bytes 64-175;
// the indices after them).
std::string quadGltf(int mode, std::initializer_list<uint8_t> indices, const std::string& node = "",
                     float tangentW = 0) {
    std::vector<unsigned char> buf;
    append<float>(buf, {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0});
    append<uint16_t>(buf, {0, 65535, 65535, 65535, 65535, 0, 0, 0});
    if (tangentW != 0) {
        for (int i = 0; i < 4; ++i)
            append<float>(buf, {1, 0, 0, tangentW});
        for (int i = 0; i < 4; ++i)
            append<float>(buf, {0, 0, 1});
    }
    const size_t indexAt = buf.size();
    append<uint8_t>(buf, indices);
    while (buf.size() % 4)
        buf.push_back(0);
    const std::string n = std::to_string(indices.size());
    const std::string tangent = tangentW != 0 ? R"(,"NORMAL":4,"TANGENT":3)" : "";
    const std::string extraViews = tangentW != 0
                                       ? R"(,{"buffer":0,"byteOffset":128,"byteLength":48},)"
                                         R"({"buffer":0,"byteOffset":64,"byteLength":64})"
                                       : "";
    const std::string extraAccessors =
        tangentW != 0 ? R"(,{"bufferView":4,"componentType":5126,"count":4,"type":"VEC4"},)"
                        R"({"bufferView":3,"componentType":5126,"count":4,"type":"VEC3"})"
                      : "";
    return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
 "nodes":[{"mesh":0)" +
           node + R"(}],
 "meshes":[{"primitives":[{"attributes":{"POSITION":0,"TEXCOORD_0":1)" +
           tangent + R"(},"indices":2,"mode":)" + std::to_string(mode) + R"(}]}],
 "buffers":[{"byteLength":)" +
           std::to_string(buf.size()) + R"(,"uri":"data:application/octet-stream;base64,)" +
           base64(buf) + R"("}],
 "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":16},
                {"buffer":0,"byteOffset":)" +
           std::to_string(indexAt) + R"(,"byteLength":)" + n + R"(})" + extraViews + R"(],
 "accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
              {"bufferView":1,"componentType":5123,"normalized":true,"count":4,"type":"VEC2"},
              {"bufferView":2,"componentType":5121,"count":)" +
           n + R"(,"type":"SCALAR"})" + extraAccessors + "]}";
}

TEST(GltfPrimitive, StripsAndFansKeepTheFirstTrianglesWinding) {
    // glTF 2.0 spec 3.7.2.1.
    EXPECT_EQ(gltf::triangleList(5, {0, 1, 2, 3, 4}),
              (std::vector<uint32_t>{0, 1, 2, 1, 3, 2, 2, 3, 4}));
    EXPECT_EQ(gltf::triangleList(6, {0, 1, 2, 3}), (std::vector<uint32_t>{1, 2, 0, 2, 3, 0}));
    EXPECT_EQ(gltf::triangleList(4, {0, 1, 2, 3, 4, 5}), (std::vector<uint32_t>{0, 1, 2, 3, 4, 5}));
}

TEST(GltfLoader, QuadInEveryTriangleModeGivesTheSameTwoTriangles) {
    // The same two counter-clockwise triangles (seen from +z) as a list, a strip and a fan.
    for (auto [mode, text] :
         {std::pair{4, quadGltf(4, {0, 1, 2, 0, 2, 3})}, std::pair{5, quadGltf(5, {1, 2, 0, 3})},
          std::pair{6, quadGltf(6, {0, 1, 2, 3})}}) {
        SCOPED_TRACE("mode " + std::to_string(mode));
        const GltfModel model = loadGltfBytes("/tmp/quad.gltf", text);
        ASSERT_EQ(model.draws.size(), 1u);
        const Mesh& mesh = model.meshes[0];
        ASSERT_EQ(mesh.triangleCount(), 2u);
        EXPECT_TRUE(mesh.hasUVs);
        for (size_t t = 0; t < 2; ++t) {
            const glm::vec3 a = mesh.vertices[mesh.indices[3 * t]].position,
                            b = mesh.vertices[mesh.indices[3 * t + 1]].position,
                            c = mesh.vertices[mesh.indices[3 * t + 2]].position;
            EXPECT_GT(glm::cross(b - a, c - a).z, 0) << "triangle " << t << " faces away";
        }
        // NORMAL absent: flat (+z), and said so.
        for (const Vertex& v : mesh.vertices)
            EXPECT_EQ(v.normal, glm::vec3(0, 0, 1));
        ASSERT_FALSE(model.notes.empty());
        EXPECT_NE(model.notes[0].find("flat normals"), std::string::npos) << model.notes[0];
        // Normalized u16 texcoords: 65535 -> 1.
        float maxU = 0;
        for (const Vertex& v : mesh.vertices)
            maxU = std::max(maxU, v.uv.x);
        EXPECT_EQ(maxU, 1.0f);
    }
}

TEST(GltfLoader, FileTangentsTakeTexelsBitangentSign) {
    // The quad's u runs along +x and v down the image along -y. glTF: the bitangent
    // w * cross(N, T) points up the image (+y), so w = +1 here; texel's points along dP/dv
    // (-y), as MikkTSpace makes it from the uvs: the loaded w must be that one, -1.
    GltfModel model = loadGltfBytes("/tmp/quad.gltf", quadGltf(4, {0, 1, 2, 0, 2, 3}, "", 1.0f));
    Mesh& mesh = model.meshes[0];
    ASSERT_TRUE(mesh.hasTangents);
    Mesh generated = mesh;
    computeMikkTSpaceTangents(generated);
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        EXPECT_EQ(glm::vec3(mesh.vertices[i].tangent), glm::vec3(1, 0, 0));
        EXPECT_EQ(mesh.vertices[i].tangent.w, -1.0f);
        EXPECT_EQ(generated.vertices[i].tangent.w, mesh.vertices[i].tangent.w) << "vertex " << i;
    }
}

TEST(GltfLoader, NodeTransformsCompose) {
    const GltfModel model =
        loadGltfBytes("/tmp/quad.gltf",
                      quadGltf(4, {0, 1, 2, 0, 2, 3}, R"(,"translation":[1,2,3],"scale":[2,2,2])"));
    const Bounds b = gltfBounds(model);
    EXPECT_EQ(b.min, glm::vec3(1, 2, 3));
    EXPECT_EQ(b.max, glm::vec3(3, 4, 3));
}

TEST(GltfLoader, RefusesLinesAndBadIndices) {
    EXPECT_THROW(loadGltfBytes("/tmp/q.gltf", quadGltf(1, {0, 1, 2, 3})), InputError);
    try {
        loadGltfBytes("/tmp/q.gltf", quadGltf(4, {0, 1, 9}));
        FAIL() << "an index past the vertices loaded";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("index 2 is 9"), std::string::npos) << e.what();
    }
    EXPECT_THROW(loadGltfBytes("/tmp/q.gltf", quadGltf(4, {0, 1, 2, 3})), InputError);
}

TEST(GltfLoaderModels, BoxTexturedPackagingsLoadTheSameMeshAndImage) {
    SKIP_WITHOUT_MODELS();
    const GltfModel files = loadGltf(kModels / "BoxTextured-glTF/BoxTextured.gltf");
    ASSERT_EQ(files.draws.size(), 1u);
    ASSERT_EQ(files.meshes.size(), 1u);
    EXPECT_EQ(files.meshes[0].triangleCount(), 12u);
    EXPECT_TRUE(files.meshes[0].hasUVs);
    const GltfMaterial& m = files.materials.at(size_t(files.draws[0].material));
    ASSERT_GE(m.baseColorImage, 0);
    const ImageData& image = files.images[size_t(m.baseColorImage)];
    EXPECT_EQ(image.channels, 4u);
    EXPECT_GT(image.width, 0u);
    for (const char* other : {"BoxTextured-glTF-Embedded/BoxTextured.gltf",
                              "BoxTextured-glTF-Binary/BoxTextured.glb"}) {
        SCOPED_TRACE(other);
        const GltfModel o = loadGltf(kModels / other);
        ASSERT_EQ(o.meshes.size(), 1u);
        ASSERT_EQ(o.meshes[0].vertices.size(), files.meshes[0].vertices.size());
        EXPECT_EQ(o.meshes[0].indices, files.meshes[0].indices);
        for (size_t i = 0; i < o.meshes[0].vertices.size(); ++i) {
            EXPECT_EQ(o.meshes[0].vertices[i].position, files.meshes[0].vertices[i].position);
            EXPECT_EQ(o.meshes[0].vertices[i].uv, files.meshes[0].vertices[i].uv);
        }
        EXPECT_EQ(o.draws[0].transform, files.draws[0].transform);
        const GltfMaterial& om = o.materials.at(size_t(o.draws[0].material));
        EXPECT_EQ(o.images[size_t(om.baseColorImage)].bytes, image.bytes);
    }
}

TEST(GltfLoaderModels, BrokenFilesAreOneInputErrorNamingTheFile) {
    SKIP_WITHOUT_MODELS();
    for (const char* name :
         {"IndexOutOfRange/IndexOutOfRange.gltf", "IndexOutOfRange/AllIndicesOutOfRange.gltf",
          "wrongTypes/badArray.gltf", "wrongTypes/badExtension.gltf", "wrongTypes/badNumber.gltf",
          "wrongTypes/badObject.gltf", "wrongTypes/badString.gltf", "wrongTypes/badUint.gltf",
          "SchemaFailures/sceneWrongType.gltf", "MissingBin/BoxTextured.gltf",
          "BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", "IncorrectVertexArrays/Cube.gltf",
          "TestNoRootNode/NoScene.gltf", "TestNoRootNode/SceneWithoutNodes.gltf",
          "RecursiveNodes/RecursiveNodes.gltf"}) {
        SCOPED_TRACE(name);
        const std::string path = (kModels / name).string();
        try {
            loadGltf(path);
            ADD_FAILURE() << "loaded";
        } catch (const InputError& e) {
            const std::string what = e.what();
            EXPECT_EQ(what.rfind(path, 0), 0u) << what;
            EXPECT_EQ(what.find('\n'), std::string::npos) << what;
            std::printf("  %s\n", what.c_str());
        }
    }
}

} // namespace
} // namespace texel

namespace texel {
namespace {

// The loader's message for `text` (a .gltf's JSON or a .glb's bytes), or "" when it loads.
std::string refusal(const std::string& text, const std::string& name = "/tmp/t.gltf") {
    try {
        loadGltfBytes(name, text);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
    const size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

TEST(GltfLoaderErrors, AccessorPastItsViewImageMissingAndDataUriNotBase64) {
    const std::string quad = quadGltf(4, {0, 1, 2, 0, 2, 3});
    EXPECT_NE(refusal(replaced(quad, R"("count":4,"type":"VEC3")", R"("count":5,"type":"VEC3")"))
                  .find("reach past buffer view 0"),
              std::string::npos);
    EXPECT_NE(refusal(replaced(quad, "base64,", "")).find("/tmp/t.gltf: "), std::string::npos);
    // A base colour texture whose image file is not there.
    const std::string textured =
        replaced(replaced(quad, R"("mode":4})", R"("mode":4,"material":0})"), R"("buffers":)",
                 R"("materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}],)"
                 R"("textures":[{"source":0}],"images":[{"uri":"no-such-image.png"}],"buffers":)");
    const std::string missing = refusal(textured);
    EXPECT_NE(missing.find("image 0 'no-such-image.png': no such file"), std::string::npos)
        << missing;
}

TEST(GltfLoaderErrors, GlbWhoseLengthsLie) {
    SKIP_WITHOUT_MODELS();
    const std::string glb =
        readInputFile(kModels / "BoxTextured-glTF-Binary/BoxTextured.glb", "a test model", 1 << 20);
    ASSERT_EQ(refusal(glb, "/tmp/t.glb"), "");
    auto patched = [&](size_t at, uint32_t value) {
        std::string s = glb;
        std::memcpy(s.data() + at, &value, 4);
        return refusal(s, "/tmp/t.glb");
    };
    EXPECT_NE(patched(8, uint32_t(glb.size() + 4)).find("its header says"), std::string::npos);
    EXPECT_NE(patched(12, uint32_t(glb.size())).find("JSON chunk's length"), std::string::npos);
    // The BIN chunk (after the JSON chunk, padded to 4) claiming more than the file holds.
    uint32_t jsonLength;
    std::memcpy(&jsonLength, glb.data() + 12, 4);
    const std::string bin = patched(20 + jsonLength, uint32_t(glb.size()));
    EXPECT_NE(bin.find("/tmp/t.glb: "), std::string::npos) << bin;
    std::printf("  %s\n", bin.c_str());
}

} // namespace
} // namespace texel

namespace texel {
namespace {

TEST(GltfLoader, SparseAccessorOverZeros) {
    // POSITION without a buffer view (all zeros) and two sparse substitutions: vertices 1, 2.
    std::vector<unsigned char> buf;
    append<uint8_t>(buf, {1, 2, 0, 0});
    append<float>(buf, {1, 0, 0, 0, 1, 0});
    const std::string text = R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],
 "nodes":[{"mesh":0}],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
 "buffers":[{"byteLength":28,"uri":"data:application/octet-stream;base64,)" +
                             base64(buf) + R"("}],
 "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":2},{"buffer":0,"byteOffset":4,"byteLength":24}],
 "accessors":[{"componentType":5126,"count":3,"type":"VEC3","sparse":{"count":2,
   "indices":{"bufferView":0,"componentType":5121},"values":{"bufferView":1}}}]})";
    const GltfModel model = loadGltfBytes("/tmp/sparse.gltf", text);
    const Mesh& mesh = model.meshes.at(0);
    ASSERT_EQ(mesh.triangleCount(), 1u);
    // Flat normals unweld the triangle in order: the positions as the file's vertices 0, 1, 2.
    EXPECT_EQ(mesh.vertices[0].position, glm::vec3(0, 0, 0));
    EXPECT_EQ(mesh.vertices[1].position, glm::vec3(1, 0, 0));
    EXPECT_EQ(mesh.vertices[2].position, glm::vec3(0, 1, 0));
    // Indices that do not increase are refused.
    std::vector<unsigned char> bad = buf;
    bad[1] = 1;
    const std::string badText = replaced(text, base64(buf), base64(bad));
    EXPECT_NE(refusal(badText).find("sparse: index 1 is 1"), std::string::npos) << refusal(badText);
}

} // namespace
} // namespace texel

namespace texel {
namespace {

// The glTF fuzz target's seeds (fuzz/corpus/gltf_fuzzer) are valid models, so the fuzzer
// starts from inputs that reach every stage of the loader.
TEST(GltfLoader, FuzzSeedsLoad) {
    const char* source = std::getenv("TEXEL_SOURCE_DIR");
    if (!source) GTEST_SKIP() << "TEXEL_SOURCE_DIR not set";
    size_t seeds = 0;
    for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(source) /
                                                             "fuzz/corpus/gltf_fuzzer")) {
        SCOPED_TRACE(e.path().string());
        const GltfModel model = loadGltfBytes("/nonexistent-texel-fuzz/model.gltf",
                                              readInputFile(e.path(), "a seed", 1 << 20));
        EXPECT_FALSE(model.draws.empty());
        ++seeds;
    }
    EXPECT_GE(seeds, 4u);
}

} // namespace
} // namespace texel

namespace texel {
namespace {

// Found by the glTF fuzz target (fuzz/regressions/gltf_fuzzer/image_view_past_buffer.glb):
// tinygltf handed an image's buffer view past its buffer to the image callback unchecked.
TEST(GltfLoaderErrors, BufferViewPastItsBufferIsRefusedBeforeTinygltfReadsIt) {
    const std::string quad = quadGltf(4, {0, 1, 2, 0, 2, 3});
    const std::string message =
        refusal(replaced(quad, R"({"buffer":0,"byteOffset":48,"byteLength":16})",
                         R"({"buffer":0,"byteOffset":48,"byteLength":1600})"));
    EXPECT_NE(message.find("'bufferViews[1]' (1600 bytes at 48) reaches past buffer 0"),
              std::string::npos)
        << message;
    const std::string image = refusal(replaced(
        quad, R"("buffers":)", R"("images":[{"bufferView":9,"mimeType":"image/png"}],"buffers":)"));
    EXPECT_NE(image.find("'images[0].bufferView' names a buffer view that does not exist"),
              std::string::npos)
        << image;
}

} // namespace
} // namespace texel

namespace texel {
namespace {

// A node listed as the child of two nodes: refused, not drawn twice (nor, nested, 2^depth times).
TEST(GltfLoaderErrors, NodeWithTwoParents) {
    const std::string quad = quadGltf(4, {0, 1, 2, 0, 2, 3});
    const std::string dag = replaced(quad, R"("scenes":[{"nodes":[0]}],
 "nodes":[{"mesh":0}],)",
                                     R"("scenes":[{"nodes":[1,2]}],
 "nodes":[{"mesh":0},{"children":[0]},{"children":[0]}],)");
    EXPECT_NE(refusal(dag).find("node 0 has more than one parent"), std::string::npos)
        << refusal(dag);
}

} // namespace
} // namespace texel
