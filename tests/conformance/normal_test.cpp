// technique = "normal" (tangent-space normal mapping) against CPU references written from the
// documented conventions (docs/scene.md, "normal"), not from the shaders. The plane's exact
// normal of F = height_scale * h comes from bump_reference.h (central differences of the
// documented h and P in double precision); the normal maps written here encode it with the
// documented frame (T = +u = +x, B = +v = +z on the plane, N = +y) and green convention:
//  - a given normal-map file of an analytic field, and `derived` from the same function: the
//    GPU normals match the exact normals within a stated angle;
//  - bump of a height image, the normal map derived from that image, and a file of the exact
//    normals: the three agree pairwise on the same plane;
//  - green: the opengl file read as directx (and vice versa) does NOT match; it matches the
//    reference with the bitangent component flipped;
//  - the derive compute pass read back equals the CPU's central differences of the same height
//    image (and of a built-in function) within one 8-bit step.
#include "engine/io/color.h"
#include "engine/io/save_image.h"
#include "engine/render/upload.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/conformance/bump_reference.h"
#include "tests/conformance/camera_rays.h"
#include "tests/conformance/plane_normals.h"
#include "tests/harness/gpu_test.h"

#include <cstdio>
#include <functional>
#include <optional>
#include <string>

namespace texel::test {
namespace {

class Normal : public GpuTest {};

constexpr uint32_t kSize = 128;
constexpr double kHalf = 1.5; // the plane's scale in x and z

// A 2x2 plane scaled 1.5 in x, z seen from above, white, one directional light, no ambient or
// specular; `material` adds the technique's keys.
std::string planeScene(const std::string& technique, const std::string& material,
                       const std::string& uvScale = "1.0, 1.0") {
    return R"(
technique = ")" +
           technique +
           R"("
[camera]
position = [0.0, 3.2, 2.4]
target = [0.0, 0.0, 0.0]
fov = 45
[[light]]
type = "directional"
direction = [-0.5, -1.0, -0.3]
[[mesh]]
shape = "plane"
scale = [1.5, 1.0, 1.5]
[mesh.material]
texture = "white"
ambient = 0.0
specular = 0.0
uv_scale = [)" +
           uvScale + R"(]
)" + material +
           R"(
[output]
width = 128
height = 128
background = [0.0, 0.0, 0.0]
)";
}

std::optional<glm::dvec2> planeUV(const Camera& camera, uint32_t x, uint32_t y) {
    return test::planeUV(camera, kSize, x, y, kHalf);
}

// Object -> world normal under the plane's scale (the inverse transpose).
glm::dvec3 toWorld(glm::dvec3 n) {
    return test::toWorld(n, glm::dvec3(kHalf, 1.0, kHalf));
}

// The documented encoding of an object-space normal of the plane (T = +x along u, B = +z along
// v, N = +y) as a tangent-space normal map texel: r = T component, b = N component, green = the
// component up the image (-v) for opengl, down it (+v) for directx.
glm::u8vec3 encodePlaneNormal(glm::dvec3 n, bool directx) {
    const glm::dvec3 t(n.x, directx ? n.z : -n.z, n.y);
    auto byte = [](double c) {
        return uint8_t(std::lround(std::clamp(c * 0.5 + 0.5, 0.0, 1.0) * 255));
    };
    return {byte(t.x), byte(t.y), byte(t.z)};
}

// A normal-map file of the field's exact normals at the texel centres of one tile: texel (i, j)
// is s = ((i + 1/2) / n, (j + 1/2) / n), j = 0 the top row (v = 0).
std::filesystem::path writeNormalMap(const bump::HeightField& field, uint32_t n, bool directx,
                                     const std::string& name) {
    ImageData image = ImageData::make(n, n, 4, PixelType::U8, ColorSpace::Linear);
    for (uint32_t j = 0; j < n; ++j)
        for (uint32_t i = 0; i < n; ++i) {
            const glm::dvec2 s((i + 0.5) / n, (j + 0.5) / n);
            const glm::dvec3 exact = bump::normalsAt(bump::plane(), field, s / field.uvScale).exact;
            const glm::u8vec3 c = encodePlaneNormal(exact, directx);
            uint8_t* p = image.data<uint8_t>() + (j * n + i) * 4;
            p[0] = c.x, p[1] = c.y, p[2] = c.z, p[3] = 255;
        }
    const std::filesystem::path file = testOutputDir() / (name + ".png");
    saveImage(file, image);
    return file;
}

// A height image of the field's h at the texel centres (float EXR: exact values).
std::filesystem::path writeHeightImage(const std::string& function, uint32_t w, uint32_t h,
                                       const std::string& name) {
    ImageData image = ImageData::make(w, h, 1, PixelType::F32, ColorSpace::Linear);
    for (uint32_t j = 0; j < h; ++j)
        for (uint32_t i = 0; i < w; ++i)
            image.data<float>()[j * w + i] =
                float(bump::height(function, glm::dvec2((i + 0.5) / w, (j + 0.5) / h)));
    const std::filesystem::path file = testOutputDir() / (name + ".exr");
    saveImage(file, image);
    return file;
}

// Angles between the GPU's normals and `want(uv)` over the plane's pixels.
template <class Want>
ErrorStats compare(const Scene& scene, const ImageData& hdr, Want want, uint64_t* missing = nullptr) {
    ErrorStats s;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const std::optional<glm::dvec2> uv = planeUV(scene.camera, x, y);
            if (!uv) continue;
            const std::optional<glm::dvec3> got = gpuNormal(hdr, x, y);
            if (!got) {
                if (missing) ++*missing;
                continue;
            }
            s.add(degreesBetween(*got, want(*uv)));
        }
    return s;
}

// Angles between two renders' normals over the plane's pixels.
ErrorStats compareRenders(const Scene& scene, const ImageData& a, const ImageData& b) {
    ErrorStats s;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            if (!planeUV(scene.camera, x, y)) continue;
            const std::optional<glm::dvec3> na = gpuNormal(a, x, y), nb = gpuNormal(b, x, y);
            if (na && nb) s.add(degreesBetween(*na, *nb));
        }
    return s;
}

const bump::HeightField kSine{"sine", {1.0, 1.0}, 0.3, 0.0}; // tilts up to ~25 deg

TEST_F(Normal, GivenAndDerivedMapsOfAnalyticFieldMatchExactNormals) {
    const std::filesystem::path file = writeNormalMap(kSine, 64, false, "normal_sine_opengl");
    struct Case {
        const char* what;
        std::string material;
        double maxDeg, meanDeg;
    } cases[] = {
        // 8-bit texels (up to ~0.3 deg each) of a 64-texel tile, bilinear between them, magnified
        // (~100 pixels per tile: level 0).
        {"file 64x64 (opengl)", "normal_map = \"" + file.string() + "\"\nnormal_green = \"opengl\"",
         1.5, 0.5},
        // The function's exact gradient at 256^2 texel centres, 8-bit, minified ~2.5x (level
        // ~1.3: box-averaged normals, renormalized).
        {"derived from sine (256x256)", "normal_map = \"derived\"\nheight = \"sine\"", 1.5, 0.5},
    };
    for (const Case& c : cases) {
        const Scene scene = loadSceneText(
            planeScene("normal", c.material + "\nheight_scale = 0.3\nnormal_view = \"normals\""),
            "normal_plane", testOutputDir());
        const ImageData hdr = renderHdr(ctx(), allocator(), scene);
        uint64_t missing = 0;
        const ErrorStats angle = compare(
            scene, hdr,
            [](glm::dvec2 uv) { return toWorld(bump::normalsAt(bump::plane(), kSine, uv).exact); },
            &missing);
        const ErrorStats tilt = compare(scene, hdr, [](glm::dvec2) { return glm::dvec3(0, 1, 0); });
        std::printf("[ measured ] normal plane, %s, %llu pixels: angle to the exact normal max "
                    "%.3f deg, mean %.4f deg (the normals tilt %.2f deg on average)\n",
                    c.what, (unsigned long long)angle.pixels, angle.max, angle.mean(), tilt.mean());
        EXPECT_EQ(missing, 0u) << c.what;
        EXPECT_GT(angle.pixels, 5000u) << c.what;
        EXPECT_GT(tilt.mean(), 5.0) << c.what; // the field is not nearly flat
        EXPECT_LT(angle.max, c.maxDeg) << c.what;
        EXPECT_LT(angle.mean(), c.meanDeg) << c.what;
    }
}

// A mesh without an analytic frame: the cube's top face (u along +X, v along +Z, side 2, like
// the plane) goes through the interpolated tangent frame (T, w N x T), so the same file must
// shade it like the plane.
TEST_F(Normal, CubeTopFaceFromTangentFrameMatchesExactNormals) {
    const std::filesystem::path file = writeNormalMap(kSine, 64, false, "normal_cube_opengl");
    std::string text =
        planeScene("normal", "normal_map = \"" + file.string() + "\"\nnormal_view = \"normals\"");
    text.replace(text.find("shape = \"plane\""), 15, "shape = \"cube\" ");
    text.replace(text.find("scale = [1.5, 1.0, 1.5]"), 23, "scale = [1.5, 0.5, 1.5]");
    const Scene scene = loadSceneText(text, "normal_cube", testOutputDir());
    const ImageData hdr = renderHdr(ctx(), allocator(), scene);
    const double top = 0.5;
    ErrorStats angle;
    uint64_t missing = 0;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const Ray r = pixelRay(scene.camera, kSize, kSize, x, y);
            const double t = (top - double(r.origin.y)) / double(r.direction.y);
            const glm::dvec3 p = glm::dvec3(r.origin) + t * glm::dvec3(r.direction);
            if (t <= 0 || std::abs(p.x) > 0.98 * kHalf || std::abs(p.z) > 0.98 * kHalf) continue;
            const glm::dvec2 uv(p.x / kHalf * 0.5 + 0.5, p.z / kHalf * 0.5 + 0.5);
            const std::optional<glm::dvec3> got = gpuNormal(hdr, x, y);
            if (!got) {
                ++missing;
                continue;
            }
            const glm::dvec3 n = bump::normalsAt(bump::plane(), kSine, uv).exact;
            angle.add(degreesBetween(*got, glm::normalize(n / glm::dvec3(kHalf, top, kHalf))));
        }
    std::printf("[ measured ] normal cube top face (tangent frame), %llu pixels: angle to the "
                "exact normal max %.3f deg, mean %.4f deg\n",
                (unsigned long long)angle.pixels, angle.max, angle.mean());
    EXPECT_EQ(missing, 0u);
    EXPECT_GT(angle.pixels, 3000u);
    EXPECT_LT(angle.max, 1.5);
    EXPECT_LT(angle.mean(), 0.5);
}

// The lecture's three ways on one surface: bump of a height image, the normal map derived from
// that image by the compute pass, and a given normal map (a file of the exact normals).
TEST_F(Normal, BumpDerivedAndGivenMapsAgreeOnTheSamePlane) {
    const std::filesystem::path height = writeHeightImage("sine", 64, 64, "normal_sine_height");
    const std::filesystem::path given = writeNormalMap(kSine, 64, false, "normal_sine_given");
    const std::string keys = "height = \"" + height.string() + "\"\nheight_scale = 0.3\n";
    const Scene bumpScene = loadSceneText(planeScene("bump", keys + "bump_view = \"normals\""),
                                          "normal_three", testOutputDir());
    const Scene derivedScene = loadSceneText(
        planeScene("normal", keys + "normal_view = \"normals\""), "normal_three", testOutputDir());
    const Scene givenScene =
        loadSceneText(planeScene("normal", keys + "normal_map = \"" + given.string() +
                                               "\"\nnormal_view = \"normals\""),
                      "normal_three", testOutputDir());
    const ImageData bumped = renderHdr(ctx(), allocator(), bumpScene);
    const ImageData derived = renderHdr(ctx(), allocator(), derivedScene);
    const ImageData mapped = renderHdr(ctx(), allocator(), givenScene);
    const ErrorStats bd = compareRenders(bumpScene, bumped, derived);
    const ErrorStats bg = compareRenders(bumpScene, bumped, mapped);
    const ErrorStats dg = compareRenders(bumpScene, derived, mapped);
    std::printf("[ measured ] sine height image 64x64, height_scale 0.3, on the plane: angle "
                "between bump and derived normal map max %.3f deg, mean %.4f; bump and given "
                "map max %.3f, mean %.4f; derived and given max %.3f, mean %.4f (%llu pixels)\n",
                bd.max, bd.mean(), bg.max, bg.mean(), dg.max, dg.mean(),
                (unsigned long long)bd.pixels);
    EXPECT_GT(bd.pixels, 5000u);
    EXPECT_GT(bg.pixels, 5000u);
    // bump: central differences of the bilinear field at the pixel; derived: central
    // differences at texel centres, interpolated bilinearly, 8-bit. Same formula and scale, so
    // they differ by the interpolation order and the quantization only.
    EXPECT_LT(bd.mean(), 0.5);
    EXPECT_LT(bd.max, 2.0);
    EXPECT_LT(bg.mean(), 0.5);
    EXPECT_LT(bg.max, 2.0);
    EXPECT_LT(dg.mean(), 0.5);
    EXPECT_LT(dg.max, 2.0);
}

// The green convention: a file read with the wrong one mirrors the bitangent component.
TEST_F(Normal, GreenConventionFlipsTheBitangentComponent) {
    const std::filesystem::path opengl = writeNormalMap(kSine, 64, false, "normal_green_opengl");
    const std::filesystem::path directx = writeNormalMap(kSine, 64, true, "normal_green_directx");
    auto exact = [](glm::dvec2 uv) {
        return toWorld(bump::normalsAt(bump::plane(), kSine, uv).exact);
    };
    // B = +z on the plane: the wrong convention reflects the normal's z.
    auto flipped = [](glm::dvec2 uv) {
        glm::dvec3 n = bump::normalsAt(bump::plane(), kSine, uv).exact;
        n.z = -n.z;
        return toWorld(n);
    };
    struct Case {
        const std::filesystem::path* file;
        const char *fileGreen, *readAs;
    } cases[] = {{&opengl, "opengl", "opengl"},
                 {&directx, "directx", "directx"},
                 {&opengl, "opengl", "directx"},
                 {&directx, "directx", "opengl"}};
    for (const Case& c : cases) {
        const Scene scene = loadSceneText(
            planeScene("normal", "normal_map = \"" + c.file->string() + "\"\nnormal_green = \"" +
                                     c.readAs + "\"\nnormal_view = \"normals\""),
            "normal_green", testOutputDir());
        const ImageData hdr = renderHdr(ctx(), allocator(), scene);
        const ErrorStats right = compare(scene, hdr, exact), mirrored = compare(scene, hdr, flipped);
        std::printf("[ measured ] %s file read as %s: angle to the exact normal mean %.4f deg "
                    "(max %.3f), to the bitangent-flipped one mean %.4f deg (max %.3f)\n",
                    c.fileGreen, c.readAs, right.mean(), right.max, mirrored.mean(), mirrored.max);
        const bool same = std::string(c.fileGreen) == c.readAs;
        const ErrorStats& match = same ? right : mirrored;
        const ErrorStats& other = same ? mirrored : right;
        EXPECT_LT(match.mean(), 0.5) << c.fileGreen << " as " << c.readAs;
        EXPECT_LT(match.max, 1.5) << c.fileGreen << " as " << c.readAs;
        // The wrong convention is far off (the field tilts ~13 deg along B on average).
        EXPECT_GT(other.mean(), 5.0) << c.fileGreen << " as " << c.readAs;
    }
}

// Level 0 of the derived normal map, read back, against the documented formula on the CPU:
// n = normalize(-a.x dh/ds, a.y dh/dt, 1), a = height_scale abs(uv_scale) / 2, stored
// n * 0.5 + 0.5 as 8-bit UNORM; for a height image dh/ds = (h[x+1] - h[x-1]) / 2 * width
// (repeat), for a built-in function its derivative at the texel centre (here by a double
// central difference of bump_reference.h's h, 1e-6 apart).
TEST_F(Normal, DerivePassEqualsCpuCentralDifferences) {
    // Odd, unequal sizes (wrapping and the size in the step), unequal uv_scale (a.x != a.y).
    const uint32_t w = 37, h = 29;
    const std::filesystem::path height = writeHeightImage("dome", w, h, "normal_derive_dome");
    // The EXR holds float32 values: the CPU differentiates the same rounding.
    auto texel = [&](int i, int j) {
        i = (i + int(w)) % int(w), j = (j + int(h)) % int(h);
        return double(float(bump::height("dome", glm::dvec2((i + 0.5) / w, (j + 0.5) / h))));
    };
    struct Case {
        const char* what;
        std::string heightKey;
        uint32_t w, h;
        std::function<glm::dvec2(int, int)> gradient; // dh/ds, dh/dt at texel (i, j)
    } cases[] = {
        {"dome image 37x29", "\"" + height.string() + "\"", w, h,
         [&](int i, int j) {
             return glm::dvec2((texel(i + 1, j) - texel(i - 1, j)) / 2.0 * w,
                               (texel(i, j + 1) - texel(i, j - 1)) / 2.0 * h);
         }},
        {"box function 256x256", "\"box\"", 256, 256,
         [](int i, int j) {
             const glm::dvec2 s((i + 0.5) / 256, (j + 0.5) / 256);
             const double e = 1e-6;
             return glm::dvec2(bump::height("box", s + glm::dvec2(e, 0)) -
                                   bump::height("box", s - glm::dvec2(e, 0)),
                               bump::height("box", s + glm::dvec2(0, e)) -
                                   bump::height("box", s - glm::dvec2(0, e))) /
                    (2 * e);
         }},
    };
    for (const Case& c : cases) {
        const Scene scene =
            loadSceneText(planeScene("normal",
                                     "height = " + c.heightKey +
                                         "\nheight_scale = 0.05\nnormal_map = \"derived\"",
                                     "2.0, 3.0"),
                          "normal_derive", testOutputDir());
        FrameRenderer renderer(ctx(), allocator(), scene);
        const Image& map = *renderer.gpuScene().draws()[0].images.at("normal_map");
        ASSERT_EQ(map.desc().width, c.w);
        ASSERT_EQ(map.desc().height, c.h);
        ASSERT_GT(map.desc().mipLevels, 1u);
        RenderGraph graph;
        const ImageHandle handle =
            graph.importImage("derived", external(map), ImageState::after(Access::SampledFragment));
        Readback readback(allocator(), graph, handle, map.desc(), "derived");
        graph.run(ctx(), allocator(), {});
        const ImageData got = readback.result();
        const glm::dvec2 a = 0.05 * glm::dvec2(2.0, 3.0) / 2.0;
        int worst = 0;
        uint64_t off = 0;
        for (uint32_t j = 0; j < c.h; ++j)
            for (uint32_t i = 0; i < c.w; ++i) {
                const glm::dvec2 g = c.gradient(int(i), int(j));
                const glm::dvec3 n = glm::normalize(glm::dvec3(-a.x * g.x, a.y * g.y, 1.0));
                const uint8_t* p = got.data<uint8_t>() + (j * c.w + i) * 4;
                for (int k = 0; k < 3; ++k) {
                    const int want = int(std::lround((n[k] * 0.5 + 0.5) * 255.0));
                    const int e = std::abs(int(p[k]) - want);
                    worst = std::max(worst, e);
                    if (e > 0) ++off;
                }
                EXPECT_EQ(p[3], 255);
            }
        std::printf("[ measured ] derive pass, %s: largest difference to the CPU's central "
                    "differences %d / 255 (%llu of %u channels differ at all)\n",
                    c.what, worst, (unsigned long long)off, c.w * c.h * 3);
        // Rounding of float math against double: at most one step.
        EXPECT_LE(worst, 1) << c.what;
    }
}

} // namespace
} // namespace texel::test
