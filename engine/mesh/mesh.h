#pragma once
// CPU triangle meshes: what shape generators and the OBJ loader produce and what the GPU
// uploads. Conventions: right-handed, y-up world; triangle lists whose front faces are
// counter-clockwise seen from outside; texture coordinates follow Vulkan (v = 0 is the first
// (top) row of an image).
#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace texel {

// One mesh vertex. The tangent frame is the one texture-space effects (normal, parallax,
// relief mapping) need: tangent.xyz = normalized dP/du, made orthogonal to the normal;
// tangent.w = +1 or -1 so that bitangent = w * cross(normal, tangent.xyz) points along dP/dv.
struct Vertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 1.0f, 0.0f};
    glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f};
    glm::vec2 uv{0.0f};
};

struct Mesh {
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices; // triangle list, CCW front faces seen from outside
    bool hasUVs = false;           // false: uv is zero and meaningless
    bool hasTangents = false; // false: tangent is an arbitrary unit vector orthogonal to normal
    std::string name;

    size_t triangleCount() const { return indices.size() / 3; }
};

// Axis-aligned bounds of the vertex positions; an empty mesh gives min = max = 0.
struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
    glm::vec3 center() const { return (min + max) * 0.5f; }
    glm::vec3 size() const { return max - min; }
};

Bounds computeBounds(const Mesh& mesh);

} // namespace texel
