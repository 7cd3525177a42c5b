#pragma once
// PassBuilder: what a pass's setup uses to declare the resources it reads and writes.
//
// Every declaration is (handle, Access, Subresource); the Access names one row of the usage
// table (access.h), which is all the graph needs to derive barriers and layouts. read() returns
// the handle it was given; write() returns the NEXT version, which later passes must use.
// The conveniences (sample, colorAttachment, ...) are named by usage, as in Granite.
#include "engine/graph/compiled.h"
#include "engine/graph/handles.h"

#include <string>

namespace texel {

class RenderGraph;

class PassBuilder {
  public:
    ImageHandle read(ImageHandle image, Access access, Subresource range = {});
    [[nodiscard]] ImageHandle write(ImageHandle image, Access access, Subresource range = {});
    BufferHandle read(BufferHandle buffer, Access access);
    [[nodiscard]] BufferHandle write(BufferHandle buffer, Access access);

    // Sampled read in the shader stage `stage`: VERTEX, TESSELLATION_CONTROL,
    // TESSELLATION_EVALUATION, GEOMETRY, FRAGMENT or COMPUTE. A texture read in several stages
    // of one pass is declared once per stage.
    ImageHandle sample(ImageHandle image,
                       VkShaderStageFlagBits stage = VK_SHADER_STAGE_FRAGMENT_BIT,
                       Subresource range = {});
    // Storage-image read (imageLoad) in a compute pass, or with a graphics stage in any
    // graphics shader (StorageReadGraphics waits for all of them, like storage buffers do).
    ImageHandle storageRead(ImageHandle image, Subresource range = {});
    ImageHandle storageRead(ImageHandle image, VkShaderStageFlagBits stage, Subresource range = {});
    [[nodiscard]] ImageHandle storageWrite(ImageHandle image, Subresource range = {});
    [[nodiscard]] ImageHandle storageReadWrite(ImageHandle image, Subresource range = {});
    ImageHandle transferSrc(ImageHandle image, Subresource range = {});
    [[nodiscard]] ImageHandle transferDst(ImageHandle image, Subresource range = {});

    // Attachments of a Graphics pass: the graph begins dynamic rendering with them (in the
    // order declared) and always stores. `mip` picks the level rendered to. `layer` picks one
    // array layer or cube face: only that subresource is declared (so passes writing different
    // layers get per-layer barriers) and the graph renders through the Image's 2D view of it.
    // With allLayers the whole level is declared and rendering is layered (layerCount = the
    // image's layers; a shader picks the layer with gl_Layer, else layer 0 is drawn; the load
    // op applies to every layer).
    static constexpr uint32_t allLayers = Subresource::ALL;
    [[nodiscard]] ImageHandle colorAttachment(ImageHandle image,
                                              AttachmentLoad load = AttachmentLoad::dontCare(),
                                              uint32_t mip = 0, uint32_t layer = allLayers);
    [[nodiscard]] ImageHandle
    depthAttachment(ImageHandle image, AttachmentLoad load = AttachmentLoad::clearDepth(1.0f),
                    uint32_t layer = allLayers);
    [[nodiscard]] ImageHandle depthAttachment(ImageHandle image, float clearDepth,
                                              uint32_t layer = allLayers) {
        return depthAttachment(image, AttachmentLoad::clearDepth(clearDepth), layer);
    }
    // Depth test against `image` (mip 0; one layer or all) without writing it: a read-only
    // depth attachment in DEPTH_STENCIL_READ_ONLY_OPTIMAL, loaded, stored with STORE_OP_NONE.
    // Sampling the same layer in this pass is a layout conflict compile() reports (the table
    // gives sampling SHADER_READ_ONLY); sample another layer, or in a later pass.
    ImageHandle depthRead(ImageHandle image, uint32_t layer = allLayers);

    // Which winding is front-facing in this graphics pass (gl_FrontFacing): counter-clockwise
    // unless set. A view whose view matrix mirrors (det < 0: a planar mirror's virtual camera,
    // a cube-map face) reverses the winding on screen and renders with clockwise. Every
    // pipeline takes the front face as dynamic state; the graph sets it when rendering begins.
    void frontFace(VkFrontFace face);

    // The part of the attachments this graphics pass draws into: the graph sets it as the
    // scissor when the pass's drawing begins (clipped to the attachments). The render area stays
    // the attachments' whole extent, so a clear still clears all of it and the next pass may
    // draw inside the same rendering. Unset: the whole extent. texel-view clips the main view to
    // what its opaque panel leaves visible, so hidden pixels are not shaded.
    void scissor(VkRect2D rect);

    // The pass has effects the graph cannot see (readback by the host, a query): never cull it.
    void sideEffect();

    const std::string& passName() const;

  private:
    friend class RenderGraph;
    PassBuilder(RenderGraph& graph, uint32_t pass) : graph_(graph), pass_(pass) {}

    ImageHandle declare(ImageHandle image, Access access, Subresource range, bool write,
                        std::optional<AttachmentLoad> attachment);

    RenderGraph& graph_;
    uint32_t pass_;
};

} // namespace texel
