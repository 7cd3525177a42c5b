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

    // Sampled read in the shader stage `stage` (VERTEX, FRAGMENT or COMPUTE).
    ImageHandle sample(ImageHandle image,
                       VkShaderStageFlagBits stage = VK_SHADER_STAGE_FRAGMENT_BIT,
                       Subresource range = {});
    ImageHandle storageRead(ImageHandle image, Subresource range = {});
    [[nodiscard]] ImageHandle storageWrite(ImageHandle image, Subresource range = {});
    [[nodiscard]] ImageHandle storageReadWrite(ImageHandle image, Subresource range = {});
    ImageHandle transferSrc(ImageHandle image, Subresource range = {});
    [[nodiscard]] ImageHandle transferDst(ImageHandle image, Subresource range = {});

    // Attachments of a Graphics pass: the graph begins dynamic rendering with them (in the
    // order declared) and always stores. `mip` picks the level rendered to.
    [[nodiscard]] ImageHandle colorAttachment(ImageHandle image,
                                              AttachmentLoad load = AttachmentLoad::dontCare(),
                                              uint32_t mip = 0);
    [[nodiscard]] ImageHandle
    depthAttachment(ImageHandle image, AttachmentLoad load = AttachmentLoad::clearDepth(1.0f));
    [[nodiscard]] ImageHandle depthAttachment(ImageHandle image, float clearDepth) {
        return depthAttachment(image, AttachmentLoad::clearDepth(clearDepth));
    }
    // Depth test against `image` without writing it (read-only depth attachment).
    ImageHandle depthRead(ImageHandle image);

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
