#include "tools/texel-view/overlay_pass.h"

#include "engine/core/error.h"
#include "engine/render/upload.h"
#include "passes/frame/frame_resources.h"
#include "shaders/overlay/imgui.frag.h"
#include "shaders/overlay/imgui.vert.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <cstring>

namespace texel {

OverlayPass::OverlayPass(Context& ctx, Allocator& allocator, SamplerCache& samplers,
                         VkFormat format)
    : allocator_(allocator) {
    GraphicsPipelineDesc desc;
    desc.name = "overlay";
    desc.shaders = {{spirvOf(spv_overlay_imgui_vert), VK_SHADER_STAGE_VERTEX_BIT},
                    {spirvOf(spv_overlay_imgui_frag), VK_SHADER_STAGE_FRAGMENT_BIT}};
    desc.bindings = {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}};
    desc.pushConstantBytes = 16;
    desc.specialization.set(0, isSrgbFormat(format));
    desc.vertices.stride = sizeof(ImDrawVert);
    desc.vertices.attributes = {
        {0, 0, VK_FORMAT_R32G32_SFLOAT, uint32_t(offsetof(ImDrawVert, pos))},
        {1, 0, VK_FORMAT_R32G32_SFLOAT, uint32_t(offsetof(ImDrawVert, uv))},
        {2, 0, VK_FORMAT_R8G8B8A8_UNORM, uint32_t(offsetof(ImDrawVert, col))}};
    desc.colorFormats = {format};
    desc.depthTest = desc.depthWrite = false;
    desc.cullMode = VK_CULL_MODE_NONE;
    // ImGui's blending: straight alpha over, and coverage accumulated in alpha.
    desc.alphaBlend = true;
    for (int v = 0; v < 4; ++v) {
        const bool solid = v & 1, withDepth = v & 2;
        desc.name = std::string("overlay") + (solid ? " (solid)" : "") +
                    (withDepth ? " (with depth)" : "");
        desc.specialization.set(1, !solid); // imgui.frag's SAMPLE_ATLAS
        desc.depthFormat = withDepth ? kDepthFormat : VK_FORMAT_UNDEFINED;
        pipelines_[size_t(v)] = createGraphicsPipeline(ctx, desc);
    }

    SamplerDesc s;
    s.magFilter = s.minFilter = VK_FILTER_LINEAR;
    s.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    s.addressMode = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    sampler_ = samplers.get(s);

    // The font atlas: white RGBA with coverage in alpha, uploaded by one graph now.
    unsigned char* pixels = nullptr;
    int width = 0, height = 0;
    ImGui::GetIO().Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
    ImageData atlas =
        ImageData::make(uint32_t(width), uint32_t(height), 4, PixelType::U8, ColorSpace::Linear);
    std::memcpy(atlas.bytes.data(), pixels, atlas.bytes.size());
    ImageDesc atlasDesc{};
    atlasDesc.format = VK_FORMAT_R8G8B8A8_UNORM;
    atlasDesc.width = uint32_t(width), atlasDesc.height = uint32_t(height);
    atlasDesc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    atlas_ = Image(allocator, atlasDesc, "overlay font atlas");
    RenderGraph upload;
    Uploader uploader(allocator);
    upload.exportImage(uploader.uploadImage(upload, atlas_, atlas), Access::SampledFragment);
    upload.run(ctx, allocator);
}

// The triangles of `c` in runs drawn alike: solid (every vertex on the atlas's white texel,
// where the atlas multiplies by exactly 1: the product needs no fetch) or textured. A solid run
// smaller than kMinSolidPixels stays in the textured draw around it: a draw and two pipeline
// binds cost more on lavapipe than the fetches they save on a few pixels, and the windows'
// backgrounds are most of the panel's pixels (a widget's frame, ~170x19, is not worth it).
std::vector<OverlayPass::Run> OverlayPass::solidRuns(const ImDrawList& list, const ImDrawCmd& c,
                                                     ImVec2 white) {
    constexpr float kMinSolidPixels = 16384.0f;
    const ImDrawIdx* index = list.IdxBuffer.Data + c.IdxOffset;
    const ImDrawVert* vertex = list.VtxBuffer.Data + c.VtxOffset;
    const auto onWhite = [&](const ImDrawVert& v) {
        return v.uv.x == white.x && v.uv.y == white.y;
    };
    // Consecutive triangles of one kind, with the pixels a solid run covers.
    std::vector<Run> raw;
    std::vector<float> area;
    for (uint32_t i = 0; i + 2 < c.ElemCount; i += 3) {
        const ImDrawVert &a = vertex[index[i]], &b = vertex[index[i + 1]],
                         &d = vertex[index[i + 2]];
        const bool solid = onWhite(a) && onWhite(b) && onWhite(d);
        if (raw.empty() || raw.back().solid != solid) {
            raw.push_back({i, 0, solid});
            area.push_back(0);
        }
        raw.back().indexCount += 3;
        area.back() += 0.5f * std::abs((b.pos.x - a.pos.x) * (d.pos.y - a.pos.y) -
                                       (d.pos.x - a.pos.x) * (b.pos.y - a.pos.y));
    }
    // Small solid runs drawn textured, and neighbours of one kind joined.
    std::vector<Run> runs;
    for (size_t r = 0; r < raw.size(); ++r) {
        Run run = raw[r];
        run.solid = run.solid && area[r] >= kMinSolidPixels;
        if (!runs.empty() && runs.back().solid == run.solid)
            runs.back().indexCount += run.indexCount;
        else
            runs.push_back(run);
    }
    return runs;
}

void OverlayPass::reserve(Buffer& buffer, VkDeviceSize bytes, VkBufferUsageFlags usage,
                          const char* name) {
    if (buffer && buffer.size() >= bytes) return;
    VkDeviceSize size = 4096;
    while (size < bytes)
        size *= 2;
    buffer = Buffer(allocator_, size, usage, MemoryUsage::Upload, name);
}

ImageHandle OverlayPass::record(RenderGraph& graph, ImageHandle display,
                                const ImDrawData& drawData, ImageHandle depth) {
    if (drawData.TotalVtxCount == 0) return display;
    reserve(vertices_, drawData.TotalVtxCount * sizeof(ImDrawVert),
            VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "overlay vertices");
    reserve(indices_, drawData.TotalIdxCount * sizeof(ImDrawIdx), VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
            "overlay indices");

    // Per ImGui command, its clip rectangle as the scissor (in pixels of the display), one draw
    // per run of solid or textured triangles (solidRuns).
    std::vector<Draw> draws;
    const ImVec2 white = ImGui::GetIO().Fonts->TexUvWhitePixel;
    VkDeviceSize vertexBytes = 0, indexBytes = 0;
    int32_t vertexBase = 0;
    uint32_t indexBase = 0;
    const ImVec2 origin = drawData.DisplayPos, size = drawData.DisplaySize;
    for (int l = 0; l < drawData.CmdListsCount; ++l) {
        const ImDrawList& list = *drawData.CmdLists[l];
        const VkDeviceSize vb = list.VtxBuffer.Size * sizeof(ImDrawVert),
                           ib = list.IdxBuffer.Size * sizeof(ImDrawIdx);
        std::memcpy(vertices_.mapped() + vertexBytes, list.VtxBuffer.Data, vb);
        std::memcpy(indices_.mapped() + indexBytes, list.IdxBuffer.Data, ib);
        vertexBytes += vb, indexBytes += ib;
        for (const ImDrawCmd& c : list.CmdBuffer) {
            if (c.UserCallback) continue; // texel's panel sets none
            const float x0 = std::max(c.ClipRect.x - origin.x, 0.0f),
                        y0 = std::max(c.ClipRect.y - origin.y, 0.0f),
                        x1 = std::min(c.ClipRect.z - origin.x, size.x),
                        y1 = std::min(c.ClipRect.w - origin.y, size.y);
            if (x1 <= x0 || y1 <= y0) continue;
            const VkRect2D scissor{{int32_t(x0), int32_t(y0)},
                                   {uint32_t(x1 - x0), uint32_t(y1 - y0)}};
            for (const Run& run : solidRuns(list, c, white))
                draws.push_back({scissor, run.indexCount, indexBase + c.IdxOffset + run.firstIndex,
                                 vertexBase + int32_t(c.VtxOffset), run.solid});
        }
        vertexBase += list.VtxBuffer.Size;
        indexBase += uint32_t(list.IdxBuffer.Size);
    }
    vertices_.flush();
    indices_.flush();

    struct Data {
        ImageHandle out, atlas, depth;
        BufferHandle vertices, indices;
    };
    // Written by the host before the submit, which makes them visible: no earlier GPU access.
    const BufferHandle vb = graph.importBuffer("overlay vertices", vertices_.handle(),
                                               vertices_.size());
    const BufferHandle ib = graph.importBuffer("overlay indices", indices_.handle(),
                                               indices_.size());
    const ImageHandle atlas = graph.importImage("overlay font atlas", external(atlas_),
                                                ImageState::after(Access::SampledFragment));
    struct Push {
        float scale[2], translate[2];
    } push{{2.0f / size.x, 2.0f / size.y},
           {-1.0f - origin.x * 2.0f / size.x, -1.0f - origin.y * 2.0f / size.y}};
    const Data& data = graph.addPass<Data>(
        "overlay", PassKind::Graphics,
        [&](PassBuilder& b, Data& d) {
            d.vertices = b.read(vb, Access::VertexBuffer);
            d.indices = b.read(ib, Access::IndexBuffer);
            d.atlas = b.sample(atlas);
            d.out = b.colorAttachment(display, AttachmentLoad::load());
            if (depth.valid()) d.depth = b.depthAttachment(depth, AttachmentLoad::load());
        },
        [this, push, draws = std::move(draws)](const PassResources& res, const Data& d,
                                               VkCommandBuffer cmd) {
            VkDescriptorImageInfo info{sampler_, res.view(d.atlas),
                                       VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
            VkWriteDescriptorSet writes[] = {imageWrite(0, &info)};
            const VkBuffer vertexBuffer = res.buffer(d.vertices);
            const VkDeviceSize zero = 0;
            vkCmdBindVertexBuffers(cmd, 0, 1, &vertexBuffer, &zero);
            vkCmdBindIndexBuffer(cmd, res.buffer(d.indices), 0,
                                 sizeof(ImDrawIdx) == 2 ? VK_INDEX_TYPE_UINT16
                                                        : VK_INDEX_TYPE_UINT32);
            const Pipeline* bound = nullptr;
            for (const Draw& draw : draws) {
                const Pipeline& pipeline =
                    pipelines_[size_t(draw.solid) + (d.depth.valid() ? 2 : 0)];
                if (&pipeline != bound) {
                    pipeline.bind(cmd);
                    pipeline.push(cmd, writes);
                    pipeline.pushConstants(cmd, push);
                    bound = &pipeline;
                }
                vkCmdSetScissor(cmd, 0, 1, &draw.scissor);
                vkCmdDrawIndexed(cmd, draw.indexCount, 1, draw.firstIndex, draw.vertexOffset, 0);
            }
        });
    return data.out;
}

} // namespace texel
