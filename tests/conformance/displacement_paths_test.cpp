// Displacement's two paths (tessellation and a vertex grid) draw the same image at the same
// effective resolution, also when the tessellated grid is over what one lavapipe draw can
// index (the technique splits it into draws, passes/displacement/patch_batches.h).
#include "passes/displacement/patch_batches.h"
#include "tests/conformance/displacement_scenes.h"
#include "tests/harness/image_check.h"

#include <cstdio>
#include <string>

namespace texel::test {
namespace {

// A displaced `shape` lit by one light and drawn in `size`^2 frames by tessellation (`tessKeys`)
// and by the vertex path (`vertexKeys`) gives the same image: within 4/255 but for 1.5 % of
// the pixels, RMSE 0.02. Measured on lavapipe: 0.8 % of the pixels over 4/255, RMSE 0.013
// (whole pixels flip on the bumpy outline, which the two triangulations place a fraction of a
// pixel apart).
void expectPathsAgree(Context& ctx, Allocator& allocator, const std::string& name,
                      const std::string& camera, const std::string& shape,
                      const std::string& material, const std::string& tessKeys,
                      const std::string& vertexKeys, uint32_t size) {
    const std::string light = "[[light]]\ntype = \"directional\"\ndirection = [-0.5, -0.6, "
                              "-0.7]\n";
    const auto draw = [&](const std::string& keys) {
        return renderFrame(
            ctx, allocator,
            sceneFromText(sceneText(camera, light + meshText(shape, material + keys), size), name));
    };
    const RenderResult tess = draw(tessKeys), vert = draw(vertexKeys);
    Tolerance t;
    t.threshold = 4.0 / 255.0;
    t.maxFractionOver = 0.015;
    t.maxRmse = 0.02;
    checkImage(name, tess.display, vert.display, t);
}

// Tessellation at level L on P x P patches and the vertex path's grid of P L cells place the
// same vertices (fractional-odd spacing is even at odd integer levels); the images differ only
// where the two split a cell's quad along different diagonals.
TEST_F(Displacement, TessellationAndVertexPathsAgreeAtEqualResolution) {
    expectPathsAgree(ctx(), allocator(), "displacement_paths",
                     cameraText({0.5f, 1.0f, 3.0f}, {0, 0, 0}, 40), "sphere",
                     "height = \"sine\"\nuv_scale = [8.0, 4.0]\nheight_scale = 0.2\n"
                     "height_bias = -0.5\nspecular = 0.2\n",
                     "tess_patches = 16\ntess_uniform_level = 5.0\n",
                     "displacement_path = \"vertex\"\nvertex_grid = 80\n", 160);
}

// lavapipe numbers a draw's tessellated vertices with 16-bit indices (patch_batches.h): 5 x 5
// patches at level 63 make 102 400 points, over the 65 536 one draw can index, so the technique
// splits them (into a draw per patch, its batch size). In one draw the later patches' triangles
// join the wrong vertices (flat sheets across the plane). The image must match the vertex path's
// grid of the same points (5 x 63 cells), as in the test above; at 96 x 96 the tessellation stays
// cheap.
TEST_F(Displacement, TessellationOverLavapipesIndexLimitDrawsWhole) {
    const uint32_t points = 25 * quadDomainPointBound(63.0f, TessSpacing::FractionalOdd, 64);
    std::printf("[ measured ] 5 x 5 patches at level 63: %u tessellated points (one draw can "
                "index %u), drawn in %zu draws\n",
                points, kTessIndexLimit, patchBatches(25, points / 25).size());
    EXPECT_GT(points, kTessIndexLimit) << "the case should exceed lavapipe's index range";
    expectPathsAgree(ctx(), allocator(), "displacement_index_limit",
                     cameraText({0.2f, 2.0f, 1.5f}, {0, 0, 0}, 55), "plane",
                     "height = \"dome\"\nuv_scale = [3.0, 3.0]\nheight_scale = 0.15\n"
                     "specular = 0.2\n",
                     "tess_patches = 5\ntess_uniform_level = 63.0\n",
                     "displacement_path = \"vertex\"\nvertex_grid = 315\n", 96);
}

} // namespace
} // namespace texel::test
