// Several surface techniques in one frame (the built-in `compose` scene: forward and facets
// meshes, a shadow-casting sun). A mesh's pixels must not depend on which other techniques
// draw beside it: each mesh's pixels in the composed frame equal its solo render, exactly.
// And the frame's graph has one shadow pass that both technique passes read.
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/harness/gpu_test.h"

#include <cstdio>

namespace texel::test {
namespace {

class Compose : public GpuTest {};

constexpr uint32_t kWidth = 160, kHeight = 90;

std::vector<std::string> small(std::vector<std::string> more = {}) {
    more.push_back("output.width=" + std::to_string(kWidth));
    more.push_back("output.height=" + std::to_string(kHeight));
    return more;
}

ImageData renderScene(Context& ctx, Allocator& allocator, const Scene& scene) {
    FrameRenderer renderer(ctx, allocator, scene);
    return renderer.render().display;
}

bool sameRgb(const ImageData& a, const ImageData& b, size_t p) {
    for (int c = 0; c < 3; ++c)
        if (a.data<uint8_t>()[p * 4 + c] != b.data<uint8_t>()[p * 4 + c]) return false;
    return true;
}

TEST_F(Compose, EachMeshMatchesItsSoloRender) {
    // Shadows off: a solo mesh has no other casters, so its shadows would differ by design.
    const Scene composed = loadScene("compose", small({"light.0.shadow=false"}));
    ASSERT_EQ(composed.meshes.size(), 4u);
    const ImageData all = renderScene(ctx(), allocator(), composed);

    // Background render (no meshes) and each mesh alone.
    Scene empty = composed;
    empty.meshes.clear();
    const ImageData background = renderScene(ctx(), allocator(), empty);
    std::vector<ImageData> solo;
    for (size_t i = 0; i < composed.meshes.size(); ++i) {
        Scene one = composed;
        one.meshes = {composed.meshes[i]};
        solo.push_back(renderScene(ctx(), allocator(), one));
    }
    const size_t pixels = size_t(kWidth) * kHeight;
    for (size_t i = 0; i < solo.size(); ++i) {
        // A pixel is mesh i's alone where its solo render covers it and no other solo does.
        uint64_t owned = 0, differ = 0;
        for (size_t p = 0; p < pixels; ++p) {
            if (sameRgb(solo[i], background, p)) continue;
            bool others = false;
            for (size_t j = 0; j < solo.size(); ++j)
                others = others || (j != i && !sameRgb(solo[j], background, p));
            if (others) continue;
            ++owned;
            differ += !sameRgb(solo[i], all, p);
        }
        std::printf("[ measured ] compose mesh %zu (%s): %llu pixels of its own, %llu differ from "
                    "its solo render\n",
                    i, composed.meshes[i].material.technique.empty()
                           ? "forward"
                           : composed.meshes[i].material.technique.c_str(),
                    (unsigned long long)owned, (unsigned long long)differ);
        EXPECT_GT(owned, 100u) << "mesh " << i << " should be visible on its own";
        EXPECT_EQ(differ, 0u) << "mesh " << i;
    }
}

TEST_F(Compose, TechniquesAreDifferent) {
    // The facets cube is not what forward would draw: the composition is not one technique.
    const Scene mixed = loadScene("compose", small());
    const Scene forward = loadScene("compose", small({"mesh.2.material.technique=forward",
                                                      "mesh.3.material.technique=forward"}));
    const ImageData a = renderScene(ctx(), allocator(), mixed);
    // mesh.3's facets_view is a facets parameter: drop it with the technique.
    Scene f = forward;
    f.meshes[3].material.params = {};
    const ImageData b = renderScene(ctx(), allocator(), f);
    uint64_t differ = 0;
    for (size_t p = 0; p < size_t(kWidth) * kHeight; ++p)
        differ += !sameRgb(a, b, p);
    std::printf("[ measured ] compose: %llu pixels differ between mixed and all-forward\n",
                (unsigned long long)differ);
    EXPECT_GT(differ, 500u);
}

TEST_F(Compose, OneShadowPassFeedsBothTechniques) {
    const Scene scene = loadScene("compose", small());
    FrameRenderer renderer(ctx(), allocator(), scene);
    const RenderResult result = renderer.render();
    const std::string& dump = result.graphDump;
    std::printf("%s\n", dump.c_str());
    // The dump lists each kept pass as "pass N 'NAME' [KIND]" followed by its uses.
    auto block = [&](const std::string& name) {
        const size_t at = dump.find("'" + name + "' [");
        if (at == std::string::npos) return std::string();
        const size_t end = dump.find("\npass ", at);
        return dump.substr(at, end == std::string::npos ? std::string::npos : end - at);
    };
    const std::string shadow = block("shadow map light 0");
    ASSERT_FALSE(shadow.empty()) << "no shadow pass";
    EXPECT_EQ(dump.find("'shadow map light", dump.find("'shadow map light 0'") + 1),
              std::string::npos)
        << "one shadow pass only";
    EXPECT_NE(shadow.find("writes image 'shadow maps' v0->v1"), std::string::npos) << shadow;
    for (const char* technique : {"forward", "facets"}) {
        const std::string pass = block(technique);
        ASSERT_FALSE(pass.empty()) << technique;
        EXPECT_NE(pass.find("reads  image 'shadow maps' v1"), std::string::npos) << pass;
    }
}

} // namespace
} // namespace texel::test
