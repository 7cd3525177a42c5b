// glTF models on lavapipe (validation on), from Debian's assimp-testmodels (real files no one
// here wrote; the tests skip where the package is absent):
//  - BoxTextured as .gltf + files, as .gltf with data: URIs, as .glb and with a
//    pbrSpecularGlossiness material (ignored, with a note) renders the same image (Debian's
//    .gltf + files has another sampler: compared as a copy with the others' sampler, and as
//    shipped must differ);
//  - BoxTexcoords and TextureTransformTest (KHR_texture_transform): the texture coordinate the
//    GPU interpolates (shown by the uv-grid function texture put on it by the scene) equals a
//    CPU ray cast through the file's own triangles, node transforms and uv transforms
//    (gltf_reference.h, which does not use texel's loader);
//  - 2CylinderEngine (many nodes, nested matrices), rendered through the model-file scene
//    (`texel-render model.glb`'s camera): its silhouette matches the ray cast;
//  - the glTF Asset Generator's primitive modes (strips, fans, u8/u16/u32 indices) draw the
//    same square as the plain triangle list;
//  - Cameras.gltf with camera.gltf = 0: the file's camera frames the image.
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/conformance/gltf_reference.h"
#include "tests/conformance/mapping_raycast.h"
#include "tests/harness/gpu_test.h"

#include <filesystem>
#include <fstream>
#include <set>

namespace texel::test {
namespace {

const std::filesystem::path kModels = "/usr/share/assimp/models/glTF2";

#define SKIP_WITHOUT_MODELS()                                                                      \
    if (!std::filesystem::is_directory(kModels))                                                   \
    GTEST_SKIP() << kModels.string()                                                               \
                 << " is absent: install Debian's assimp-testmodels (tools/texel.sh does)"

class Gltf : public GpuTest {};

// `lit`: one directional light; otherwise none, so colours are ambient * texture exactly.
std::string modelScene(const std::filesystem::path& file, const std::string& material,
                       uint32_t size, bool lit = true) {
    return R"([camera]
position = [1.7, 1.4, 2.4]
target = [0.0, 0.0, 0.0]
fov = 40
)" + std::string(lit ? "[[light]]\ndirection = [-0.5, -1.0, -0.7]\n" : "") +
           R"(
[[mesh]]
file = ")" +
           file.string() + R"("
[mesh.material]
)" + material +
           R"(
[output]
width = )" +
           std::to_string(size) + "\nheight = " + std::to_string(size) +
           "\nbackground = [0.0, 0.0, 0.0]\n";
}

// Debian's plain BoxTextured-glTF differs from the Khronos original in one thing: its sampler is
// wrapS MIRRORED_REPEAT, wrapT CLAMP_TO_EDGE (the others REPEAT). A copy of it written here with
// REPEAT must render the others' image byte for byte; the file as shipped must not (its sampler
// is applied: the box's border texels filter against mirrored / clamped neighbours).
std::filesystem::path boxTexturedWithRepeat() {
    const std::filesystem::path from = kModels / "BoxTextured-glTF";
    const std::filesystem::path dir = testOutputDir() / "BoxTextured-repeat";
    std::filesystem::create_directories(dir);
    for (const char* f : {"BoxTextured0.bin", "CesiumLogoFlat.png"})
        std::filesystem::copy_file(from / f, dir / f,
                                   std::filesystem::copy_options::overwrite_existing);
    std::ifstream in(from / "BoxTextured.gltf");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (const char* mode : {"33648", "33071"}) {
        const size_t at = text.find(mode);
        EXPECT_NE(at, std::string::npos) << "the shipped sampler changed";
        if (at != std::string::npos) text.replace(at, 5, "10497");
    }
    std::ofstream(dir / "BoxTextured.gltf") << text;
    return dir / "BoxTextured.gltf";
}

TEST_F(Gltf, BoxTexturedPackagingsRenderTheSameImage) {
    SKIP_WITHOUT_MODELS();
    constexpr uint32_t kSize = 96;
    std::vector<ImageData> images;
    for (const std::filesystem::path& file :
         {kModels / "BoxTextured-glTF-Embedded/BoxTextured.gltf",
          kModels / "BoxTextured-glTF-Binary/BoxTextured.glb",
          // Its KHR_materials_pbrSpecularGlossiness is ignored (a note says so);
          // the core material it also has is the same as the others'.
          kModels / "BoxTextured-glTF-pbrSpecularGlossiness/BoxTextured.gltf",
          boxTexturedWithRepeat(), kModels / "BoxTextured-glTF/BoxTextured.gltf"}) {
        const Scene scene =
            loadSceneText(modelScene(file, "", kSize), file.filename().string(), kModels);
        if (file.string().find("Glossiness") != std::string::npos) {
            EXPECT_EQ(scene.notes.size(), 2u); // TANGENT generated; the extension ignored
            EXPECT_NE(scene.notes.back().find("KHR_materials_pbrSpecularGlossiness"),
                      std::string::npos);
        }
        FrameRenderer renderer(ctx(), allocator(), scene);
        images.push_back(renderer.render().display);
    }
    // The model covers a good part of the image, textured (not one flat colour).
    size_t covered = 0;
    std::set<uint32_t> colours;
    for (size_t p = 0; p < size_t(kSize) * kSize; ++p) {
        const uint8_t* px = images[0].data<uint8_t>() + p * 4;
        if (px[0] || px[1] || px[2]) ++covered;
        colours.insert(uint32_t(px[0]) << 16 | uint32_t(px[1]) << 8 | px[2]);
    }
    std::printf("[ measured ] BoxTextured: %zu of %u pixels covered, %zu colours\n", covered,
                kSize * kSize, colours.size());
    EXPECT_GT(covered, size_t(kSize) * kSize / 5);
    EXPECT_GT(colours.size(), 50u);
    const char* names[] = {"", ".glb", "pbrSpecularGlossiness", ".gltf + files, REPEAT",
                           ".gltf + files as shipped (MIRRORED_REPEAT, CLAMP_TO_EDGE)"};
    for (size_t i = 1; i < images.size(); ++i) {
        size_t differ = 0;
        for (size_t b = 0; b < images[0].bytes.size(); ++b)
            differ += images[i].bytes[b] != images[0].bytes[b];
        std::printf("[ measured ] %s vs embedded: %zu bytes differ\n", names[i], differ);
        if (i + 1 < images.size())
            EXPECT_EQ(differ, 0u) << names[i];
        else
            EXPECT_GT(differ, 0u) << "the shipped file's sampler was not applied";
    }
}

// The uv-grid function texture on `file` (sRGB bytes red = 40 + 200 u, green = 40 + 200 v of
// the uv's fraction, white lines at multiples of 1/8, a black diagonal in the first cell), unlit:
// the decoded uv at pixels away from grid lines, face edges and the silhouette must equal the ray
// cast's through the file's own triangles, node transforms, uv set and KHR_texture_transform
// (gltf_reference.h). `radius`: the neighbourhood (2 radius + 1 pixels a side) whose ray-cast uvs
// must all be within 0.04 of the pixel's (one face, no edge nearby).
void expectUvMatchesTheRayCast(Context& ctx, Allocator& allocator,
                               const std::filesystem::path& file, const std::string& camera,
                               uint32_t kSize, int radius, int minChecked) {
    std::string text =
        modelScene(file, "texture = \"uv-grid\"\nambient = 1.0\nspecular = 0.0", kSize, false);
    if (!camera.empty()) text = camera + text.substr(text.find("\n[[mesh]]"));
    const Scene scene = loadSceneText(text, file.stem().string(), kModels);
    FrameRenderer renderer(ctx, allocator, scene);
    const ImageData gpu = renderer.render().display;
    const GltfReference reference(file);
    // The reference is in the file's world space; the [[mesh]] adds no transform of its own.
    const MeshRaycaster caster(reference.world, glm::mat4(1.0f));

    double worst = 0;
    glm::uvec2 worstAt(0);
    glm::dvec2 worstUv(0), worstDecoded(0);
    int checked = 0, silhouette = 0;
    for (uint32_t y = 2; y + 2 < kSize; y += 3)
        for (uint32_t x = 2; x + 2 < kSize; x += 3) {
            const Hit h = caster.cast(pixelRay(scene.camera, kSize, kSize, x, y));
            const uint8_t* p = gpu.data<uint8_t>() + (size_t(y) * kSize + x) * 4;
            const bool lit = p[0] || p[1] || p[2];
            if (!h.hit) {
                silhouette += lit;
                continue;
            }
            // Away from grid lines, face edges and the silhouette: the block around the
            // pixel hits, with reference uvs all within one grid cell.
            bool clean = true;
            const int side = 2 * radius + 1;
            for (int k = 0; k < side * side && clean; ++k) {
                const Hit n = caster.cast(pixelRay(scene.camera, kSize, kSize,
                                                   x - radius + k % side, y - radius + k / side));
                clean = n.hit && glm::length(n.uv - h.uv) < 0.04;
            }
            const glm::dvec2 uv = h.uv - glm::floor(h.uv);
            const glm::dvec2 cell = uv * 8.0 - glm::floor(uv * 8.0);
            if (!clean || cell.x < 0.15 || cell.x > 0.9 || cell.y < 0.15 || cell.y > 0.9) continue;
            // The black diagonal of the first cell (|u - v| < 1/128 there).
            if (uv.x < 0.125 && uv.y < 0.125 && std::abs(uv.x - uv.y) < 0.03) continue;
            const glm::dvec2 decoded((p[0] - 40.0) / 200.0, (p[1] - 40.0) / 200.0);
            if (glm::length(decoded - uv) > worst) {
                worst = glm::length(decoded - uv);
                worstAt = glm::uvec2(x, y);
                worstUv = uv;
                worstDecoded = decoded;
            }
            ++checked;
        }
    std::printf("[ measured ] %s: |decoded uv - ray-cast uv| <= %.4f over %d pixels; "
                "%d lit pixels where the ray cast misses\n",
                file.filename().c_str(), worst, checked, silhouette);
    std::printf("[ measured ] worst at pixel (%u, %u): ray cast uv (%.3f, %.3f), decoded (%.3f, "
                "%.3f)\n",
                worstAt.x, worstAt.y, worstUv.x, worstUv.y, worstDecoded.x, worstDecoded.y);
    EXPECT_GT(checked, minChecked);
    // One sRGB byte is 1/200 of u; the 8-bit round trip stays within a few (as the mapping
    // orientation tests): 0.02. A flipped v or a wrong transform is off by ~0.1 to 1.
    EXPECT_LT(worst, 0.02);
    EXPECT_EQ(silhouette, 0);
}

TEST_F(Gltf, BoxTexcoordsUvMatchesTheRayCastThroughTheFilesTriangles) {
    SKIP_WITHOUT_MODELS();
    expectUvMatchesTheRayCast(ctx(), allocator(), kModels / "BoxTexcoords-glTF/boxTexcoords.gltf",
                              "", 128, 2, 150);
}

// Six quads with KHR_texture_transform offsets (u, v, both), a rotation of 22.5 degrees, a scale
// of 1.5 and all three, and small untransformed marker quads in front: seen from +z, each
// pixel's uv is the transformed one. The reference's rotation sense is the one the sample's own
// markers show (unit test TextureTransform.MatchesTheSampleModelsCorrectMarkers).
TEST_F(Gltf, TextureTransformTestUvMatchesTheRayCast) {
    SKIP_WITHOUT_MODELS();
    expectUvMatchesTheRayCast(ctx(), allocator(),
                              kModels / "textureTransform/TextureTransformTest.gltf",
                              "[camera]\nposition = [0.0, 0.0, 4.6]\ntarget = [0.0, 0.0, 0.0]\n"
                              "fov = 45\n",
                              256, 1, 300);
}

TEST_F(Gltf, TwoCylinderEngineSilhouetteMatchesTheRayCast) {
    SKIP_WITHOUT_MODELS();
    const std::filesystem::path file = kModels / "2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
    // The model-file scene (camera framing the bounds), flat white so coverage is unambiguous.
    const Scene scene = loadScene(
        file.string(), {"output.width=128", "output.height=96", "output.background=[0,0,0]",
                        "material.texture=white", "material.ambient=1.0", "material.specular=0.0"});
    FrameRenderer renderer(ctx(), allocator(), scene);
    const ImageData gpu = renderer.render().display;
    const GltfReference reference(file);
    const MeshRaycaster caster(reference.world, glm::mat4(1.0f));
    const uint32_t w = 128, h = 96;
    std::vector<uint8_t> want(size_t(w) * h), got(size_t(w) * h);
    size_t covered = 0;
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            want[y * w + x] = caster.cast(pixelRay(scene.camera, w, h, x, y)).hit;
            const uint8_t* p = gpu.data<uint8_t>() + (size_t(y) * w + x) * 4;
            got[y * w + x] = p[0] > 0 || p[1] > 0 || p[2] > 0;
            covered += want[y * w + x];
        }
    // A pixel may differ only on the reference silhouette (a neighbour of the other kind):
    // rasterization samples the pixel centre as the ray does, but float paths differ at edges.
    size_t differ = 0, inner = 0;
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            if (want[y * w + x] == got[y * w + x]) continue;
            ++differ;
            bool edge = false;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int nx = int(x) + dx, ny = int(y) + dy;
                    if (nx >= 0 && ny >= 0 && nx < int(w) && ny < int(h) &&
                        want[size_t(ny) * w + size_t(nx)] != want[y * w + x])
                        edge = true;
                }
            inner += !edge;
        }
    std::printf("[ measured ] 2CylinderEngine (%zu triangles): %zu of %zu covered pixels; %zu "
                "differ, %zu of them off the silhouette\n",
                reference.world.triangleCount(), covered, size_t(w) * h, differ, inner);
    EXPECT_GT(covered, size_t(w) * h / 12);
    EXPECT_EQ(inner, 0u);
    EXPECT_LT(differ, covered / 50 + 10);
}

// The glTF Asset Generator's Mesh_PrimitiveMode files draw one square as a triangle list,
// strip or fan, without indices or with u8/u16/u32 ones: each must cover exactly the pixels the
// plain triangle list covers, shaded alike (float rounding aside).
TEST_F(Gltf, PrimitiveModesDrawTheSameSquare) {
    SKIP_WITHOUT_MODELS();
    const std::filesystem::path dir = kModels / "glTF-Asset-Generator/Mesh_PrimitiveMode";
    auto render = [&](const char* n) {
        const std::string file =
            (dir / ("Mesh_PrimitiveMode_" + std::string(n) + ".gltf")).string();
        const Scene scene =
            loadScene(file, {"output.width=64", "output.height=64", "output.background=[0,0,0]"});
        FrameRenderer renderer(ctx(), allocator(), scene);
        return renderer.render().display;
    };
    // 06: triangles; 04, 05: strip, fan; 13, 14, 15: triangles with u32, u8, u16 indices;
    // 11, 12: indexed strip, fan.
    const ImageData list = render("06");
    size_t covered = 0;
    for (size_t p = 0; p < size_t(64) * 64; ++p)
        covered += list.data<uint8_t>()[p * 4] > 0;
    EXPECT_GT(covered, 400u);
    for (const char* n : {"04", "05", "11", "12", "13", "14", "15"}) {
        const ImageData other = render(n);
        size_t coverageDiffers = 0;
        int worst = 0;
        for (size_t p = 0; p < size_t(64) * 64; ++p) {
            const uint8_t* a = list.data<uint8_t>() + p * 4;
            const uint8_t* b = other.data<uint8_t>() + p * 4;
            coverageDiffers += (a[0] > 0) != (b[0] > 0);
            for (int c = 0; c < 3; ++c)
                worst = std::max(worst, std::abs(int(a[c]) - int(b[c])));
        }
        std::printf("[ measured ] Mesh_PrimitiveMode_%s vs _06 (triangle list): %zu of %zu "
                    "covered pixels differ in coverage, colours within %d\n",
                    n, coverageDiffers, covered, worst);
        EXPECT_EQ(coverageDiffers, 0u) << n;
        EXPECT_LE(worst, 2) << n;
    }
}

// The Khronos "Cameras" sample: a square turned -45 degrees about x and a perspective camera
// (yfov 0.7 rad) at (0.5, 0.5, 3) looking down -z. With camera.gltf = 0 the frame must be that
// camera's: the silhouette matches the ray cast from the camera written here from the file's
// numbers (not from texel's conversion), and the camera fields equal them.
TEST_F(Gltf, FileCameraFramesTheSquareAsTheRayCastFromItsNumbers) {
    SKIP_WITHOUT_MODELS();
    const std::filesystem::path file = kModels / "cameras/Cameras.gltf";
    const Scene scene = loadScene(file.string(), {"camera.gltf=0", "output.width=96",
                                                  "output.height=96", "output.background=[0,0,0]",
                                                  "material.ambient=1.0", "material.specular=0.0"});
    Camera want;
    want.position = glm::vec3(0.5f, 0.5f, 3.0f);
    want.target = glm::vec3(0.5f, 0.5f, 2.0f);
    want.fov = glm::degrees(0.7f);
    EXPECT_LT(glm::length(scene.camera.position - want.position), 1e-5f);
    EXPECT_LT(glm::length(scene.camera.target - want.target), 1e-5f);
    EXPECT_LT(glm::length(scene.camera.up - glm::vec3(0, 1, 0)), 1e-5f);
    EXPECT_NEAR(scene.camera.fov, want.fov, 1e-4f);
    EXPECT_FLOAT_EQ(scene.camera.near, 0.01f);
    EXPECT_FLOAT_EQ(scene.camera.far, 100.0f);
    FrameRenderer renderer(ctx(), allocator(), scene);
    const ImageData gpu = renderer.render().display;
    const GltfReference reference(file);
    const MeshRaycaster caster(reference.world, glm::mat4(1.0f));
    size_t covered = 0, differ = 0;
    for (uint32_t y = 0; y < 96; ++y)
        for (uint32_t x = 0; x < 96; ++x) {
            const bool hit = caster.cast(pixelRay(want, 96, 96, x, y)).hit;
            const uint8_t* p = gpu.data<uint8_t>() + (size_t(y) * 96 + x) * 4;
            covered += hit;
            differ += hit != (p[0] > 0 || p[1] > 0 || p[2] > 0);
        }
    std::printf("[ measured ] Cameras.gltf camera 0: %zu pixels covered, %zu differ from the ray "
                "cast\n",
                covered, differ);
    EXPECT_GT(covered, 500u);
    // Only pixels whose centre is within float noise of an edge can differ.
    EXPECT_LE(differ, 4u);
}

} // namespace
} // namespace texel::test
