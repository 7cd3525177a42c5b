#include "tools/texel-view/frame_record.h"

#include "engine/core/error.h"
#include "engine/render/pipeline_count.h"
#include "engine/vk/check.h"
#include "tools/texel-view/shadow_layers.h"

#include <imgui.h>

namespace texel {

std::unique_ptr<Readback> recordFrame(ViewerSession& s, RenderGraph& graph, uint32_t image,
                                      bool screenshot) {
    const Swapchain& swapchain = s.presenter.swapchain();
    FrameRenderer& renderer = *s.renderer;
    // The acquire semaphore is waited at colour output, so the layout change from UNDEFINED
    // must come after that stage.
    ImageState acquired{VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_NONE,
                        VK_IMAGE_LAYOUT_UNDEFINED};
    ImageHandle target = graph.importImage("swapchain", swapchain.image(image), acquired);
    ImageHandle hdr, depth;
    FrameRenderer::FrameShared shared;
    // The opaque docked panel hides part of the window: the frame draws only the rest.
    const ImDrawData& panel = *ImGui::GetDrawData();
    const std::optional<VkRect2D> visible =
        s.panel.visibleArea(swapchain.extent(), panel.FramebufferScale.x, panel.FramebufferScale.y);
    s.panel.printVisible(visible);
    ImageHandle display =
        renderer.addFrame(graph, swapchain.extent(), target, &hdr, &depth, &shared, visible);
    // A scene replaced since the source was picked may lack it: the final picture then.
    try {
        DebugViewPass::checkSource(s.panel.debug, renderer.gpuScene(), shadowLayerCount(s.scene()));
    } catch (const InputError&) {
        s.panel.debug = DebugSource{};
    }
    const ImageHandle frameDisplay = display;
    display = s.debugView->record(graph, s.panel.debug, display,
                                  DebugInputs{hdr, depth, shared.shadowMaps, &shared.scene},
                                  renderer.gpuScene(), renderer.camera());
    // The panel draws in the rendering of the pass before it: with direct display that pass
    // rendered the display with the main view's depth, so the panel declares it too.
    const bool withDepth = display == frameDisplay && renderer.drawsDisplayDirectly();
    display = s.overlay->record(graph, display, panel, withDepth ? depth : ImageHandle{});
    std::unique_ptr<Readback> shot;
    if (screenshot)
        shot = std::make_unique<Readback>(s.allocator, graph, display, swapchain.image(image).desc,
                                          "screenshot");
    graph.exportImage(display, Access::Present);

    const VkCommandBuffer cmd = s.presenter.cmd();
    TEXEL_VK(vkResetCommandBuffer(cmd, 0));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    TEXEL_VK(vkBeginCommandBuffer(cmd, &begin));
    {
        NoPipelineCreation noCompiles("texel-view's frame recording");
        graph.execute(s.ctx, s.allocator, cmd, s.timer.available() ? &s.timer : nullptr);
    }
    TEXEL_VK(vkEndCommandBuffer(cmd));
    return shot;
}

} // namespace texel
