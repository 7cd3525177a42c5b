// The fur's shell count on lavapipe: N and 2N shells converge (the difference falls as N
// grows); level of detail keeps the picture with fewer shells and does not pop.
#include "tests/conformance/fur_scenes.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace texel::test {
namespace {

// The mean over the picture of |a - b| in red.
double meanAbsDifference(const ImageData& a, const ImageData& b) {
    double sum = 0;
    for (uint32_t y = 0; y < a.height; ++y)
        for (uint32_t x = 0; x < a.width; ++x)
            sum += std::abs(hdrTexel(a, x, y).r - hdrTexel(b, x, y).r);
    return sum / (double(a.width) * a.height);
}

// Level of detail: at 6 units with fur_lod_distance 2, the 32 shells become 10.7, each more
// opaque: the picture stays close to all 32 shells'; and where N' crosses 11 (the camera moving
// 0.4 % of its distance) the picture changes no more than the move changes it without LOD.
TEST_F(Fur, LevelOfDetailThinsShellsWithoutPopping) {
    const auto render = [&](double distance, bool lod) {
        char camera[64];
        std::snprintf(camera, sizeof camera, "camera.position=[0.0, 0.0, %.6f]", distance);
        return renderHdr(
            ctx(), allocator(),
            furScene(lengthMapScene("none"), "fur_lod",
                     {camera, "mesh.0.material.fur_length_variation=0.3",
                      std::string("mesh.0.material.fur_lod_distance=") + (lod ? "2" : "0")}));
    };
    const ImageData full = render(6.0, false), lod = render(6.0, true);
    const double covered = meanRed(full);
    const double thinned = meanAbsDifference(full, lod);
    const double d1 = 64.0 / 11.02, d2 = 64.0 / 10.98; // N' = 11.02 and 10.98
    const double popLod = meanAbsDifference(render(d1, true), render(d2, true));
    const double popFull = meanAbsDifference(render(d1, false), render(d2, false));
    std::printf("[ measured ] 10.7 of 32 shells at 6 units: mean |difference| %.5f (the mean "
                "coverage is %.4f); across N' = 11: %.5f with LOD, %.5f without (the move "
                "alone)\n",
                thinned, covered, popLod, popFull);
    EXPECT_LT(thinned, 0.1 * covered);
    EXPECT_LT(popLod, 2.0 * popFull + 1e-4);
}

TEST_F(Fur, MoreShellsConverge) {
    std::vector<ImageData> frames;
    const std::vector<int> counts = {8, 16, 32, 64};
    for (int n : counts)
        frames.push_back(renderHdr(ctx(), allocator(),
                                   furScene(lengthMapScene("none"), "fur_shells",
                                            {"mesh.0.material.shells=" + std::to_string(n),
                                             "mesh.0.material.fur_length_variation=0.3",
                                             "output.width=128", "output.height=128"})));
    double previous = 1e30;
    for (size_t k = 0; k + 1 < frames.size(); ++k) {
        const double mean = meanAbsDifference(frames[k], frames[k + 1]);
        std::printf("[ measured ] shells %d vs %d: mean |difference| %.5f\n", counts[k],
                    counts[k + 1], mean);
        EXPECT_LT(mean, previous) << counts[k] << " vs " << counts[k + 1];
        previous = mean;
    }
}

} // namespace
} // namespace texel::test
