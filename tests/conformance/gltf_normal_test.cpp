// A glTF normalTexture drawn by the normal technique: a quad written here (.gltf + .bin + PNG)
// with one tangent-space normal everywhere, under a node turned 90 degrees about z. The normal
// the GPU shows (normal_view = "normals") must be the glTF convention's
// n = normalize(s x T + s y B + z N), B = w (N x T) up the image (glTF 2.0 spec 3.9.3, "+Y is
// up"), s the normalTexture's scale -- with the file's TANGENT and with tangents texel
// generates when the file has none. A flipped bitangent sign turns it by 31 degrees (measured).
#include "engine/io/save_image.h"
#include "engine/scene/scene_loader.h"
#include "tests/conformance/frame_readback.h"
#include "tests/conformance/plane_normals.h"
#include "tests/harness/gpu_test.h"

#include <glm/gtc/quaternion.hpp>

#include <cstring>
#include <fstream>

namespace texel::test {
namespace {

constexpr uint32_t kSize = 64;
const glm::u8vec3 kMapTexel(200, 160, 220); // the tangent-space normal, rgb = n * 0.5 + 0.5

template <class T> void put(std::string& buf, std::initializer_list<T> values) {
    for (T v : values)
        buf.append(reinterpret_cast<const char*>(&v), sizeof v);
}

// The quad's folder: quad.gltf, quad.bin, normal.png. Positions (+-1, +-1, 0) facing +z, u
// along +x, v down the image along -y; TANGENT (1, 0, 0, +1) when `tangents`.
std::filesystem::path writeQuad(const std::string& name, bool tangents, float scale) {
    const std::filesystem::path dir = testOutputDir() / name;
    std::filesystem::create_directories(dir);
    ImageData map = ImageData::make(4, 4, 4, PixelType::U8, ColorSpace::Linear);
    for (uint32_t t = 0; t < 16; ++t) {
        uint8_t* p = map.data<uint8_t>() + t * 4;
        p[0] = kMapTexel.x, p[1] = kMapTexel.y, p[2] = kMapTexel.z, p[3] = 255;
    }
    saveImage(dir / "normal.png", map);
    std::string bin;
    put<float>(bin, {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0});         // 0: positions, 48 bytes
    put<float>(bin, {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1});             // 48: normals
    put<float>(bin, {0, 1, 1, 1, 1, 0, 0, 0});                         // 96: uvs, 32 bytes
    put<float>(bin, {1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1}); // 128: tangents, 64
    put<uint16_t>(bin, {0, 1, 2, 0, 2, 3});                            // 192: indices, 12
    std::ofstream(dir / "quad.bin", std::ios::binary) << bin;
    const float s = std::sqrt(0.5f); // 90 degrees about z: (0, 0, sin 45, cos 45)
    std::ofstream(dir / "quad.gltf") << R"({"asset":{"version":"2.0"},"scene":0,
 "scenes":[{"nodes":[0]}],
 "nodes":[{"mesh":0,"rotation":[0,0,)"
                                     << s << "," << s << R"(]}],
 "meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1,"TEXCOORD_0":2)"
                                     << (tangents ? R"(,"TANGENT":3)" : "") << R"(},
   "indices":4,"material":0}]}],
 "materials":[{"normalTexture":{"index":0,"scale":)"
                                     << scale << R"(}}],
 "textures":[{"source":0}],"images":[{"uri":"normal.png"}],
 "buffers":[{"uri":"quad.bin","byteLength":204}],
 "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":48},
   {"buffer":0,"byteOffset":96,"byteLength":32},{"buffer":0,"byteOffset":128,"byteLength":64},
   {"buffer":0,"byteOffset":192,"byteLength":12}],
 "accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[-1,-1,0],"max":[1,1,0]},
   {"bufferView":1,"componentType":5126,"count":4,"type":"VEC3"},
   {"bufferView":2,"componentType":5126,"count":4,"type":"VEC2"},
   {"bufferView":3,"componentType":5126,"count":4,"type":"VEC4"},
   {"bufferView":4,"componentType":5123,"count":6,"type":"SCALAR"}]})";
    return dir / "quad.gltf";
}

class GltfNormal : public GpuTest {};

TEST_F(GltfNormal, NormalTextureFollowsTheGltfTangentFrameAndScale) {
    for (auto [tangents, scale] :
         {std::pair{true, 1.0f}, std::pair{false, 1.0f}, std::pair{true, 0.5f}}) {
        const std::string name = std::string("gltf_normal_") + (tangents ? "file" : "generated") +
                                 "_" + std::to_string(int(scale * 10));
        SCOPED_TRACE(name);
        const std::filesystem::path file = writeQuad(name, tangents, scale);
        const Scene scene = loadSceneText(R"(technique = "normal"
[camera]
position = [0.0, 0.0, 3.0]
target = [0.0, 0.0, 0.0]
[[mesh]]
file = ")" + file.string() + R"("
[mesh.material]
normal_view = "normals"
[output]
width = 64
height = 64
)",
                                          name, testOutputDir());
        const ImageData hdr = renderHdr(ctx(), allocator(), scene);
        // The reference: the map's texel decoded, scaled, put in the glTF frame turned by the
        // node (T = +x -> +y, B = N x T = +y -> -x, N = +z).
        const glm::dvec3 ts = glm::dvec3(kMapTexel) / 255.0 * 2.0 - 1.0;
        const glm::dvec3 scaled = glm::normalize(glm::dvec3(ts.x * scale, ts.y * scale, ts.z));
        const glm::dvec3 T(0, 1, 0), B(-1, 0, 0), N(0, 0, 1);
        const glm::dvec3 want = glm::normalize(scaled.x * T + scaled.y * B + scaled.z * N);
        ErrorStats err;
        for (uint32_t y = 8; y < kSize - 8; ++y)
            for (uint32_t x = 8; x < kSize - 8; ++x)
                if (const std::optional<glm::dvec3> got = gpuNormal(hdr, x, y))
                    err.add(degreesBetween(*got, want));
        std::printf("[ measured ] %s: %llu pixels, normal within %.3f deg of the glTF frame's "
                    "(mean %.3f)\n",
                    name.c_str(), (unsigned long long)err.pixels, err.max, err.mean());
        EXPECT_GT(err.pixels, 1500u);
        // The map is one 8-bit texel (its rgb exact), filtered to itself; the rest is float
        // interpolation and the half-float target: well under a degree.
        EXPECT_LT(err.max, 1.0);
    }
}

} // namespace
} // namespace texel::test
