#pragma once
// The part of drawing a GpuScene mesh that every mesh pass shares: declaring its vertex and
// index buffers, binding them and issuing the indexed draw.
#include "engine/graph/render_graph.h"
#include "engine/render/gpu_scene.h"

namespace texel {

inline void readMesh(PassBuilder& b, const DrawResources& r) {
    b.read(r.vertices, Access::VertexBuffer);
    b.read(r.indices, Access::IndexBuffer);
}

inline void drawMesh(VkCommandBuffer cmd, const PassResources& res, const DrawResources& r,
                     const GpuDraw& draw, uint32_t instances = 1) {
    VkBuffer vb = res.buffer(r.vertices);
    VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
    vkCmdBindIndexBuffer(cmd, res.buffer(r.indices), 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, draw.mesh->indexCount, instances, 0, 0, 0);
}

} // namespace texel
