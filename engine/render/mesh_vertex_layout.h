#pragma once
// The vertex input of every pipeline drawing engine/mesh's Vertex from one buffer (binding 0,
// locations 0 position, 1 normal, 2 tangent, 3 uv: shaders/forward/mesh.vert.glsl).
#include "engine/mesh/mesh.h"
#include "engine/render/pipeline.h"

#include <cstddef>

namespace texel {

inline VertexLayout meshVertexLayout() {
    VertexLayout v;
    v.stride = sizeof(Vertex);
    v.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(Vertex, position))},
                    {1, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(Vertex, normal))},
                    {2, 0, VK_FORMAT_R32G32B32A32_SFLOAT, uint32_t(offsetof(Vertex, tangent))},
                    {3, 0, VK_FORMAT_R32G32_SFLOAT, uint32_t(offsetof(Vertex, uv))}};
    return v;
}

} // namespace texel
