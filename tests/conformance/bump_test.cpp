// technique = "bump" against the CPU reference of bump_reference.h (the lecture's formula, every
// derivative by central differences of the documented h and P in double precision). Each
// pixel's camera ray (camera_rays.h, no projection matrix) is intersected with the plane or,
// for the sphere, with the triangles of makeSphere() (so the reference and the GPU shade the
// same surface point, at the barycentric uv the rasterizer interpolates); the GPU's normals
// (bump_view = "normals", read back from the RGBA16F target) and lit radiance must match:
//  - plane, each height function: normal angle and N.L radiance (white, ambient 0, specular 0,
//    one directional light); the wrong-sign normal (perturbation reversed) must NOT match, and
//    the normal must lean away from rising height;
//  - a cube's top face, through the tangent-frame path (Pu, Pv lengths from the screen-space
//    Jacobian), against the plane's formula;
//  - sphere with a non-uniform scale: exact Pu, Pv with their lengths and the model's inverse
//    transpose; and the table of the lecture's "F small" approximation against the displaced
//    surface's exact normal as height_scale grows.
#include "engine/io/color.h"
#include "engine/io/load_image.h"
#include "engine/io/save_image.h"
#include "engine/mesh/shapes.h"
#include "engine/mesh/teapot.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/conformance/bump_reference.h"
#include "tests/conformance/camera_rays.h"
#include "tests/conformance/plane_normals.h"
#include "tests/harness/gpu_test.h"

#include <glm/gtc/matrix_inverse.hpp>

#include <cstdio>
#include <optional>
#include <string>

namespace texel::test {
namespace {

class Bump : public GpuTest {};

constexpr uint32_t kSize = 128;
const glm::dvec3 kLightDir = glm::normalize(glm::dvec3(-0.5, -1.0, -0.3)); // travel direction

std::string planeScene(const std::string& height, const std::string& view) {
    return R"(
technique = "bump"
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
uv_scale = [3.0, 3.0]
height_scale = 0.06
height = ")" +
           height + R"("
bump_view = ")" +
           view + R"("
[output]
width = 128
height = 128
background = [0.0, 0.0, 0.0]
)";
}

std::optional<glm::dvec2> planeUV(const Camera& camera, uint32_t x, uint32_t y, double half) {
    return test::planeUV(camera, kSize, x, y, half);
}

TEST_F(Bump, PlaneNormalsAndRadianceMatchLectureFormula) {
    const double half = 1.5;
    for (const char* height : {"sine", "dome", "box"}) {
        const Scene normalsScene =
            loadSceneText(planeScene(height, "normals"), "bump_plane", testOutputDir());
        const Scene litScene =
            loadSceneText(planeScene(height, "lit"), "bump_plane", testOutputDir());
        const ImageData normals = renderHdr(ctx(), allocator(), normalsScene);
        const ImageData lit = renderHdr(ctx(), allocator(), litScene);
        const bump::HeightField field{height, {3.0, 3.0}, 0.06, 0.0};
        ErrorStats angle, flippedAngle, radiance;
        uint64_t tilted = 0, wrongLean = 0, missing = 0;
        for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = 0; x < kSize; ++x) {
                const std::optional<glm::dvec2> uv = planeUV(normalsScene.camera, x, y, half);
                if (!uv) continue;
                const bump::Normals want = bump::normalsAt(bump::plane(), field, *uv);
                const glm::dvec3 scale(half, 1.0, half);
                const glm::dvec3 n = toWorld(want.lecture, scale);
                const std::optional<glm::dvec3> got = gpuNormal(normals, x, y);
                if (!got) {
                    ++missing;
                    continue;
                }
                angle.add(degreesBetween(*got, n));
                flippedAngle.add(degreesBetween(*got, toWorld(want.flipped, scale)));
                // Up is the outward normal: where h rises towards +u (+x), the normal leans
                // towards -x.
                if (std::abs(n.x) > 0.05) {
                    ++tilted;
                    if ((got->x < 0) != (n.x < 0)) ++wrongLean;
                }
                const double expected = std::max(glm::dot(n, -kLightDir), 0.0);
                radiance.add(std::abs(hdrTexel(lit, x, y).r - expected));
            }
        std::printf("[ measured ] bump plane '%s', %llu pixels: normal angle error max %.3f deg, "
                    "mean %.4f deg; N.L radiance error max %.5f, mean %.6f; the wrong-sign "
                    "normal is off by %.2f deg on average (max %.2f); %llu tilted pixels, %llu "
                    "leaning the wrong way\n",
                    height, (unsigned long long)angle.pixels, angle.max, angle.mean(), radiance.max,
                    radiance.mean(), flippedAngle.mean(), flippedAngle.max,
                    (unsigned long long)tilted, (unsigned long long)wrongLean);
        EXPECT_EQ(missing, 0u) << height;
        EXPECT_GT(angle.pixels, 5000u) << height;
        // Measured ~0.08 deg max, 0.03 mean (16-bit float normals, float uv interpolation),
        // and 0.0005 in N.L (one half-float step near 1): asserted with a 3x margin.
        EXPECT_LT(angle.max, 0.25) << height;
        EXPECT_LT(angle.mean(), 0.1) << height;
        EXPECT_LT(radiance.max, 0.002) << height;
        EXPECT_LT(radiance.mean(), 0.001) << height;
        // The reversed perturbation would be far off: the test can tell the signs apart.
        EXPECT_GT(flippedAngle.mean(), 10 * angle.mean() + 1.0) << height;
        EXPECT_GT(tilted, 1000u) << height;
        EXPECT_EQ(wrongLean, 0u) << height;
    }
}

// A mesh without an analytic parametrization: the cube's top face (u along +X, v along +Z, side
// 2, like the plane) goes through the tangent frame with Pu, Pv lengths from the screen-space
// Jacobian, so it must shade like the analytic plane.
TEST_F(Bump, CubeTopFaceFromTangentFrameMatchesPlaneFormula) {
    std::string text = planeScene("dome", "normals");
    text.replace(text.find("shape = \"plane\""), 15, "shape = \"cube\" ");
    text.replace(text.find("scale = [1.5, 1.0, 1.5]"), 23, "scale = [1.5, 0.5, 1.5]");
    const Scene scene = loadSceneText(text, "bump_cube", testOutputDir());
    const ImageData hdr = renderHdr(ctx(), allocator(), scene);
    const bump::HeightField field{"dome", {3.0, 3.0}, 0.06, 0.0};
    const double half = 1.5, top = 0.5;
    ErrorStats angle;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const Ray r = pixelRay(scene.camera, kSize, kSize, x, y);
            const double t = (top - double(r.origin.y)) / double(r.direction.y);
            const glm::dvec3 p = glm::dvec3(r.origin) + t * glm::dvec3(r.direction);
            if (t <= 0 || std::abs(p.x) > 0.98 * half || std::abs(p.z) > 0.98 * half) continue;
            const glm::dvec2 uv(p.x / half * 0.5 + 0.5, p.z / half * 0.5 + 0.5);
            const bump::Normals want = bump::normalsAt(bump::plane(), field, uv);
            const std::optional<glm::dvec3> got = gpuNormal(hdr, x, y);
            ASSERT_TRUE(got) << x << ", " << y;
            angle.add(degreesBetween(*got, toWorld(want.lecture, glm::dvec3(half, top, half))));
        }
    std::printf("[ measured ] bump cube top face (tangent frame, Jacobian lengths), %llu "
                "pixels: normal angle error max %.3f deg, mean %.4f deg\n",
                (unsigned long long)angle.pixels, angle.max, angle.mean());
    EXPECT_GT(angle.pixels, 3000u);
    EXPECT_LT(angle.max, 0.25);
    EXPECT_LT(angle.mean(), 0.1);
}

// Ray against a mesh's object-space triangles: the hit's barycentric uv and the index of the
// hit triangle's first vertex.
struct MeshHit {
    glm::dvec2 uv;
    uint32_t vertex = 0;
    bool front = true; // the ray sees the triangle's counter-clockwise (front) side
};
struct TriangleMesh {
    Mesh mesh;
    double radius = 0; // of a bounding sphere about the origin
    explicit TriangleMesh(Mesh m) : mesh(std::move(m)) {
        for (const Vertex& v : mesh.vertices)
            radius = std::max(radius, glm::length(glm::dvec3(v.position)));
    }
    std::optional<MeshHit> hit(glm::dvec3 o, glm::dvec3 d) const {
        const double b = glm::dot(o, d), c = glm::dot(o, o) - radius * radius * 1.0001;
        if (b * b - glm::dot(d, d) * c < 0) return std::nullopt;
        double best = 1e300;
        std::optional<MeshHit> out;
        for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
            const Vertex& a = mesh.vertices[mesh.indices[i]];
            const Vertex& v1 = mesh.vertices[mesh.indices[i + 1]];
            const Vertex& v2 = mesh.vertices[mesh.indices[i + 2]];
            const glm::dvec3 p0(a.position), e1 = glm::dvec3(v1.position) - p0,
                                             e2 = glm::dvec3(v2.position) - p0;
            // Moller-Trumbore.
            const glm::dvec3 q = glm::cross(d, e2);
            const double det = glm::dot(e1, q);
            if (std::abs(det) < 1e-14) continue;
            const glm::dvec3 s = o - p0;
            const double bu = glm::dot(s, q) / det;
            if (bu < 0 || bu > 1) continue;
            const glm::dvec3 r = glm::cross(s, e1);
            const double bv = glm::dot(d, r) / det;
            if (bv < 0 || bu + bv > 1) continue;
            const double t = glm::dot(e2, r) / det;
            if (t <= 0 || t >= best) continue;
            best = t;
            out = MeshHit{(1 - bu - bv) * glm::dvec2(a.uv) + bu * glm::dvec2(v1.uv) +
                              bv * glm::dvec2(v2.uv),
                          mesh.indices[i], det > 0};
        }
        return out;
    }
};

std::string sphereScene(double heightScale) {
    return R"(
technique = "bump"
[camera]
position = [0.6, 1.2, 3.6]
target = [0.0, 0.0, 0.0]
fov = 40
[[mesh]]
shape = "sphere"
scale = [1.2, 0.9, 1.0]
[mesh.material]
texture = "white"
uv_scale = [12.0, 6.0]
height = "sine"
bump_view = "normals"
height_scale = )" +
           std::to_string(heightScale) +
           R"(
[output]
width = 128
height = 128
background = [0.0, 0.0, 0.0]
)";
}

// A height image of the sine field, its texels the exact h at their centres (float EXR, so the
// only error is the sampling): the GPU's central differences one texel apart must converge to the
// exact derivative as the image's resolution rises. One tile spans the plane (uv_scale 1), about
// 100 pixels, so every resolution here is magnified (mip level 0, a level-0 texel step).
TEST_F(Bump, HeightImageCentralDifferencesConvergeToExactDerivative) {
    const double half = 1.5;
    const bump::HeightField field{"sine", {1.0, 1.0}, 0.06, 0.0};
    double previousMean = 1e9;
    for (uint32_t n : {8u, 16u, 32u, 64u}) {
        ImageData image = ImageData::make(n, n, 1, PixelType::F32, ColorSpace::Linear);
        for (uint32_t j = 0; j < n; ++j)
            for (uint32_t i = 0; i < n; ++i)
                image.data<float>()[j * n + i] = float(bump::height(
                    "sine", glm::dvec2((i + 0.5) / double(n), (j + 0.5) / double(n))));
        const std::filesystem::path file =
            testOutputDir() / ("sine_height_" + std::to_string(n) + ".exr");
        saveImage(file, image);
        std::string text = planeScene("sine", "normals");
        text.replace(text.find("height = \"sine\""), 15, "height = \"" + file.string() + "\"");
        text.replace(text.find("uv_scale = [3.0, 3.0]"), 21, "uv_scale = [1.0, 1.0]");
        const Scene scene = loadSceneText(text, "bump_height_image", testOutputDir());
        const ImageData hdr = renderHdr(ctx(), allocator(), scene);
        ErrorStats angle;
        for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = 0; x < kSize; ++x) {
                const std::optional<glm::dvec2> uv = planeUV(scene.camera, x, y, half);
                if (!uv) continue;
                const std::optional<glm::dvec3> got = gpuNormal(hdr, x, y);
                ASSERT_TRUE(got) << n << ": " << x << ", " << y;
                const bump::Normals want = bump::normalsAt(bump::plane(), field, *uv);
                angle.add(degreesBetween(*got, toWorld(want.lecture, glm::dvec3(half, 1, half))));
            }
        std::printf("[ measured ] bump height image %ux%u of the sine field, %llu pixels: "
                    "normal angle error against the exact derivative max %.3f deg, mean %.4f "
                    "deg\n",
                    n, n, (unsigned long long)angle.pixels, angle.max, angle.mean());
        EXPECT_GT(angle.pixels, 5000u);
        // Central differences of a bilinear reconstruction: second order. Measured 0.47, 0.13,
        // 0.047, 0.034 deg mean for 8..64 (3.5x, 2.8x, then the ~0.03 deg floor of the
        // half-float normal target that the function fields also show): each doubling up to
        // 32 must cut the error at least 2x, and 64 must reach the floor.
        if (n <= 32) {
            EXPECT_LT(angle.mean(), previousMean / 2.0) << n;
        }
        previousMean = angle.mean();
    }
    EXPECT_LT(previousMean, 0.06);
}

TEST_F(Bump, SphereNormalsMatchLectureFormulaAndShowTheSmallFApproximation) {
    const glm::dvec3 scale(1.2, 0.9, 1.0);
    const TriangleMesh sphere(makeSphere());
    // Which pixels hit the sphere, and where (uv): the same for every height_scale.
    const Scene first = loadSceneText(sphereScene(0.01), "bump_sphere", testOutputDir());
    std::vector<std::optional<glm::dvec2>> hits(kSize * kSize);
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const Ray r = pixelRay(first.camera, kSize, kSize, x, y);
            // Object space of translate 0, rotate 0, scale s: o / s, d / s.
            const std::optional<MeshHit> hit =
                sphere.hit(glm::dvec3(r.origin) / scale, glm::dvec3(r.direction) / scale);
            if (hit) hits[y * kSize + x] = hit->uv;
        }
    std::printf("[ measured ] bump sphere (sine, uv_scale 12 x 6, scale 1.2 x 0.9 x 1): GPU "
                "normal vs the lecture formula and vs the displaced surface's exact normal\n"
                "  height_scale | pixels | lecture: max deg, mean deg | exact: max deg, mean "
                "deg | mean bump tilt deg\n");
    double previousExact = 0;
    for (double heightScale : {0.01, 0.04, 0.16}) {
        const Scene scene = loadSceneText(sphereScene(heightScale), "bump_sphere", testOutputDir());
        const ImageData hdr = renderHdr(ctx(), allocator(), scene);
        const bump::HeightField field{"sine", {12.0, 6.0}, heightScale, 0.0};
        ErrorStats lecture, exact, tilt;
        uint64_t missing = 0;
        for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = 0; x < kSize; ++x) {
                const std::optional<glm::dvec2>& uv = hits[y * kSize + x];
                if (!uv) continue;
                // The poles: Pu -> 0 and the formula degenerates (Blinn's pole artefact).
                if (std::abs(std::cos(bump::kPi * uv->y)) > 0.95) continue;
                const std::optional<glm::dvec3> got = gpuNormal(hdr, x, y);
                if (!got) {
                    ++missing; // a pixel the rasterizer left to the background (the outline)
                    continue;
                }
                const bump::Normals want = bump::normalsAt(bump::sphere(), field, *uv);
                lecture.add(degreesBetween(*got, toWorld(want.lecture, scale)));
                exact.add(degreesBetween(*got, toWorld(want.exact, scale)));
                tilt.add(degreesBetween(toWorld(want.lecture, scale),
                                        toWorld(bump::sphere().normal(*uv), scale)));
            }
        std::printf("  %12.2f | %6llu | %12.3f, %8.4f | %10.3f, %8.4f | %8.2f\n", heightScale,
                    (unsigned long long)lecture.pixels, lecture.max, lecture.mean(), exact.max,
                    exact.mean(), tilt.mean());
        EXPECT_LE(missing, 20u);
        EXPECT_GT(lecture.pixels, 4000u);
        EXPECT_LT(lecture.max, 0.25) << heightScale; // measured ~0.08
        EXPECT_LT(lecture.mean(), 0.1) << heightScale;
        // The dropped F Nu, F Nv terms: the exact normal departs as F grows.
        EXPECT_GT(exact.mean(), previousExact) << heightScale;
        previousExact = exact.mean();
    }
}

// Real height images (../shared/assets): castell_wall's 1024^2 JPEG and rockwall's 256^2 BMP,
// read as data. The CPU reference loads the file itself, samples it bilinearly with repeat
// (texel centres at (i + 1/2) / N, row 0 at v = 0) and takes central differences one texel
// apart; uv_scale stretches 48 texels over the plane so every pixel magnifies (mip level 0),
// where the GPU's step is one level-0 texel too. Catches a flipped image, a wrong channel or
// scale, an sRGB decode of data.
TEST_F(Bump, HeightImageAssetsMatchCpuCentralDifferences) {
    TEXEL_REQUIRE_ASSETS();
    const double half = 1.5;
    for (const std::filesystem::path& file :
         {assetsDir() / "castell_wall" / "castell_wall_gk_v01_hm.jpg",
          assetsDir() / "rockwall" / "rockwall_height.bmp"}) {
        const ImageData image = loadDataMap(file, PixelType::U8);
        const uint32_t n = image.width;
        ASSERT_EQ(image.height, n);
        const double tile = 48.0 / n;
        auto texel = [&](int64_t i, int64_t j) {
            i = ((i % n) + n) % n;
            j = ((j % n) + n) % n;
            return double(image.data<uint8_t>()[(size_t(j) * n + size_t(i)) * image.channels]) / 255.0;
        };
        auto bilinear = [&](glm::dvec2 s) {
            const double x = s.x * n - 0.5, y = s.y * n - 0.5;
            const double fx = std::floor(x), fy = std::floor(y);
            const double a = x - fx, b = y - fy;
            const int64_t i = int64_t(fx), j = int64_t(fy);
            return (1 - b) * ((1 - a) * texel(i, j) + a * texel(i + 1, j)) +
                   b * ((1 - a) * texel(i, j + 1) + a * texel(i + 1, j + 1));
        };
        std::string text = planeScene("sine", "normals");
        text.replace(text.find("height = \"sine\""), 15, "height = \"" + file.string() + "\"");
        const std::string scale = std::to_string(tile);
        text.replace(text.find("uv_scale = [3.0, 3.0]"), 21,
                     "uv_scale = [" + scale + ", " + scale + "]");
        // The same relief per texel for both: slopes of a few degrees.
        const double heightScale = 0.01 / tile;
        text.replace(text.find("height_scale = 0.06"), 19,
                     "height_scale = " + std::to_string(heightScale));
        const Scene scene = loadSceneText(text, "bump_assets", testOutputDir());
        const ImageData hdr = renderHdr(ctx(), allocator(), scene);
        ErrorStats angle, tilt;
        for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = 0; x < kSize; ++x) {
                const std::optional<glm::dvec2> uv = planeUV(scene.camera, x, y, half);
                if (!uv) continue;
                const std::optional<glm::dvec3> got = gpuNormal(hdr, x, y);
                ASSERT_TRUE(got) << file << ": " << x << ", " << y;
                // dF/du = height_scale * tile * dh/ds, dh/ds by central differences 1/n apart.
                const glm::dvec2 s = *uv * tile;
                const double step = 1.0 / n;
                const double fu = heightScale * tile *
                                  (bilinear(s + glm::dvec2(step, 0)) -
                                   bilinear(s - glm::dvec2(step, 0))) / (2 * step);
                const double fv = heightScale * tile *
                                  (bilinear(s + glm::dvec2(0, step)) -
                                   bilinear(s - glm::dvec2(0, step))) / (2 * step);
                // The plane: Pu = (2, 0, 0), Pv = (0, 0, 2), N = +Y; the lecture's formula
                // oriented outward gives (-2 Fu, 4, -2 Fv).
                const glm::dvec3 want = toWorld(glm::dvec3(-2 * fu, 4, -2 * fv), {half, 1, half});
                angle.add(degreesBetween(*got, want));
                tilt.add(degreesBetween(want, glm::dvec3(0, 1, 0)));
            }
        std::printf("[ measured ] bump height image %s (%ux%u, 48 texels over the plane), %llu "
                    "pixels: normal angle error max %.3f deg, mean %.4f deg; mean tilt of the "
                    "reference %.2f deg\n",
                    file.filename().c_str(), n, n, (unsigned long long)angle.pixels, angle.max,
                    angle.mean(), tilt.mean());
        EXPECT_GT(angle.pixels, 5000u);
        EXPECT_GT(tilt.mean(), 1.0) << "the test must see relief";
        // Measured 0.08 deg max, 0.03 mean for both (the half-float floor of the function
        // fields): asserted with a 3x margin.
        EXPECT_LT(angle.mean(), 0.1);
        EXPECT_LT(angle.max, 0.25);
    }
}

// A Bezier patch of the teapot in double precision, from its control points alone: the
// reference's P(u, v), so normalsAt differentiates the patch numerically, independently of the
// shader's Bernstein derivatives.
bump::Surface teapotPatch(const std::vector<glm::vec4>& points, uint32_t patch) {
    auto basis = [](double t) {
        const double s = 1 - t;
        return std::array<double, 4>{s * s * s, 3 * t * s * s, 3 * t * t * s, t * t * t};
    };
    auto point = [&points, patch, basis](glm::dvec2 uv) {
        const auto bu = basis(uv.x), bv = basis(uv.y);
        glm::dvec3 p(0);
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j)
                p += bv[i] * bu[j] * glm::dvec3(points[patch * 16 + i * 4 + j]);
        return p;
    };
    auto normal = [point](glm::dvec2 uv) {
        const double e = 1e-6;
        return glm::normalize(glm::cross(point(uv + glm::dvec2(e, 0)) - point(uv - glm::dvec2(e, 0)),
                                         point(uv + glm::dvec2(0, e)) - point(uv - glm::dvec2(0, e))));
    };
    return {point, normal};
}

// The cylinder's side, P = (sin phi, 1 - 2 v, cos phi) with phi = 2 pi (u - 1/2), and its caps,
// P = (2 (u - 1/2), +-1, +-2 (v - 1/2)) (engine/mesh/shapes.h).
bump::Surface cylinderSurface(bool cap, double y) {
    if (cap)
        return {[y](glm::dvec2 uv) { return glm::dvec3(2 * (uv.x - 0.5), y, 2 * y * (uv.y - 0.5)); },
                [y](glm::dvec2) { return glm::dvec3(0, y, 0); }};
    auto around = [](glm::dvec2 uv) {
        const double phi = 2 * bump::kPi * (uv.x - 0.5);
        return glm::dvec3(std::sin(phi), 0, std::cos(phi));
    };
    return {[around](glm::dvec2 uv) { return around(uv) + glm::dvec3(0, 1 - 2 * uv.y, 0); },
            around};
}

// The teapot's exact Bezier Pu, Pv (SURFACE teapot) and the cylinder's side and caps (SURFACE
// cylinder) against the lecture's formula on the reference surfaces above, at each pixel's
// ray-cast hit on the same triangles the GPU draws.
TEST_F(Bump, TeapotAndCylinderNormalsMatchLectureFormula) {
    const std::vector<glm::vec4> points = teapotControlPoints();
    for (const char* shape : {"teapot", "cylinder"}) {
        const bool teapot = std::string(shape) == "teapot";
        std::string text = sphereScene(0.01);
        text.replace(text.find("shape = \"sphere\""), 16, std::string("shape = \"") + shape + "\"");
        text.replace(text.find("uv_scale = [12.0, 6.0]"), 22,
                     teapot ? "uv_scale = [2.0, 2.0]" : "uv_scale = [8.0, 4.0]");
        const Scene scene = loadSceneText(text, "bump_shapes", testOutputDir());
        const ImageData hdr = renderHdr(ctx(), allocator(), scene);
        const TriangleMesh mesh(teapot ? makeTeapot(kTeapotSegments, true) : makeCylinder());
        const glm::dvec3 scale(1.2, 0.9, 1.0);
        const bump::HeightField field{"sine", teapot ? glm::dvec2(2, 2) : glm::dvec2(8, 4), 0.01,
                                      0.0};
        const uint32_t perPatch = (kTeapotSegments + 1) * (kTeapotSegments + 1);
        ErrorStats angle;
        uint64_t missing = 0, degenerate = 0;
        for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = 0; x < kSize; ++x) {
                const Ray r = pixelRay(scene.camera, kSize, kSize, x, y);
                const std::optional<MeshHit> hit =
                    mesh.hit(glm::dvec3(r.origin) / scale, glm::dvec3(r.direction) / scale);
                if (!hit) continue;
                const std::optional<glm::dvec3> got = gpuNormal(hdr, x, y);
                if (!got) {
                    ++missing; // an outline pixel the rasterizer left to the background
                    continue;
                }
                const glm::dvec3 vertexNormal(mesh.mesh.vertices[hit->vertex].normal);
                const bump::Surface surface =
                    teapot ? teapotPatch(points, hit->vertex / perPatch)
                           : cylinderSurface(std::abs(vertexNormal.y) > 0.5, vertexNormal.y);
                // Where a patch row collapses (the knob, the bottom) Pu -> 0 and the formula
                // degenerates: skip pixels within 2 % of such an edge.
                const double e = 1e-4;
                const double pu = glm::length(surface.point(hit->uv + glm::dvec2(e, 0)) -
                                              surface.point(hit->uv - glm::dvec2(e, 0)));
                const double pv = glm::length(surface.point(hit->uv + glm::dvec2(0, e)) -
                                              surface.point(hit->uv - glm::dvec2(0, e)));
                if (pu < 0.02 * pv || hit->uv.y < 0.02 || hit->uv.y > 0.98) {
                    ++degenerate;
                    continue;
                }
                const bump::Normals want = bump::normalsAt(surface, field, hit->uv);
                // The inside (seen through the rim, the spout) is lit with the flipped normal.
                const double facing = hit->front ? 1.0 : -1.0;
                angle.add(degreesBetween(*got, facing * toWorld(want.lecture, scale)));
            }
        std::printf("[ measured ] bump %s (exact Pu, Pv): %llu pixels, normal angle error max "
                    "%.3f deg, mean %.4f deg (%llu outline pixels missing, %llu near collapsed "
                    "rows skipped)\n",
                    shape, (unsigned long long)angle.pixels, angle.max, angle.mean(),
                    (unsigned long long)missing, (unsigned long long)degenerate);
        EXPECT_GT(angle.pixels, 2000u) << shape;
        EXPECT_LE(missing, 40u) << shape;
        EXPECT_LT(angle.mean(), 0.1) << shape;
        EXPECT_LT(angle.max, 0.25) << shape; // measured 0.075 for both, like the plane
    }
}

} // namespace
} // namespace texel::test
