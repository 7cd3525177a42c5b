// glTF sampler wrap modes on lavapipe (validation on): a quad written here whose uv runs from
// -1 to 2 on both axes, textured with a 2x2 image (red, green / blue, yellow) through a NEAREST
// sampler with (wrapS, wrapT) = (MIRRORED_REPEAT, CLAMP_TO_EDGE), (CLAMP_TO_EDGE, REPEAT),
// (REPEAT, MIRRORED_REPEAT). Unlit (ambient 1, no light), so each pixel is exactly one texel's
// colour; the reference casts each pixel's ray to the quad's plane and wraps the uv there as
// the Vulkan spec defines the three modes (with u and v different, the sampler's two axes are
// seen to be set separately).
#include "engine/io/save_image.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/conformance/camera_rays.h"
#include "tests/harness/gpu_test.h"

#include <cmath>
#include <fstream>

namespace texel::test {
namespace {

constexpr uint32_t kSize = 96;
constexpr int kRepeat = 10497, kMirror = 33648, kClamp = 33071;
const glm::u8vec3 kTexels[2][2] = {{{255, 0, 0}, {0, 255, 0}}, {{0, 0, 255}, {255, 255, 0}}};

template <class T> void put(std::string& buf, std::initializer_list<T> values) {
    for (T v : values)
        buf.append(reinterpret_cast<const char*>(&v), sizeof v);
}

std::filesystem::path writeQuad(const std::string& name, int wrapS, int wrapT) {
    const std::filesystem::path dir = testOutputDir() / name;
    std::filesystem::create_directories(dir);
    ImageData image = ImageData::make(2, 2, 4, PixelType::U8, ColorSpace::SRGB);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x) {
            uint8_t* p = image.data<uint8_t>() + (y * 2 + x) * 4;
            p[0] = kTexels[y][x].x, p[1] = kTexels[y][x].y, p[2] = kTexels[y][x].z, p[3] = 255;
        }
    saveImage(dir / "texels.png", image);
    std::string bin;
    put<float>(bin, {-1, 1, 0, 1, 1, 0, 1, -1, 0, -1, -1, 0}); // 0: positions, 48 bytes
    put<float>(bin, {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1});     // 48: normals
    put<float>(bin, {-1, -1, 2, -1, 2, 2, -1, 2});             // 96: uvs, 32 bytes
    put<uint16_t>(bin, {0, 3, 2, 0, 2, 1});                    // 128: indices, 12
    std::ofstream(dir / "quad.bin", std::ios::binary) << bin;
    std::ofstream(dir / "quad.gltf")
        << R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
 "meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1,"TEXCOORD_0":2},"indices":3,"material":0}]}],
 "materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}],
 "textures":[{"source":0,"sampler":0}],"images":[{"uri":"texels.png"}],
 "samplers":[{"magFilter":9728,"minFilter":9728,"wrapS":)"
        << wrapS << R"(,"wrapT":)" << wrapT << R"(}],
 "buffers":[{"uri":"quad.bin","byteLength":140}],
 "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":48},
   {"buffer":0,"byteOffset":96,"byteLength":32},{"buffer":0,"byteOffset":128,"byteLength":12}],
 "accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[-1,-1,0],"max":[1,1,0]},
   {"bufferView":1,"componentType":5126,"count":4,"type":"VEC3"},
   {"bufferView":2,"componentType":5126,"count":4,"type":"VEC2"},
   {"bufferView":3,"componentType":5123,"count":6,"type":"SCALAR"}]})";
    return dir / "quad.gltf";
}

// The wrapped coordinate in [0, 1] (Vulkan spec, "Wrapping Operation", on the normalized
// coordinate; NEAREST then takes texel floor(2 s), the last one at s = 1).
double wrap(int mode, double s) {
    if (mode == kRepeat) return s - std::floor(s);
    if (mode == kClamp) return std::clamp(s, 0.0, 1.0);
    const double m = s - 2.0 * std::floor(s / 2.0); // mirrored: period 2
    return m <= 1.0 ? m : 2.0 - m;
}

class GltfSamplers : public GpuTest {};

TEST_F(GltfSamplers, WrapModesPutTheTexelsTheVulkanRulesSay) {
    const char* names[] = {"repeat", "mirror", "clamp"};
    auto nameOf = [&](int m) { return names[m == kRepeat ? 0 : m == kMirror ? 1 : 2]; };
    for (auto [s, t] :
         {std::pair{kMirror, kClamp}, std::pair{kClamp, kRepeat}, std::pair{kRepeat, kMirror}}) {
        const std::string name = std::string("gltf_wrap_") + nameOf(s) + "_" + nameOf(t);
        SCOPED_TRACE(name);
        const Scene scene = loadSceneText(R"([camera]
position = [0.0, 0.0, 3.0]
target = [0.0, 0.0, 0.0]
fov = 45
[[mesh]]
file = ")" + writeQuad(name, s, t).string() + R"("
[mesh.material]
ambient = 1.0
specular = 0.0
[output]
width = 96
height = 96
background = [0.0, 0.0, 0.0]
)",
                                          name, testOutputDir());
        ASSERT_EQ(scene.meshes.at(0).material.filter, "nearest");
        FrameRenderer renderer(ctx(), allocator(), scene);
        const ImageData gpu = renderer.render().display;
        int checked = 0, wrong = 0;
        for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = 0; x < kSize; ++x) {
                const Ray r = pixelRay(scene.camera, kSize, kSize, x, y);
                const glm::dvec3 p = glm::dvec3(r.origin) -
                                     double(r.origin.z / r.direction.z) * glm::dvec3(r.direction);
                if (std::abs(p.x) > 0.95 || std::abs(p.y) > 0.95) continue;
                const glm::dvec2 uv(-1.0 + 1.5 * (p.x + 1.0), -1.0 + 1.5 * (1.0 - p.y));
                const glm::dvec2 w(wrap(s, uv.x), wrap(t, uv.y));
                // Away from texel boundaries: of the uv (its integers and halves, where a wrap
                // mode turns) and of the wrapped coordinate (the texels' border at 0.5); a
                // pixel is 0.04 of a uv unit here.
                auto nearHalf = [](double c) {
                    return std::abs(c * 2.0 - std::round(c * 2.0)) < 0.12;
                };
                if (nearHalf(uv.x) || nearHalf(uv.y) || std::abs(w.x - 0.5) < 0.06 ||
                    std::abs(w.y - 0.5) < 0.06)
                    continue;
                const int ix = std::min(int(w.x * 2.0), 1), iy = std::min(int(w.y * 2.0), 1);
                const glm::u8vec3 want = kTexels[iy][ix];
                const uint8_t* px = gpu.data<uint8_t>() + (size_t(y) * kSize + x) * 4;
                ++checked;
                wrong += glm::u8vec3(px[0], px[1], px[2]) != want;
            }
        std::printf("[ measured ] %s: %d of %d pixels off the texel the wrap modes give\n",
                    name.c_str(), wrong, checked);
        EXPECT_GT(checked, 2000);
        EXPECT_EQ(wrong, 0);
    }
}

} // namespace
} // namespace texel::test
