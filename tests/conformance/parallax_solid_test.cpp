// A solid texture through the parallax family (shaders/parallax/parallax.frag.glsl, albedo()):
// read at the hit's object point, the march's hit (s, z) mapped back to object space through
// the tangent frame, P = P0 + d z / (d . N) (P0 the mesh's point, d the view ray), so it lies in
// the relief and not on the mesh. On the cube's top face (a mesh: the shader's tangent frame
// from screen derivatives, TEXEL_SURFACE_MESH), per pixel: P0 and d from the pixel's ray, z from
// the GPU's hit view (parallax_view = "hit"), and the CPU's solid texture
// (engine/reference/solid_textures.h) at P against the GPU's albedo view (parallax_view =
// "albedo", unlit). The colour at the mesh point P0 is shown to differ (the test can tell).
#include "engine/reference/solid_textures.h"
#include "engine/scene/solid_texture.h"
#include "tests/conformance/camera_rays.h"
#include "tests/conformance/solid_reference_params.h"
#include "tests/harness/gpu_test.h"
#include "tests/harness/scene_render.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace texel::test {
namespace {

class ParallaxSolid : public GpuTest {};

constexpr uint32_t kSize = 128;

std::string cubeScene(const std::string& technique, const std::string& texture,
                      const std::string& view, const std::string& extra) {
    // 50 degrees off the top face's normal, from +z.
    return R"([camera]
position = [0.0, 2.92836, 2.29813]
target = [0.0, 1.0, 0.0]
fov = 40
[[mesh]]
shape = "cube"
[mesh.material]
technique = ")" +
           technique + R"("
texture = ")" +
           texture +
           R"("
ambient = 1.0
specular = 0.0
height = "sine"
uv_scale = [2.0, 2.0]
height_scale = 0.1
height_bias = -0.5
solid_frequency = 3.0
solid_seed = 5
solid_rotate = [10.0, 20.0, 0.0]
parallax_view = ")" +
           view + "\"\n" + extra + "\n" + blackOutput(kSize, kSize);
}

TEST_F(ParallaxSolid, ColourIsTheSolidTextureAtTheHitsObjectPoint) {
    const struct {
        const char* technique;
        const char* texture;
        const char* extra;
    } cases[] = {
        {"pom", "fbm", ""},
        {"relief", "marble", ""},
        {"parallax", "wood", ""},
        {"steep", "noise",
         "solid_eval = \"baked\"\nsolid_resolution = 128\nsolid_bake_extent = 1.2\n"
         "solid_mips = false\n"},
    };
    for (const auto& c : cases) {
        const Scene hitScene = checkedSceneFromText(
            cubeScene(c.technique, c.texture, "hit", c.extra), "parallax-solid");
        const Scene albedoScene = checkedSceneFromText(
            cubeScene(c.technique, c.texture, "albedo", c.extra), "parallax-solid");
        const ImageData hitView = renderHdr(ctx(), allocator(), hitScene);
        const ImageData albedoView = renderHdr(ctx(), allocator(), albedoScene);
        const Material& m = albedoScene.meshes[0].material;
        const glm::dmat4 toFrame = glm::inverse(glm::dmat4(solidFrameToObject(m)));
        const ref::SolidParams params = solidParams(m);
        const bool baked = std::string(c.extra).find("baked") != std::string::npos;
        // The top face y = 1 within 0.85 of its edges (the cube is the world: no transform).
        auto topPoint = [&](uint32_t x, uint32_t y, glm::dvec3& p, glm::dvec3& d) {
            const Ray r = pixelRay(albedoScene.camera, kSize, kSize, x, y);
            d = glm::dvec3(r.direction);
            if (d.y >= 0.0) return false;
            const double t = (1.0 - double(r.origin.y)) / d.y;
            p = glm::dvec3(r.origin) + t * d;
            return std::abs(p.x) < 0.85 && std::abs(p.z) < 0.85;
        };
        double worst = 0, sum = 0, atMesh = 0, offset = 0;
        size_t n = 0;
        for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = 0; x < kSize; ++x) {
                glm::dvec3 p0, d;
                if (!topPoint(x, y, p0, d)) continue;
                const glm::dvec4 h = hdrTexel(hitView, x, y);
                const double z = h.z; // the hit's height above the tangent plane
                const glm::dvec3 hitPoint = p0 + d * (z / d.y);
                auto solid = [&](glm::dvec3 p) {
                    return ref::solidTexture(c.texture, glm::dvec3(toFrame * glm::dvec4(p, 1.0)),
                                             params);
                };
                const glm::dvec3 want = solid(hitPoint);
                const glm::dvec3 got = glm::dvec3(hdrTexel(albedoView, x, y));
                const double e = glm::length(got - want) / std::sqrt(3.0);
                worst = std::max(worst, e), sum += e;
                atMesh += glm::length(got - solid(p0)) / std::sqrt(3.0);
                offset += glm::length(hitPoint - p0);
                ++n;
            }
        const double mean = sum / double(std::max<size_t>(n, 1));
        std::printf("[ measured ] %s, %s%s on the cube's top face, %zu pixels: GPU albedo vs the "
                    "CPU's texture at the hit's object point: max %.2e, mean %.2e (linear); at "
                    "the mesh point instead: mean %.3f; mean |hit - mesh point| %.3f\n",
                    c.technique, c.texture, baked ? " baked 128^3" : "", n, worst, mean,
                    atMesh / double(std::max<size_t>(n, 1)),
                    offset / double(std::max<size_t>(n, 1)));
        EXPECT_GT(n, 3000u) << c.technique;
        // Analytic: float evaluation at the rasterized point, z through a half (<= 2.5e-5 of
        // object units here). Baked: trilinear interpolation of level 0 of 128^3 over
        // [-1.2, 1.2]^3 (a texel 0.019 units, half the hit's mean offset from the mesh point),
        // h^2 |f''| / 8, so a smooth texture, one octave (4-octave fbm measured mean 5.6e-3,
        // marble 2.5e-2: their bakes' own error).
        EXPECT_LT(mean, baked ? 5e-3 : 5e-4) << c.technique;
        EXPECT_LT(worst, baked ? 5e-2 : 1e-2) << c.technique;
        EXPECT_GT(atMesh / double(std::max<size_t>(n, 1)), (baked ? 4.0 : 10.0) * mean)
            << c.technique;
    }
}

} // namespace
} // namespace texel::test
