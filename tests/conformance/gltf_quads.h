#pragma once
// Small glTF files the glTF material tests write themselves: axis-aligned squares facing +Z
// (counter-clockwise seen from +Z), each a node with its own mesh and material, uv (0, 0) at the
// top-left corner and (1, 1) at the bottom-right (or the QuadSpec's uv0, uv1), and images saved as
// PNG next to the file. The CPU references read the same numbers from the QuadSpec, not from the
// loader.
#include "engine/core/image_data.h"
#include "engine/io/save_image.h"
#include "tests/harness/gpu_test.h"

#include <glm/glm.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace texel::test {

struct QuadSpec {
    float half = 1;                 // half the side
    float z = 0;                    // the plane z = this (before the node's scale)
    glm::vec3 scale{1};             // the node's scale
    std::string material;           // the material's JSON object, textures named by index
    glm::vec2 uv0{0, 0}, uv1{1, 1}; // the uv at the top-left and bottom-right corners
};

struct QuadImage {
    uint32_t width = 1, height = 1;
    std::vector<glm::u8vec4> texels; // row-major, top row first
    int sampler = 0;                 // the texture's sampler (0: NEAREST, REPEAT)
    // Non-zero: the texture gets a NEAREST sampler of its own with these glTF wrap modes
    // (10497 REPEAT, 33648 MIRRORED_REPEAT, 33071 CLAMP_TO_EDGE) instead of `sampler`.
    int wrapS = 0, wrapT = 0;
};

template <class T> void appendBytes(std::string& buf, std::initializer_list<T> values) {
    for (T v : values)
        buf.append(reinterpret_cast<const char*>(&v), sizeof v);
}

// Writes DIR/NAME.gltf (+ .bin and PNGs) of `quads` in node order, with `images` as textures 0..
inline std::filesystem::path writeQuads(const std::string& name, const std::vector<QuadSpec>& quads,
                                        const std::vector<QuadImage>& images = {}) {
    const std::filesystem::path dir = testOutputDir() / name;
    std::filesystem::create_directories(dir);
    std::string bin, views, accessors, meshes, nodes, materials, textures, imageList;
    // Samplers 0 and 1 are always there; an image with wrap modes of its own adds one.
    std::string samplers = R"({"magFilter":9728,"minFilter":9728},)"
                           R"({"magFilter":9728,"minFilter":9728,"wrapS":33071,"wrapT":33648})";
    int samplerCount = 2;
    auto view = [&](size_t offset, size_t length) {
        views += std::string(views.empty() ? "" : ",") + R"({"buffer":0,"byteOffset":)" +
                 std::to_string(offset) + R"(,"byteLength":)" + std::to_string(length) + "}";
    };
    for (size_t q = 0; q < quads.size(); ++q) {
        const QuadSpec& s = quads[q];
        const float h = s.half, z = s.z;
        const size_t base = bin.size();
        appendBytes<float>(bin, {-h, h, z, h, h, z, h, -h, z, -h, -h, z});
        appendBytes<float>(bin, {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1});
        appendBytes<float>(
            bin, {s.uv0.x, s.uv0.y, s.uv1.x, s.uv0.y, s.uv1.x, s.uv1.y, s.uv0.x, s.uv1.y});
        appendBytes<uint16_t>(bin, {0, 3, 2, 0, 2, 1});
        bin.append(4, '\0'); // 4-byte alignment of the next quad
        view(base, 48);
        view(base + 48, 48);
        view(base + 96, 32);
        view(base + 128, 12);
        const std::string a = std::to_string(4 * q);
        const std::string hs = std::to_string(h), zs = std::to_string(z);
        accessors +=
            std::string(accessors.empty() ? "" : ",") + R"({"bufferView":)" + a +
            R"(,"componentType":5126,"count":4,"type":"VEC3","min":[-)" + hs + ",-" + hs + "," +
            zs + "],\"max\":[" + hs + "," + hs + "," + zs + "]}," + R"({"bufferView":)" +
            std::to_string(4 * q + 1) + R"(,"componentType":5126,"count":4,"type":"VEC3"},)" +
            R"({"bufferView":)" + std::to_string(4 * q + 2) +
            R"(,"componentType":5126,"count":4,"type":"VEC2"},)" + R"({"bufferView":)" +
            std::to_string(4 * q + 3) + R"(,"componentType":5123,"count":6,"type":"SCALAR"})";
        meshes += std::string(meshes.empty() ? "" : ",") +
                  R"({"primitives":[{"attributes":{"POSITION":)" + a + R"(,"NORMAL":)" +
                  std::to_string(4 * q + 1) + R"(,"TEXCOORD_0":)" + std::to_string(4 * q + 2) +
                  R"(},"indices":)" + std::to_string(4 * q + 3) + R"(,"material":)" +
                  std::to_string(q) + "}]}";
        nodes += std::string(nodes.empty() ? "" : ",") + R"({"mesh":)" + std::to_string(q) +
                 R"(,"scale":[)" + std::to_string(s.scale.x) + "," + std::to_string(s.scale.y) +
                 "," + std::to_string(s.scale.z) + "]}";
        materials += std::string(materials.empty() ? "" : ",") + s.material;
    }
    for (size_t i = 0; i < images.size(); ++i) {
        const QuadImage& im = images[i];
        ImageData data = ImageData::make(im.width, im.height, 4, PixelType::U8, ColorSpace::SRGB);
        for (size_t t = 0; t < im.texels.size(); ++t)
            for (int c = 0; c < 4; ++c)
                data.data<uint8_t>()[t * 4 + size_t(c)] = im.texels[t][c];
        const std::string file = "image" + std::to_string(i) + ".png";
        saveImage(dir / file, data);
        int sampler = im.sampler;
        if (im.wrapS != 0) {
            samplers += R"(,{"magFilter":9728,"minFilter":9728,"wrapS":)" +
                        std::to_string(im.wrapS) + R"(,"wrapT":)" + std::to_string(im.wrapT) + "}";
            sampler = samplerCount++;
        }
        textures += std::string(textures.empty() ? "" : ",") + R"({"source":)" + std::to_string(i) +
                    R"(,"sampler":)" + std::to_string(sampler) + "}";
        imageList += std::string(imageList.empty() ? "" : ",") + R"({"uri":")" + file + "\"}";
    }
    std::string sceneNodes;
    for (size_t q = 0; q < quads.size(); ++q)
        sceneNodes += (q ? "," : "") + std::to_string(q);
    std::ofstream(dir / (name + ".bin"), std::ios::binary) << bin;
    std::ofstream out(dir / (name + ".gltf"));
    out << R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[)" << sceneNodes
        << R"(]}],"nodes":[)" << nodes << R"(],"meshes":[)" << meshes << R"(],"materials":[)"
        << materials << "]";
    if (!images.empty())
        out << R"(,"textures":[)" << textures << R"(],"images":[)" << imageList
            << R"(],"samplers":[)" << samplers << "]";
    out << R"(,"buffers":[{"uri":")" << name << R"(.bin","byteLength":)" << bin.size()
        << R"(}],"bufferViews":[)" << views << R"(],"accessors":[)" << accessors << "]}";
    return dir / (name + ".gltf");
}

} // namespace texel::test
