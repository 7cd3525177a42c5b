// texel-view's panel on the GPU, without a window (issue 22: "the panel costs <= 5 % of the
// frame at 1280x720"): the default scene's frame as texel-view records it (direct display into
// an 8-bit sRGB target, the panel drawn in the frame's rendering), with and without the panel,
// the frame drawn only beside the opaque docked panel (what texel-view records: the user's
// cost), and the panel alone over a cleared target. Each case is a whole command buffer timed by
// its GPU timestamps (the one figure lavapipe gets right for graphics work), cases in turn so load
// from other processes hits them alike; printed as medians and ratios of this run.
//   build/tools/texel-bench-panel [--benchmark_filter=...]
#include "bench_util.h"
#include "engine/graph/transient_cache.h"
#include "engine/resources/sampler_cache.h"
#include "engine/scene/scene_loader.h"
#include "frame_cases.h"
#include "passes/frame/frame_renderer.h"
#include "passes/technique.h"
#include "tools/texel-view/overlay_pass.h"
#include "tools/texel-view/viewer_panel.h"

#include <imgui.h>

#include <memory>
#include <optional>

namespace texel {
namespace {

constexpr uint32_t kWidth = 1280, kHeight = 720;
constexpr VkFormat kDisplay = VK_FORMAT_B8G8R8A8_SRGB; // what texel-view's swapchain picks

// The panel's layouts measured: as texel-view lays it out, and two with fewer panel pixels
// (issue 22's second candidate): the Timings section collapsed ("compact"), and that 280 pixels
// wide instead of 360 ("narrow"), both still docked to the left edge at the window's height.
enum class Layout { Viewer, Compact, Narrow };

// An ImGui context without a window: the panel laid out at this size. Contexts after the first
// share its font atlas, so the overlay's atlas (uploaded from the first) fits them all.
struct HeadlessPanel {
    HeadlessPanel(ImFontAtlas* shared, Layout layout) : layout_(layout) {
        context_ = ImGui::CreateContext(shared); // current only when it is the first
        ImGui::SetCurrentContext(context_);
        ImGui::StyleColorsDark();
        ImGuiIO& io = ImGui::GetIO();
        io.DisplaySize = ImVec2(float(kWidth), float(kHeight));
        io.IniFilename = nullptr;
    }
    ~HeadlessPanel() { ImGui::DestroyContext(context_); }
    // One frame of the panel for `scene` (a few frames first: ImGui settles window sizes).
    const ImDrawData& layout(const Scene& scene) {
        ImGui::SetCurrentContext(context_);
        for (int i = 0; i < 3; ++i) {
            ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
            ImGui::NewFrame();
            if (i > 0 && layout_ != Layout::Viewer) {
                // The same window appended to before the panel draws: its header state and size.
                ImGui::Begin("texel");
                ImGui::GetStateStorage()->SetInt(ImGui::GetID("Timings"), 0);
                ImGui::End();
                if (layout_ == Layout::Narrow)
                    ImGui::SetWindowSize("texel", ImVec2(280, float(kHeight)));
            }
            panel.draw(scene);
            ImGui::Render();
        }
        return *ImGui::GetDrawData();
    }
    // The pixels the panel's triangles cover, overlaps counted again (what is rasterized).
    static double drawnPixels(const ImDrawData& d) {
        double area = 0;
        for (int l = 0; l < d.CmdListsCount; ++l) {
            const ImDrawList& list = *d.CmdLists[l];
            for (int i = 0; i + 2 < list.IdxBuffer.Size; i += 3) {
                const ImVec2 a = list.VtxBuffer[list.IdxBuffer[i]].pos,
                             b = list.VtxBuffer[list.IdxBuffer[i + 1]].pos,
                             c = list.VtxBuffer[list.IdxBuffer[i + 2]].pos;
                area += std::abs((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y)) / 2;
            }
        }
        return area;
    }
    void makeCurrent() { ImGui::SetCurrentContext(context_); }
    ViewerPanel panel;

  private:
    ImGuiContext* context_ = nullptr;
    Layout layout_;
};

struct PanelCases {
    PanelCases() : scene(loadScene("default")) {
        checkTechniques(scene);
        FrameRendererOptions options;
        options.directDisplay = true;
        renderer = std::make_unique<FrameRenderer>(bench::device().ctx, bench::device().allocator,
                                                   scene, kDisplay, options);
        for (Layout l : {Layout::Viewer, Layout::Compact, Layout::Narrow})
            panels.push_back(std::make_unique<HeadlessPanel>(
                panels.empty() ? nullptr : ImGui::GetIO().Fonts, l));
        // The overlays build the (shared) font atlas and upload it, before any layout.
        panels.front()->makeCurrent();
        overlay = std::make_unique<OverlayPass>(bench::device().ctx, bench::device().allocator,
                                                samplers, kDisplay);
        unormOverlay = std::make_unique<OverlayPass>(bench::device().ctx, bench::device().allocator,
                                                     samplers, VK_FORMAT_B8G8R8A8_UNORM);
        for (auto& panel : panels)
            drawData.push_back(&panel->layout(scene));
        panels.front()->makeCurrent(); // OverlayPass::record reads the atlas's white texel
    }
    // The frame (withFrame) and/or panel `layout` (when withPanel) into one sRGB target; GPU
    // ms. With `beside`, the frame draws only the part the opaque docked panel leaves visible,
    // as texel-view records it (ViewerPanel::visibleArea).
    double frame(bool withFrame, bool withPanel, VkFormat format = kDisplay, bool beside = false,
                 Layout layout = Layout::Viewer) {
        const size_t l = size_t(layout);
        RenderGraph graph;
        graph.useTransientCache(cache);
        ImageHandle display =
            graph.createImage("display", ImageDesc{ImageKind::Image2D, format, kWidth, kHeight, 1,
                                                   1, 1, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT});
        ImageHandle depth;
        if (withFrame) {
            const std::optional<VkRect2D> visible =
                beside ? panels[l]->panel.visibleArea({kWidth, kHeight}) : std::nullopt;
            display = renderer->addFrame(graph, {kWidth, kHeight}, display, nullptr, &depth,
                                         nullptr, visible);
        } else {
            struct Data {
                ImageHandle out;
            };
            display = graph
                          .addPass<Data>(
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
                          ->record(graph, display, *drawData[l], depth);
        graph.exportImage(display, Access::SampledFragment);
        RunOptions run;
        run.timings = true;
        return bench::gpuMs(graph.run(bench::device().ctx, bench::device().allocator, run));
    }

    Scene scene;
    SamplerCache samplers{bench::device().ctx};
    std::unique_ptr<FrameRenderer> renderer;
    std::vector<std::unique_ptr<HeadlessPanel>> panels; // by Layout
    std::vector<const ImDrawData*> drawData;            // by Layout
    std::unique_ptr<OverlayPass> overlay, unormOverlay;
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
        {"frame beside panel", [&p] { return p.frame(true, false, kDisplay, true); }},
        {"frame beside panel + panel", [&p] { return p.frame(true, true, kDisplay, true); }},
        {"frame beside compact + compact",
         [&p] { return p.frame(true, true, kDisplay, true, Layout::Compact); }},
        {"frame beside narrow + narrow",
         [&p] { return p.frame(true, true, kDisplay, true, Layout::Narrow); }},
        {"clear", [&p] { return p.frame(false, false); }},
        {"clear + panel", [&p] { return p.frame(false, true); }},
        {"clear + compact",
         [&p] { return p.frame(false, true, kDisplay, false, Layout::Compact); }},
        {"clear + narrow", [&p] { return p.frame(false, true, kDisplay, false, Layout::Narrow); }},
        {"clear + panel unorm", [&p] { return p.frame(false, true, VK_FORMAT_B8G8R8A8_UNORM); }},
    };
    bench::runCases(state, cases);
}
BENCHMARK(BM_Panel)->Iterations(15)->UseManualTime()->Unit(benchmark::kMillisecond);

// The share of the screen a layout leaves visible (1 when it covers nothing as one rectangle).
double shownFraction(Layout layout) {
    const std::optional<VkRect2D> v =
        panelCases().panels[size_t(layout)]->panel.visibleArea({kWidth, kHeight});
    return v ? double(v->extent.width) * v->extent.height / (double(kWidth) * kHeight) : 1.0;
}

void printTable() {
    const double frame = bench::median("frame");
    if (frame <= 0) return;
    const double clear = bench::median("clear");
    std::printf("\nMedians of this run (GPU ms), default scene %ux%u, direct display\n\n"
                "| case | GPU ms | / frame |\n|---|---|---|\n",
                kWidth, kHeight);
    for (const char* c :
         {"frame", "frame + panel", "frame beside panel", "frame beside panel + panel",
          "frame beside compact + compact", "frame beside narrow + narrow", "clear",
          "clear + panel", "clear + compact", "clear + narrow", "clear + panel unorm"})
        std::printf("| %s | %.2f | %.3fx |\n", c, bench::median(c), bench::median(c) / frame);
    std::printf("\n| layout | vertices | indices | pixels rasterized (overlaps again) | "
                "screen left visible | alone over a clear (ms) | the frame beside it + it |\n"
                "|---|---|---|---|---|---|---|\n");
    const char* names[] = {"as texel-view (panel)", "compact", "narrow"};
    const char* alone[] = {"clear + panel", "clear + compact", "clear + narrow"};
    const char* beside[] = {"frame beside panel + panel", "frame beside compact + compact",
                            "frame beside narrow + narrow"};
    for (size_t l = 0; l < 3; ++l) {
        const ImDrawData& d = *panelCases().drawData[l];
        std::printf("| %s | %d | %d | %.0f | %.1f %% | %.2f | %+.1f %% |\n", names[l],
                    d.TotalVtxCount, d.TotalIdxCount, HeadlessPanel::drawnPixels(d),
                    100.0 * shownFraction(Layout(l)), bench::median(alone[l]) - clear,
                    100.0 * (bench::median(beside[l]) / frame - 1.0));
    }
    const double withPanel = bench::median("frame + panel"),
                 besideAlone = bench::median("frame beside panel"),
                 besidePanel = bench::median("frame beside panel + panel");
    std::printf("\nwhat the panel costs to draw: over the whole frame %+.1f %%, alone over a clear "
                "%.2f ms (%.2f ms into B8G8R8A8_UNORM)\n",
                100.0 * (withPanel / frame - 1.0), bench::median("clear + panel") - clear,
                bench::median("clear + panel unorm") - clear);
    std::printf("what the user pays: the frame drawn only beside the opaque docked panel %.3fx, "
                "with the panel over it %.3fx the frame without the panel (%+.1f %%)\n",
                besideAlone / frame, besidePanel / frame, 100.0 * (besidePanel / frame - 1.0));
}

} // namespace
} // namespace texel

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    texel::printTable();
    return 0;
}
