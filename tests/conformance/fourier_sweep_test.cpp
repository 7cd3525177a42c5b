// Sweeps (texture = "sweep", engine/scene/solid_texture.h): a 2D profile extruded along the solid
// frame's y axis or revolved about it, through the material module on lavapipe, against a CPU
// evaluation: the ray-cast object point moved into the solid frame, s = (q.x, q.z) or
// (|q.xz|, q.y), and the CPU function texture (engine/reference/mapping_textures.h) at s.
#include "engine/mesh/shapes.h"
#include "engine/reference/mapping_textures.h"
#include "engine/scene/scene_loader.h"
#include "engine/scene/solid_texture.h"
#include "passes/technique.h"
#include "tests/conformance/frame_readback.h"
#include "tests/conformance/mapping_raycast.h"
#include "tests/conformance/plane_normals.h"
#include "tests/conformance/solid_frame_scene.h"
#include "tests/harness/gpu_test.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace texel::test {
namespace {

class Sweeps : public GpuTest {};

constexpr uint32_t kSize = 128;

Scene sweepScene(const std::string& shape, const std::string& mode, const std::string& profile) {
    return solidFrameScene(shape,
                           "texture = \"sweep\"\nsweep_mode = \"" + mode +
                               "\"\nsweep_profile = \"" + profile + "\"\n",
                           "sweep", kSize);
}

// The profile coordinate of object point p: the sweep's formula, written here from its doc.
glm::dvec2 sweepCoordinate(const Material& m, glm::dvec3 p, bool revolve) {
    const glm::dvec3 q =
        glm::dvec3(glm::inverse(glm::dmat4(solidFrameToObject(m))) * glm::dvec4(p, 1.0));
    return revolve ? glm::dvec2(std::sqrt(q.x * q.x + q.z * q.z), q.y) : glm::dvec2(q.x, q.z);
}

// The checker's edges are where 8 s crosses an integer: a pixel within 2e-3 cells of one may
// land on either side (the rasterized point differs from the ray cast's by ~1e-6 object units,
// through the frame's scale). The rest must match to the RGBA16F target's rounding.
TEST_F(Sweeps, ExtrudedAndRevolvedCheckerMatchCpu) {
    for (const char* mode : {"extrude", "revolve"}) {
        const Scene scene = sweepScene("sphere", mode, "checker");
        const ImageData hdr = renderHdr(ctx(), allocator(), scene);
        const MeshInstance& instance = scene.meshes[0];
        const std::vector<Hit> hits =
            MeshRaycaster(makeSphere(), instance.transform()).castImage(scene.camera, kSize, kSize);
        ErrorStats e;
        size_t edges = 0, light = 0;
        for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = 0; x < kSize; ++x) {
                if (!interiorPixel(hits, kSize, kSize, x, y)) continue;
                const glm::dvec2 s =
                    sweepCoordinate(instance.material, hits[y * kSize + x].position,
                                    std::string(mode) == "revolve");
                const glm::dvec2 cells = 8.0 * s;
                const glm::dvec2 edge = glm::abs(cells - glm::round(cells));
                if (std::min(edge.x, edge.y) < 2e-3) {
                    ++edges;
                    continue;
                }
                const glm::dvec3 want = ref::functionTexture("checker", s, glm::dvec2(0.0));
                const glm::dvec4 got = hdrTexel(hdr, x, y);
                light += want.x > 0.5;
                double d = 0;
                for (int c = 0; c < 3; ++c)
                    d = std::max(d, std::abs(got[c] - want[c]) / std::max(want[c], 1e-3));
                e.add(d);
            }
        std::printf("[ measured ] sweep %s of the checker on the sphere: GPU vs CPU over %llu "
                    "pixels (%zu light, %zu at cell edges skipped): max relative error %.2e, "
                    "mean %.2e\n",
                    mode, (unsigned long long)e.pixels, light, edges, e.max, e.mean());
        EXPECT_GT(e.pixels, 5000u) << mode;
        EXPECT_GT(light, e.pixels / 4) << mode; // both colours appear
        EXPECT_LT(light, 3 * e.pixels / 4) << mode;
        EXPECT_LT(e.max, 1e-3) << mode; // RGBA16F: 2^-11 relative
    }
}

// The revolved profile depends on the distance from the axis and the height only: turning the
// mesh about the frame's axis (here the frame is the object's, y up) leaves the image of a
// sphere unchanged, while the extruded one changes.
TEST_F(Sweeps, RevolvedIsSymmetricAboutTheAxis) {
    auto render = [&](const std::string& mode, float turn) {
        Scene scene = sweepScene("sphere", mode, "stripes");
        Material& m = scene.meshes[0].material;
        m.solidTranslate = glm::vec3(0.0f);
        m.solidRotate = glm::vec3(0.0f);
        m.solidScale = glm::vec3(1.0f);
        scene.meshes[0].rotate = glm::vec3(0.0f, turn, 0.0f);
        return renderHdr(ctx(), allocator(), scene);
    };
    auto difference = [](const ImageData& a, const ImageData& b) {
        double sum = 0;
        size_t n = 0;
        for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = 0; x < kSize; ++x) {
                const glm::dvec4 p = hdrTexel(a, x, y), q = hdrTexel(b, x, y);
                sum += std::abs(p.r - q.r), ++n;
            }
        return n ? sum / double(n) : 0.0;
    };
    const double revolved = difference(render("revolve", 0.0f), render("revolve", 37.0f));
    const double extruded = difference(render("extrude", 0.0f), render("extrude", 37.0f));
    std::printf("[ measured ] sphere turned 37 deg about the sweep axis: mean |change| revolved "
                "%.2e, extruded %.2e\n",
                revolved, extruded);
    // Revolved: only pixels at stripe edges, where the turned facets' chords move the point.
    EXPECT_GT(extruded, 4.0 * revolved);
}

} // namespace
} // namespace texel::test
