// texel-view's panel on the GPU, without a window (issue 22: "the panel costs <= 5 % of the
// frame at 1280x720"): the default scene's frame as texel-view records it (direct display into
// an 8-bit sRGB target, the panel drawn in the frame's rendering), with and without the panel,
// and the panel alone over a cleared target. Each case is a whole command buffer timed by its
// GPU timestamps (the one figure lavapipe gets right for graphics work), cases in turn so load
// from other processes hits them alike; printed as medians and ratios of this run.
//   build/tools/texel-bench-panel [--benchmark_filter=...]
#include "bench_util.h"
#include "engine/graph/transient_cache.h"
#include "engine/scene/scene_loader.h"
#include "engine/resources/sampler_cache.h"
#include "frame_cases.h"
#include "passes/frame/frame_renderer.h"
#include "passes/technique.h"
#include "tools/texel-view/overlay_pass.h"
#include "tools/texel-view/viewer_panel.h"

#include <imgui.h>

#include <memory>

namespace texel {
namespace {

constexpr uint32_t kWidth = 1280, kHeight = 720;
constexpr VkFormat kDisplay = VK_FORMAT_B8G8R8A8_SRGB; // what texel-view's swapchain picks

// An ImGui context without a window: the panel laid out as texel-view lays it out at this size.
struct HeadlessPanel {
    HeadlessPanel() {
        ImGui::CreateContext();
        ImGui::StyleColorsDark();
        ImGuiIO& io = ImGui::GetIO();
        io.DisplaySize = ImVec2(float(kWidth), float(kHeight));
        io.IniFilename = nullptr;
    }
    ~HeadlessPanel() { ImGui::DestroyContext(); }
    // One frame of the panel for `scene` (a few frames first: ImGui settles window sizes).
    const ImDrawData& layout(const Scene& scene) {
        for (int i = 0; i < 3; ++i) {
            ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
            ImGui::NewFrame();
            panel.draw(scene);
            ImGui::Render();
        }
        return *ImGui::GetDrawData();
    }
    ViewerPanel panel;
};

struct PanelCases {
    PanelCases() : scene(loadScene("default")) {
        checkTechniques(scene);
        FrameRendererOptions options;
        options.directDisplay = true;
        renderer = std::make_unique<FrameRenderer>(bench::device().ctx, bench::device().allocator,
                                                   scene, kDisplay, options);
        overlay = std::make_unique<OverlayPass>(bench::device().ctx, bench::device().allocator,
                                                samplers, kDisplay);
        unormOverlay = std::make_unique<OverlayPass>(bench::device().ctx, bench::device().allocator,
                                                     samplers, VK_FORMAT_B8G8R8A8_UNORM);
        drawData = &imgui.layout(scene);
    }
    // The frame (withFrame) and/or the panel (withPanel) into one sRGB target; GPU ms.
    double frame(bool withFrame, bool withPanel, VkFormat format = kDisplay) {
        RenderGraph graph;
        graph.useTransientCache(cache);
        ImageHandle display = graph.createImage(
            "display", ImageDesc{ImageKind::Image2D, format, kWidth, kHeight, 1, 1, 1,
                                 VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT});
        ImageHandle depth;
        if (withFrame) {
            display = renderer->addFrame(graph, {kWidth, kHeight}, display, nullptr, &depth);
        } else {
            struct Data {
                ImageHandle out;
            };
            display = graph.addPass<Data>(
                               "clear", PassKind::Graphics,
                               [&](PassBuilder& b, Data& d) {
                                   d.out = b.colorAttachment(
                                       display, AttachmentLoad::clearColor(0.2f, 0.2f, 0.3f, 1));
                               },
                               [](const PassResources&, const Data&, VkCommandBuffer) {})
                          .out;
        }
        if (withPanel)
            display = (format == kDisplay ? overlay : unormOverlay)
                          ->record(graph, display, *drawData, depth);
        graph.exportImage(display, Access::SampledFragment);
        RunOptions run;
        run.timings = true;
        return bench::gpuMs(graph.run(bench::device().ctx, bench::device().allocator, run));
    }

    Scene scene;
    SamplerCache samplers{bench::device().ctx};
    std::unique_ptr<FrameRenderer> renderer;
    HeadlessPanel imgui;
    std::unique_ptr<OverlayPass> overlay, unormOverlay;
    const ImDrawData* drawData = nullptr;
    std::shared_ptr<TransientCache> cache = std::make_shared<TransientCache>();
};

PanelCases& panelCases() {
    static PanelCases c;
    return c;
}

void BM_Panel(benchmark::State& state) {
    PanelCases& p = panelCases();
    std::vector<bench::Case> cases = {
        {"frame", [&p] { return p.frame(true, false); }},
        {"frame + panel", [&p] { return p.frame(true, true); }},
        {"clear", [&p] { return p.frame(false, false); }},
        {"clear + panel", [&p] { return p.frame(false, true); }},
        {"clear + panel unorm", [&p] { return p.frame(false, true, VK_FORMAT_B8G8R8A8_UNORM); }},
    };
    bench::runCases(state, cases);
}
BENCHMARK(BM_Panel)->Iterations(15)->UseManualTime()->Unit(benchmark::kMillisecond);

void printTable() {
    const double frame = bench::median("frame"), withPanel = bench::median("frame + panel"),
                 clear = bench::median("clear"), clearPanel = bench::median("clear + panel");
    if (frame <= 0) return;
    const ImDrawData& d = *panelCases().drawData;
    std::printf("\nMedians of this run (GPU ms), default scene %ux%u, direct display, the panel as "
                "texel-view lays it out (%d vertices, %d indices)\n\n"
                "| case | GPU ms | / frame |\n|---|---|---|\n"
                "| frame | %.2f | 1 |\n| frame + panel | %.2f | %.3fx |\n"
                "| clear | %.2f | %.3fx |\n| clear + panel | %.2f | %.3fx |\n"
                "panel's cost in the frame: %+.1f %%; the panel alone over a clear: %.2f ms\n",
                kWidth, kHeight, d.TotalVtxCount, d.TotalIdxCount, frame, withPanel,
                withPanel / frame, clear, clear / frame, clearPanel, clearPanel / frame,
                100.0 * (withPanel / frame - 1.0), clearPanel - clear);
    std::printf("the panel alone over a clear into B8G8R8A8_UNORM (blended in gamma space, as "
                "ImGui's own backends do): %.2f ms\n",
                bench::median("clear + panel unorm") - clear);
}

} // namespace
} // namespace texel

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    texel::printTable();
    return 0;
}
