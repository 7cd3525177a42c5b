// Solid textures (engine/scene/solid_texture.h) through the material module on lavapipe against
// the CPU reference (engine/reference/solid_textures.h): the object point of every pixel found
// by ray casting the same triangles, moved into the solid frame, evaluated in double. Then the
// module's promise: bump, normal and displacement show the same solid albedo as forward, and the
// texture is seamless where the uv is not.
#include "engine/mesh/shapes.h"
#include "engine/mesh/teapot.h"
#include "engine/reference/solid_textures.h"
#include "engine/scene/scene_loader.h"
#include "engine/scene/solid_texture.h"
#include "passes/frame/frame_renderer.h"
#include "passes/technique.h"
#include "tests/conformance/bump_reference.h"
#include "tests/conformance/frame_readback.h"
#include "tests/conformance/solid_reference_params.h"
#include "tests/conformance/mapping_raycast.h"
#include "tests/conformance/plane_normals.h"
#include "tests/conformance/solid_bump_normals.h"
#include "tests/conformance/solid_frame_scene.h"
#include "tests/harness/gpu_test.h"
#include "tests/harness/image_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

namespace texel::test {
namespace {

class SolidTextures : public GpuTest {};

constexpr uint32_t kSize = 128;

// `shape` lit by ambient 1 alone (radiance = albedo), textured by solid texture `texture` with
// the frame moved, turned and scaled, plus `extra` material lines.
Scene solidScene(const std::string& shape, const std::string& texture, const std::string& technique,
                 const std::string& extra = "") {
    return solidFrameScene(shape,
                           "technique = \"" + technique + "\"\ntexture = \"" + texture +
                               "\"\nsolid_seed = 17\n" + extra,
                           "solid-textures", kSize);
}

struct Reference {
    ImageData image, mask;
    uint64_t compared = 0;
};

// The triangles GpuScene draws: the teapot's patches with their own uv, or a shape.
Mesh meshOf(const std::string& shape) {
    return shape == "teapot" ? makeTeapot(kTeapotSegments, true) : makeShape(shape);
}

Reference solidReference(const Scene& scene) {
    const MeshInstance& instance = scene.meshes.at(0);
    const Mesh mesh = meshOf(instance.shape);
    const std::vector<Hit> hits =
        MeshRaycaster(mesh, instance.transform()).castImage(scene.camera, kSize, kSize);
    const glm::dmat4 toFrame = glm::inverse(glm::dmat4(solidFrameToObject(instance.material)));
    const ref::SolidParams params = solidParams(instance.material);
    Reference out{ImageData::make(kSize, kSize, 4, PixelType::U8, ColorSpace::SRGB),
                  ImageData::make(kSize, kSize, 1, PixelType::U8, ColorSpace::Linear), 0};
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const Hit& hit = hits[y * kSize + x];
            glm::dvec3 color(0.0);
            if (hit.hit) {
                const glm::dvec3 q = glm::dvec3(toFrame * glm::dvec4(hit.position, 1.0));
                color = ref::solidTexture(instance.material.texture, q, params);
            }
            const bool compare = interiorPixel(hits, kSize, kSize, x, y);
            storeSrgb(out.image, x, y, color);
            out.mask.data<uint8_t>()[y * kSize + x] = compare ? 255 : 0;
            out.compared += compare;
        }
    return out;
}

class SolidTextureCases : public SolidTextures,
                          public ::testing::WithParamInterface<const char*> {};

// The rasterizer's interpolated object point differs from the ray cast's by ~1e-6 object units;
// the steepest texture (marble's pow(t, 0.3) near t = 0, wood's thin rings) turns that into well
// under an 8-bit step; the 8-bit encodes round once each (measured: max 1/255, RMSE ~0.001).
TEST_P(SolidTextureCases, SphereMatchesCpuReference) {
    const std::string texture = GetParam();
    const Scene scene = solidScene("sphere", texture, "forward");
    FrameRenderer renderer(ctx(), allocator(), scene);
    const ImageData gpu = renderer.render().display;
    const Reference ref = solidReference(scene);
    std::printf("[ measured ] %s on the sphere: %llu interior pixels compared\n", texture.c_str(),
                (unsigned long long)ref.compared);
    EXPECT_GT(ref.compared, 5000u);
    checkImage("solid_" + texture, gpu, ref.image, Tolerance{1.5 / 255.0, 0.0, 1.0 / 255.0},
               &ref.mask);
}

// Wood's colours and grain are parameters (wood_light, wood_dark as sRGB codes, the grain's
// frequency and stretch): with all four changed, the analytic sphere is the CPU reference of the
// same wood function within the tolerance above, and the baked one (128^3, through its mips)
// nearer to it than to the reference with the default colours (so the parameters reach both
// paths' shaders, the bake through the material's Mapping uniform). The bake's own error is
// large here: the grain, 20 cells a unit at amplitude 0.4, is 3 texels of 128^3 across, and at
// 128^2 the mips filter it where the analytic texture aliases (BakedErrorFallsWithResolution;
// measured RMSE 19.7 against 84.3 from the defaults).
TEST_F(SolidTextures, WoodColoursAndGrainAreParameters) {
    const std::string wood = "wood_light = [40, 90, 200]\nwood_dark = [250, 240, 10]\n"
                             "wood_grain_frequency = 20\nwood_grain_stretch = 4\n"
                             "wood_grain = 0.4\n";
    const Scene analytic = solidScene("sphere", "wood", "forward", wood);
    const Reference ref = solidReference(analytic);
    Scene defaults = analytic;
    defaults.meshes[0].material.params = solidScene("sphere", "wood", "forward").meshes[0].material.params;
    const Reference plain = solidReference(defaults);
    auto rmse = [&](const ImageData& a, const ImageData& b) {
        double sum = 0;
        for (uint32_t i = 0; i < kSize * kSize; ++i) {
            if (ref.mask.data<uint8_t>()[i] == 0) continue;
            for (int c = 0; c < 3; ++c) {
                const double d = double(int(a.bytes[4 * i + c])) - double(int(b.bytes[4 * i + c]));
                sum += d * d;
            }
        }
        return std::sqrt(sum / double(3 * std::max<uint64_t>(ref.compared, 1)));
    };
    FrameRenderer analyticRenderer(ctx(), allocator(), analytic);
    const ImageData gpu = analyticRenderer.render().display;
    checkImage("solid_wood_colours", gpu, ref.image, Tolerance{1.5 / 255.0, 0.0, 1.0 / 255.0},
               &ref.mask);
    const Scene bakedScene = solidScene("sphere", "wood", "forward",
                                        wood + "solid_eval = \"baked\"\nsolid_resolution = 128\n");
    FrameRenderer bakedRenderer(ctx(), allocator(), bakedScene);
    const ImageData baked = bakedRenderer.render().display;
    const double a = rmse(gpu, ref.image), b = rmse(baked, ref.image);
    const double aPlain = rmse(gpu, plain.image), bPlain = rmse(baked, plain.image);
    std::printf("[ measured ] wood with its colours and grain changed, %llu pixels (8-bit sRGB "
                "RMSE): analytic vs the CPU's wood with them %.2f, with the defaults %.1f; baked "
                "128^3 %.2f and %.1f\n",
                (unsigned long long)ref.compared, a, aPlain, b, bPlain);
    EXPECT_GT(ref.compared, 5000u);
    EXPECT_LT(b, 30.0);
    EXPECT_GT(aPlain, 40.0);
    EXPECT_GT(bPlain, 2.5 * b);
}

// One seed is the same image, byte for byte, on every run (the lattice hash is integer
// arithmetic); another seed is another field.
TEST_F(SolidTextures, SeedIsDeterministic) {
    auto render = [&](int seed) {
        Scene scene = solidScene("sphere", "fbm", "forward");
        scene.meshes[0].material.params.setRaw("solid_seed", double(seed), "test");
        checkTechniques(scene);
        FrameRenderer renderer(ctx(), allocator(), scene);
        return renderer.render().display;
    };
    const ImageData a = render(3), again = render(3), other = render(4);
    ASSERT_EQ(a.bytes.size(), again.bytes.size());
    EXPECT_TRUE(std::equal(a.bytes.begin(), a.bytes.end(), again.bytes.begin()));
    size_t differ = 0;
    for (size_t i = 0; i < a.bytes.size(); ++i)
        differ += a.bytes[i] != other.bytes[i];
    std::printf("[ measured ] fbm seed 3 vs 3: identical; seed 3 vs 4: %zu of %zu bytes differ\n",
                differ, a.bytes.size());
    EXPECT_GT(differ, a.bytes.size() / 8);
}

// solid_eval = "baked" against the analytic texture it bakes: the same scene, the image of the
// one against the other's, RMSE and max over the sphere's pixels, at rising solid_resolution
// (the cube [-1, 1]^3 around the unit sphere). Trilinear interpolation of texel-centre samples
// errs by ~h^2 |f''| / 8 (h = 2 / resolution) where the texture is smooth; wood's rings and the
// grain's noise at 48x are finer than the coarse grids, so the error falls by less than 4x a
// doubling there.
// The baked volume has a 3D mip chain sampled at the fragment's level of detail: where a
// pixel covers more than a texel the bake is filtered and the point-sampled analytic texture
// aliases, so neither is the other's truth there. 384^2 pixels keep the 256^3 volume magnified
// over most of the sphere (a pixel ~0.0066 object units, a texel 0.0078), so the comparison
// measures the bake's resolution. (At 128^2 the error stops falling after 128^3: 11.0, 11.5.)
TEST_F(SolidTextures, BakedErrorFallsWithResolution) {
    auto render = [&](const std::string& eval, int resolution) {
        Scene scene = solidScene(
            "sphere", "wood", "forward",
            "solid_eval = \"" + eval + "\"\n" +
                (eval == "baked" ? "solid_resolution = " + std::to_string(resolution) + "\n" : ""));
        scene.output.width = scene.output.height = 384;
        FrameRenderer renderer(ctx(), allocator(), scene);
        return renderer.render().display;
    };
    const ImageData analytic = render("analytic", 0);
    double previous = 1e9;
    std::printf("[ measured ] wood on the sphere, baked vs analytic (8-bit sRGB units):\n");
    for (int resolution : {16, 32, 64, 128, 256}) {
        const ImageData baked = render("baked", resolution);
        double sum = 0, worst = 0;
        size_t n = 0;
        for (size_t i = 0; i < analytic.bytes.size(); i += 4) {
            const bool background = analytic.bytes[i] == std::byte{0} &&
                                    analytic.bytes[i + 1] == std::byte{0} &&
                                    analytic.bytes[i + 2] == std::byte{0};
            if (background) continue; // black; wood never is
            for (int c = 0; c < 3; ++c) {
                const double d =
                    double(int(analytic.bytes[i + c])) - double(int(baked.bytes[i + c]));
                sum += d * d, worst = std::max(worst, std::abs(d));
            }
            ++n;
        }
        const double rmse = std::sqrt(sum / double(3 * std::max<size_t>(n, 1)));
        std::printf("[ measured ]   %3d^3: RMSE %.2f, max %.0f over %zu pixels\n", resolution, rmse,
                    worst, n);
        EXPECT_GT(n, 45000u);
        EXPECT_LT(rmse, previous) << resolution;
        previous = rmse;
    }
    // 256^3; measured 16^3: 34, 32^3: 24, 64^3: 11.2, 128^3: 5.4, 256^3: 4.4 (before the mip
    // chain, point-sampled level 0 at 128^2: 128^3 4.0, 256^3 1.3; the rest is now the grazing
    // parts, where the chain filters what the analytic texture aliases).
    EXPECT_LT(previous, 5.0);
}

// A grey texture's baked volume holds one channel (R16F, or R8 with solid_precision = "byte":
// passes/procedural/solid_volume.h), read as r = g = b by the material module's grey variant.
// Against the CPU reference at the ray-cast point: the half-float volume errs by trilinear
// interpolation alone (its halves are the RGBA16F volume's red, so the same as before the
// one-channel format); the byte volume adds its 1/255 steps, at most 1/510 in linear, which
// the sRGB encode turns into at most ~0.6 of an 8-bit step where fbm lives (linear 0.2..0.8).
TEST_F(SolidTextures, GreyVolumesMatchTheCpuReference) {
    auto errors = [&](const std::string& precision) {
        const Scene scene = solidScene("sphere", "fbm", "forward",
                                       "solid_eval = \"baked\"\nsolid_resolution = 128\n"
                                       "solid_precision = \"" +
                                           precision + "\"\n");
        FrameRenderer renderer(ctx(), allocator(), scene);
        const ImageData gpu = renderer.render().display;
        const Reference ref = solidReference(scene);
        double sum = 0, worst = 0, grey = 0;
        for (uint32_t i = 0; i < kSize * kSize; ++i) {
            if (ref.mask.data<uint8_t>()[i] == 0) continue;
            for (int c = 0; c < 3; ++c) {
                const double d =
                    double(int(gpu.bytes[4 * i + c])) - double(int(ref.image.bytes[4 * i + c]));
                sum += d * d, worst = std::max(worst, std::abs(d));
            }
            // r = g = b: the one channel is the grey.
            grey = std::max(
                {grey, std::abs(double(int(gpu.bytes[4 * i])) - double(int(gpu.bytes[4 * i + 1]))),
                 std::abs(double(int(gpu.bytes[4 * i])) - double(int(gpu.bytes[4 * i + 2])))});
        }
        const double rmse = std::sqrt(sum / double(3 * std::max<uint64_t>(ref.compared, 1)));
        std::printf("[ measured ] fbm baked 128^3, %s: RMSE %.3f, max %.0f (8-bit sRGB units) "
                    "over %llu pixels; max |r - g|, |r - b| %.0f\n",
                    precision.c_str(), rmse, worst, (unsigned long long)ref.compared, grey);
        EXPECT_GT(ref.compared, 5000u);
        EXPECT_EQ(grey, 0.0) << precision;
        return rmse;
    };
    const double half = errors("half"), byte = errors("byte");
    EXPECT_LT(half, 1.5);
    EXPECT_LT(byte, half + 0.6);
}

// Seams: on the cube (each face its own uv square) and the teapot (each Bezier patch its own),
// adjacent pixels whose hits' uv jump (> 0.25 apart: a uv seam between them) are compared with
// adjacent pixels inside one uv chart (< 0.05 apart). In object space the texture is one field,
// so a seam pair differs as little as any neighbours; through the uv (solid_space = "uv") the
// two sides read unrelated parts of the field and differ by its spread. Both asserted; the
// object-space image also matches the CPU reference at the seam pixels (max one 8-bit step).
struct SeamContrast {
    double seam = 0, within = 0; // mean |colour difference| of neighbour pairs, 8-bit units
    size_t seamPairs = 0;
};

SeamContrast seamContrast(const ImageData& image, const std::vector<Hit>& hits) {
    SeamContrast c;
    size_t within = 0;
    auto pixel = [&](uint32_t x, uint32_t y) {
        const std::byte* p = &image.bytes[(size_t(y) * kSize + x) * 4];
        return glm::dvec3(double(int(p[0])), double(int(p[1])), double(int(p[2])));
    };
    for (uint32_t y = 0; y + 1 < kSize; ++y)
        for (uint32_t x = 0; x + 1 < kSize; ++x) {
            if (!interiorPixel(hits, kSize, kSize, x, y)) continue;
            for (auto [dx, dy] : {std::pair{1u, 0u}, std::pair{0u, 1u}}) {
                if (!interiorPixel(hits, kSize, kSize, x + dx, y + dy)) continue;
                const double jump =
                    glm::length(hits[y * kSize + x].uv - hits[(y + dy) * kSize + x + dx].uv);
                const glm::dvec3 d = glm::abs(pixel(x, y) - pixel(x + dx, y + dy));
                const double diff = (d.x + d.y + d.z) / 3.0;
                if (jump > 0.25) {
                    c.seam += diff;
                    ++c.seamPairs;
                } else if (jump < 0.05) {
                    c.within += diff;
                    ++within;
                }
            }
        }
    c.seam /= double(std::max<size_t>(c.seamPairs, 1));
    c.within /= double(std::max<size_t>(within, 1));
    return c;
}

TEST_F(SolidTextures, SeamlessInObjectSpaceSeamsThroughUv) {
    for (const char* shape : {"cube", "teapot"}) {
        const std::string extra = "solid_frequency = 4.0\n";
        const Scene object = solidScene(shape, "fbm", "forward", extra);
        const Scene uv = solidScene(shape, "fbm", "forward", extra + "solid_space = \"uv\"\n");
        const MeshInstance& instance = object.meshes[0];
        const Mesh mesh = meshOf(instance.shape);
        const std::vector<Hit> hits =
            MeshRaycaster(mesh, instance.transform()).castImage(object.camera, kSize, kSize);
        FrameRenderer objectRenderer(ctx(), allocator(), object);
        const ImageData objectImage = objectRenderer.render().display;
        FrameRenderer uvRenderer(ctx(), allocator(), uv);
        const ImageData uvImage = uvRenderer.render().display;
        const SeamContrast a = seamContrast(objectImage, hits), b = seamContrast(uvImage, hits);
        std::printf("[ measured ] %s, fbm: neighbour |difference| across a uv seam / inside a "
                    "chart (8-bit units, %zu seam pairs): object space %.2f / %.2f, through uv "
                    "%.2f / %.2f\n",
                    shape, a.seamPairs, a.seam, a.within, b.seam, b.within);
        EXPECT_GT(a.seamPairs, 40u) << shape;
        // Measured: cube 2.7 / 3.7 vs 22.9 / 2.1; teapot 4.3 / 3.3 vs 17.9 / 6.0 (its small
        // patches each span the whole uv square, so the field changes fast inside them too).
        EXPECT_LT(a.seam, 1.5 * a.within + 1.0) << shape;
        EXPECT_GT(b.seam, 2.5 * b.within) << shape;
        const Reference ref = solidReference(object);
        checkImage(std::string("solid_seam_") + shape, objectImage, ref.image,
                   Tolerance{1.5 / 255.0, 0.0, 1.0 / 255.0}, &ref.mask);
    }
}

// Procedural bump (bump's height = "solid"): the fbm texture as the height F = height_scale h(P)
// on the sphere, through a turned and scaled solid frame and a non-uniform model scale. The GPU
// uses the noise's analytic gradient (Fu = grad F . Pu); the CPU reference (bump_reference.h)
// takes every derivative by central differences of h(P(u, v)) in double and applies the
// lecture's N~ = Pu x Pv + Fu (N x Pv) + Fv (Pu x N). The GPU evaluates h at the rasterized
// (chordal) point with the sphere's exact Pu, Pv; the reference does the same (without that
// offset the two differ by the tessellation's sag: 0.15 degrees mean).
TEST_F(SolidTextures, ProceduralBumpNormalsMatchLectureFormula) {
    // fbm's grey value, marble's vein ramp input (a height that is not the colour), value
    // noise's and the 2D noise's grey values (their own analytic gradients).
    for (const std::string texture : {"fbm", "marble", "value-noise", "noise2d"}) {
        const glm::dvec3 scale(1.2, 0.9, 1.0);
        const std::string text = R"(
[camera]
position = [0.6, 1.2, 3.6]
target = [0.0, 0.0, 0.0]
fov = 40
[[mesh]]
shape = "sphere"
scale = [1.2, 0.9, 1.0]
[mesh.material]
technique = "bump"
texture = ")" + texture + R"("
height = "solid"
height_scale = 0.04
bump_view = "normals"
solid_frequency = 3.0
solid_rotate = [30.0, 10.0, 0.0]
solid_scale = [1.0, 1.5, 1.0]
solid_seed = 9
[output]
width = 128
height = 128
background = [0.0, 0.0, 0.0]
)";
        const Scene scene = checkedSceneFromText(text, "procedural-bump");
        const ImageData hdr = renderHdr(ctx(), allocator(), scene);
        const ref::SolidParams params = solidParams(scene.meshes[0].material);
        const SolidBumpErrors e = solidBumpErrors(scene, hdr, kSize, scale, [&](glm::dvec3 q) {
            return ref::solidHeight(texture, q, params).value;
        });
        const ErrorStats &lecture = e.lecture, &flipped = e.flipped, &tilt = e.tilt;
        const uint64_t over = e.over;
        std::printf(
            "[ measured ] procedural bump (%s height on the sphere): GPU normal vs the "
            "lecture's N~ from central differences, %llu pixels: max %.3f deg, mean %.4f deg; "
            "vs the flipped perturbation mean %.2f deg; mean bump tilt %.2f deg\n",
            texture.c_str(), (unsigned long long)lecture.pixels, lecture.max, lecture.mean(),
            flipped.mean(), tilt.mean());
        EXPECT_GT(lecture.pixels, 4000u);
        std::printf("[ measured ]   %s: %llu pixels off by > 0.25 deg\n", texture.c_str(),
                    (unsigned long long)over);
        // fbm: measured max 0.075 deg (the RGBA16F target's rounding). Marble's phase holds
        // turbulence, sum |n|, whose gradient jumps where a noise crosses 0: there the central
        // differences straddle the crease (measured: max 17 deg, at a few pixels of 7041).
        if (texture == "fbm") EXPECT_LT(lecture.max, 0.25);
        EXPECT_LT(double(over), 0.01 * double(lecture.pixels)) << texture;
        EXPECT_LT(lecture.mean(), 0.1);
        EXPECT_GT(tilt.mean(), 2.0);                  // the bumps tilt the normal visibly
        EXPECT_GT(flipped.mean(), 1.5 * tilt.mean()); // and the sign is the lecture's
    }
}

// checker3d, the 3D checkerboard (issue 20's list of solid textures): at every interior pixel
// the colour is the CPU's cell parity at the ray-cast object point, in the 2D checker's greys,
// on the sphere and on the teapot (no uv read). Per fragment the cell is exact, so only pixels
// within 1e-3 of a cell of a cell plane (where the rasterized and ray-cast points, ~1e-6 apart,
// may fall on either side) are left out. Baked (64^3 over [-1, 1]^3, grey, through its 3D mips),
// the trilinear taps blur the planes over a texel of the level read: with cubes of side 1 in the
// solid frame, pixels within 0.15 of a cell of a plane (≈ 0.13-0.18 object units, 2-3 texels of
// level 1) are left out, and the rest must be the same cell.
TEST_F(SolidTextures, Checker3dIsTheCellParityAtTheObjectPoint) {
    for (const char* shape : {"sphere", "teapot"})
        for (const bool baked : {false, true}) {
            const std::string extra =
                baked ? "solid_frequency = 1.0\nsolid_eval = \"baked\"\nsolid_resolution = 64\n"
                      : "solid_frequency = 3.0\n";
            const Scene scene = solidScene(shape, "checker3d", "forward", extra);
            FrameRenderer renderer(ctx(), allocator(), scene);
            const ImageData gpu = renderer.render().display;
            const MeshInstance& instance = scene.meshes[0];
            const std::vector<Hit> hits = MeshRaycaster(meshOf(shape), instance.transform())
                                              .castImage(scene.camera, kSize, kSize);
            const glm::dmat4 toFrame =
                glm::inverse(glm::dmat4(solidFrameToObject(instance.material)));
            const ref::SolidParams params = solidParams(instance.material);
            const double margin = baked ? 0.15 : 1e-3; // in cells
            uint64_t compared = 0, light = 0, wrong = 0, nearPlane = 0;
            int worst = 0;
            for (uint32_t y = 0; y < kSize; ++y)
                for (uint32_t x = 0; x < kSize; ++x) {
                    if (!interiorPixel(hits, kSize, kSize, x, y)) continue;
                    const glm::dvec3 q =
                        glm::dvec3(toFrame * glm::dvec4(hits[y * kSize + x].position, 1.0));
                    const glm::dvec3 c = q * params.frequency;
                    const glm::dvec3 off =
                        glm::abs(c - glm::floor(c + 0.5)); // to the nearest plane
                    if (std::min({off.x, off.y, off.z}) < margin) {
                        ++nearPlane;
                        continue;
                    }
                    const glm::dvec3 want = ref::solidTexture("checker3d", q, params);
                    const int wantByte = int(std::lround(255.0 * linearToSrgb(want.r)));
                    const uint8_t* got = gpu.data<uint8_t>() + (size_t(y) * kSize + x) * 4;
                    int d = 0;
                    for (int ch = 0; ch < 3; ++ch)
                        d = std::max(d, std::abs(int(got[ch]) - wantByte));
                    worst = std::max(worst, d);
                    wrong += d > 1;
                    light += wantByte > 128;
                    ++compared;
                }
            std::printf("[ measured ] checker3d on the %s, %s: %llu pixels compared (%llu light), "
                        "%llu within %.3g of a cell of a plane left out; %llu off by more than one "
                        "8-bit step, max %d\n",
                        shape, baked ? "baked 64^3" : "per fragment", (unsigned long long)compared,
                        (unsigned long long)light, (unsigned long long)nearPlane, margin,
                        (unsigned long long)wrong, worst);
            EXPECT_GT(compared, 500u) << shape;       // measured: 817 (the baked teapot) to 7,755
            EXPECT_GT(light, compared / 10) << shape; // both colours are there
            EXPECT_LT(light, compared - compared / 10) << shape;
            EXPECT_EQ(wrong, 0u) << shape << (baked ? " baked" : "");
        }
}

INSTANTIATE_TEST_SUITE_P(Kinds, SolidTextureCases,
                         ::testing::Values("noise", "fbm", "turbulence", "wood", "marble",
                                           "value-noise", "noise2d"));

} // namespace
} // namespace texel::test
