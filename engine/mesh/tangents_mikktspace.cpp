// MikkTSpace tangents: tangents.h states the algorithm and the convention, step by step; the
// step numbers below are those.
#include "engine/mesh/tangents.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <unordered_map>

namespace texel {
namespace {

constexpr uint32_t kNone = ~0u;

struct Bits8 {
    std::array<uint32_t, 8> v; // position, normal, uv as their bit patterns
    bool operator==(const Bits8&) const = default;
};
struct Bits8Hash {
    size_t operator()(const Bits8& b) const {
        size_t h = 1469598103934665603ull;
        for (uint32_t x : b.v)
            h = (h ^ x) * 1099511628211ull;
        return h;
    }
};
struct PairHash {
    size_t operator()(uint64_t k) const { return std::hash<uint64_t>()(k * 0x9E3779B97F4A7C15ull); }
};

// Step 1: one id per set of bit-identical (position, normal, uv).
std::vector<uint32_t> weld(const Mesh& mesh) {
    std::unordered_map<Bits8, uint32_t, Bits8Hash> ids;
    ids.reserve(mesh.vertices.size());
    std::vector<uint32_t> out(mesh.vertices.size());
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        const Vertex& v = mesh.vertices[i];
        const float f[8] = {v.position.x, v.position.y, v.position.z, v.normal.x,
                            v.normal.y,   v.normal.z,   v.uv.x,       v.uv.y};
        Bits8 b;
        std::memcpy(b.v.data(), f, sizeof f);
        out[i] = ids.emplace(b, uint32_t(i)).first->second;
    }
    return out;
}

glm::vec3 projectNormalized(const glm::vec3& v, const glm::vec3& n) {
    const glm::vec3 p = v - n * glm::dot(n, v);
    const float len = glm::length(p);
    return len > 0 && std::isfinite(len) ? p / len : glm::vec3(0.0f); // overflow: no direction
}

struct Triangle {
    glm::vec3 faceTangent{0.0f}; // normalize(dP/du)
    bool orientationPreserving = false;
    bool groupWithAny = false;
    bool degenerate = false;
    std::array<uint32_t, 3> neighbour{kNone, kNone, kNone}; // across edge k: corner k -> k+1
};

} // namespace

void computeMikkTSpaceTangents(Mesh& mesh) {
    if (!mesh.hasUVs) {
        for (Vertex& v : mesh.vertices)
            v.tangent = glm::vec4(anyOrthogonal(v.normal), 1.0f);
        mesh.hasTangents = false;
        return;
    }
    const std::vector<uint32_t> welded = weld(mesh);
    const size_t triangles = mesh.indices.size() / 3;
    auto corner = [&](size_t c) { return mesh.indices[c]; };
    auto id = [&](size_t c) { return welded[mesh.indices[c]]; };

    // Step 2: face tangents, orientation, degeneracy.
    std::vector<Triangle> tri(triangles);
    for (size_t t = 0; t < triangles; ++t) {
        const Vertex& a = mesh.vertices[corner(3 * t)];
        const Vertex& b = mesh.vertices[corner(3 * t + 1)];
        const Vertex& c = mesh.vertices[corner(3 * t + 2)];
        Triangle& f = tri[t];
        f.degenerate =
            a.position == b.position || a.position == c.position || b.position == c.position;
        const glm::vec3 d1 = b.position - a.position, d2 = c.position - a.position;
        const glm::vec2 s1 = b.uv - a.uv, s2 = c.uv - a.uv;
        const float area2 = s1.x * s2.y - s1.y * s2.x; // twice the signed uv area
        f.orientationPreserving = area2 > 0;
        // dP/du * area2 and dP/dv * area2; the sign of area2 makes them dP/du, dP/dv's direction.
        const glm::vec3 os = s2.y * d1 - s1.y * d2, ot = -s2.x * d1 + s1.x * d2;
        const float los = glm::length(os), lot = glm::length(ot);
        // (Huge coordinates can overflow: such a triangle has no usable gradient either.)
        f.groupWithAny = !(area2 != 0 && los > 0 && lot > 0 && std::isfinite(area2) &&
                           std::isfinite(los) && std::isfinite(lot));
        if (!f.groupWithAny) f.faceTangent = os * ((area2 > 0 ? 1.0f : -1.0f) / los);
    }

    // Step 3's adjacency: edge a->b of one triangle meets b->a of another (welded ids): the
    // first triangle, in index order, with a corner at b whose next corner is a. Corners by
    // welded vertex (counting sort, no hashing: this runs on million-triangle models).
    const size_t vertexCount = mesh.vertices.size();
    std::vector<uint32_t> firstCorner(vertexCount + 1, 0), cornersAt(triangles * 3);
    for (size_t c = 0; c < triangles * 3; ++c)
        if (!tri[c / 3].degenerate) ++firstCorner[id(c) + 1];
    for (size_t v = 0; v < vertexCount; ++v)
        firstCorner[v + 1] += firstCorner[v];
    {
        std::vector<uint32_t> fill(firstCorner.begin(), firstCorner.end() - 1);
        for (size_t c = 0; c < triangles * 3; ++c)
            if (!tri[c / 3].degenerate) cornersAt[fill[id(c)]++] = uint32_t(c);
    }
    auto next = [](size_t c) { return c - c % 3 + (c + 1) % 3; };
    for (size_t t = 0; t < triangles; ++t)
        if (!tri[t].degenerate)
            for (int k = 0; k < 3; ++k) {
                const uint32_t a = id(3 * t + k), b = id(3 * t + (k + 1) % 3);
                for (uint32_t i = firstCorner[b]; i < firstCorner[b + 1]; ++i) {
                    const uint32_t c = cornersAt[i];
                    if (c / 3 != t && id(next(c)) == a) {
                        tri[t].neighbour[k] = c / 3;
                        break;
                    }
                }
            }

    // Step 3: groups, flooding around each vertex across shared edges.
    std::vector<uint32_t> group(triangles * 3, kNone); // per corner
    std::vector<bool> groupOrientation;
    std::vector<int8_t> adopted(triangles, 0); // group-with-any: 0 none yet, else +-1
    std::vector<std::pair<uint32_t, int>> stack;
    for (size_t t0 = 0; t0 < triangles; ++t0)
        for (int k0 = 0; k0 < 3; ++k0) {
            if (tri[t0].degenerate || tri[t0].groupWithAny || group[3 * t0 + k0] != kNone) continue;
            const uint32_t g = uint32_t(groupOrientation.size());
            const bool orientation = tri[t0].orientationPreserving;
            groupOrientation.push_back(orientation);
            const uint32_t vertex = id(3 * t0 + k0);
            stack.assign(1, {uint32_t(t0), k0});
            while (!stack.empty()) {
                auto [t, k] = stack.back();
                stack.pop_back();
                if (group[3 * t + k] != kNone) continue;
                Triangle& f = tri[t];
                if (f.groupWithAny) {
                    if (adopted[t] == 0) adopted[t] = orientation ? 1 : -1;
                    if ((adopted[t] > 0) != orientation) continue;
                } else if (f.orientationPreserving != orientation) {
                    continue;
                }
                group[3 * t + k] = g;
                // The two edges at corner k: k -> k+1 (edge k) and k-1 -> k (edge k-1).
                for (uint32_t n : {f.neighbour[k], f.neighbour[(k + 2) % 3]}) {
                    if (n == kNone) continue;
                    for (int j = 0; j < 3; ++j)
                        if (id(3 * n + j) == vertex && group[3 * n + j] == kNone)
                            stack.push_back({n, j});
                }
            }
        }

    // Step 4: each group's angle-weighted sum of projected face tangents.
    std::vector<glm::vec3> sum(groupOrientation.size(), glm::vec3(0.0f));
    for (size_t t = 0; t < triangles; ++t)
        for (int k = 0; k < 3; ++k) {
            const uint32_t g = group[3 * t + k];
            if (g == kNone) continue;
            const Vertex& v = mesh.vertices[corner(3 * t + k)];
            const glm::vec3& prev = mesh.vertices[corner(3 * t + (k + 2) % 3)].position;
            const glm::vec3& next = mesh.vertices[corner(3 * t + (k + 1) % 3)].position;
            const glm::vec3 e1 = projectNormalized(prev - v.position, v.normal);
            const glm::vec3 e2 = projectNormalized(next - v.position, v.normal);
            const float angle = std::acos(std::clamp(glm::dot(e1, e2), -1.0f, 1.0f));
            sum[g] += angle * projectNormalized(tri[t].faceTangent, v.normal);
        }

    // Step 5 and the output: one vertex per (original vertex, group); a corner in no group
    // borrows the group of another corner of its welded vertex.
    std::vector<uint32_t> groupOfVertex(vertexCount, kNone); // welded id -> a group there
    for (size_t c = 0; c < group.size(); ++c)
        if (group[c] != kNone && groupOfVertex[id(c)] == kNone) groupOfVertex[id(c)] = group[c];
    // Most vertices have one group: its copy is kept per vertex; further groups in a map.
    std::vector<std::pair<uint32_t, uint32_t>> firstCopy(vertexCount, {kNone, kNone});
    std::unordered_map<uint64_t, uint32_t, PairHash> moreCopies; // (vertex, group) -> index
    std::vector<Vertex> vertices;
    vertices.reserve(mesh.vertices.size());
    for (size_t c = 0; c < triangles * 3; ++c) {
        uint32_t g = group[c];
        if (g == kNone) g = groupOfVertex[id(c)];
        const uint32_t original = corner(c);
        uint32_t* slot = nullptr;
        auto& first = firstCopy[original];
        if (first.second == kNone || first.first == g) {
            first.first = g;
            slot = &first.second;
        } else {
            slot = &moreCopies.emplace(uint64_t(original) << 32 | g, kNone).first->second;
        }
        if (*slot == kNone) {
            *slot = uint32_t(vertices.size());
            Vertex v = mesh.vertices[original];
            // The sum is in the normal's plane already; projecting once more keeps T exactly
            // orthogonal where the faces' tangents nearly cancel (a short sum whose rounding
            // would tilt it), and a sum too short to have a direction gets any orthogonal one.
            const glm::vec3 t =
                g == kNone ? glm::vec3(0.0f) : sum[g] - v.normal * glm::dot(v.normal, sum[g]);
            const float len = glm::length(t);
            v.tangent = len > 1e-6f ? glm::vec4(t / len, groupOrientation[g] ? 1.0f : -1.0f)
                                    : glm::vec4(anyOrthogonal(v.normal), 1.0f);
            vertices.push_back(v);
        }
        mesh.indices[c] = *slot;
    }
    mesh.vertices = std::move(vertices);
    mesh.hasTangents = true;
}

} // namespace texel
