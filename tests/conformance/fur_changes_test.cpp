// Fur frames as values and pipelines: a render is deterministic; per-draw strand choices are
// pipeline variants while lengths and shell counts are values (a live change's frame equals a
// fresh renderer's); bad parameters are one-line input errors.
#include "engine/core/error.h"
#include "passes/frame/frame_renderer.h"
#include "passes/technique.h"
#include "tests/conformance/fur_scenes.h"

#include <cstdio>
#include <string>
#include <vector>

namespace texel::test {
namespace {

TEST_F(Fur, RendersAreDeterministic) {
    const Scene scene = furScene(shadowScene(), "fur_determinism");
    const ImageData a = renderHdr(ctx(), allocator(), scene);
    const ImageData b = renderHdr(ctx(), allocator(), scene);
    EXPECT_EQ(a.bytes, b.bytes);
}

// The strand function's numbers are specialization constants (a pipeline per combination, no
// run-time branch on them); fur_length, fur_gravity and shells are push constants and the
// instance count. One live renderer takes the changes in turn (each one's pipelines counted),
// and after each its frame equals a fresh renderer's of the scene with every change so far: a
// live renderer per change cost six more renderers' pipelines, most of this test's time.
TEST_F(Fur, StrandChoicesArePipelineVariantsAndLengthsAreValues) {
    FrameRenderer live(ctx(), allocator(), furScene(shadowScene(), "fur_live"));
    live.render();
    std::vector<std::string> applied;
    const auto change = [&](const std::string& c) {
        const uint64_t created = live.apply({c}).pipelinesCreated;
        applied.push_back(c);
        RenderRequest request;
        request.readHdr = true;
        const ImageData after = live.render(request).hdr;
        const ImageData fresh =
            renderHdr(ctx(), allocator(), furScene(shadowScene(), "fur_live", applied));
        EXPECT_EQ(after.bytes, fresh.bytes) << c;
        std::printf("[ measured ] %s: %llu pipelines created\n", c.c_str(),
                    (unsigned long long)created);
        return created;
    };
    for (const char* c : {"mesh.1.material.fur_taper=0.3", "mesh.1.material.fur_density=20",
                          "mesh.1.material.fur_ao=0.1"})
        EXPECT_GE(change(c), 1u) << c;
    for (const char* c : {"mesh.1.material.fur_length=0.2", "mesh.1.material.shells=12",
                          "mesh.1.material.fur_gravity=1"})
        EXPECT_EQ(change(c), 0u) << c;
}

TEST_F(Fur, BadParametersAreOneLineInputErrors) {
    for (const char* bad :
         {"mesh.1.material.shells=0", "mesh.1.material.shells=257",
          "mesh.1.material.fur_length=-0.1", "mesh.1.material.fur_single_shell=40"}) {
        try {
            Scene scene = furScene(shadowScene(), "fur_bad", {bad});
            checkTechniques(scene);
            ADD_FAILURE() << bad << " was accepted";
        } catch (const InputError& e) {
            std::printf("[ message ] %s -> %s\n", bad, e.what());
            EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
        }
    }
}

} // namespace
} // namespace texel::test
