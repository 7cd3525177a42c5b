#include "engine/mesh/shapes.h"

#include "engine/core/error.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace texel {
namespace {

constexpr float kPi = 3.14159265358979323846f;

struct SurfacePoint {
    glm::vec3 position;
    glm::vec3 normal;  // unit, outward
    glm::vec3 tangent; // unit, direction of dP/du
    glm::vec3 dPdv;    // only its direction matters: it fixes the tangent sign
};

using Surface = std::function<SurfacePoint(float u, float v)>;

// Appends a (segU+1) x (segV+1) grid of the surface to mesh. Triangles are wound so that
// they are CCW seen from outside given the shared orientation (dP/du x dP/dv points inwards);
// triangles with collapsed corners (sphere poles) are skipped.
void appendGrid(Mesh& mesh, uint32_t segU, uint32_t segV, const Surface& surface) {
    uint32_t base = static_cast<uint32_t>(mesh.vertices.size());
    for (uint32_t j = 0; j <= segV; ++j) {
        for (uint32_t i = 0; i <= segU; ++i) {
            float u = static_cast<float>(i) / segU, v = static_cast<float>(j) / segV;
            SurfacePoint s = surface(u, v);
            float w = glm::dot(glm::cross(s.normal, s.tangent), s.dPdv) < 0.0f ? -1.0f : 1.0f;
            mesh.vertices.push_back({s.position, s.normal, glm::vec4(s.tangent, w), {u, v}});
        }
    }
    auto at = [&](uint32_t i, uint32_t j) { return base + j * (segU + 1) + i; };
    auto emit = [&](uint32_t a, uint32_t b, uint32_t c) {
        const glm::vec3 &pa = mesh.vertices[a].position, &pb = mesh.vertices[b].position,
                        &pc = mesh.vertices[c].position;
        // Collapsed corners (poles): zero area, or an angle too thin to have a normal.
        glm::vec3 e1 = pb - pa, e2 = pc - pa;
        if (glm::length(glm::cross(e1, e2)) <= 1e-6f * glm::length(e1) * glm::length(e2)) return;
        mesh.indices.insert(mesh.indices.end(), {a, b, c});
    };
    for (uint32_t j = 0; j < segV; ++j) {
        for (uint32_t i = 0; i < segU; ++i) {
            uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
            // (a, b, c) would follow dP/du x dP/dv, which points inwards: reverse it.
            emit(a, c, b);
            emit(a, d, c);
        }
    }
}

float phiOf(float u) {
    return 2.0f * kPi * (u - 0.5f);
}

glm::vec3 around(float phi) {
    return {std::sin(phi), 0.0f, std::cos(phi)};
} // outward at phi
glm::vec3 eastward(float phi) {
    return {std::cos(phi), 0.0f, -std::sin(phi)};
} // d(around)/dphi

// One flat square face: centre c, right (u) and down (v) unit axes, side length size.
void appendFace(Mesh& mesh, glm::vec3 c, glm::vec3 right, glm::vec3 down, float size,
                uint32_t segments) {
    glm::vec3 n = glm::cross(down, right);
    appendGrid(mesh, segments, segments, [=](float u, float v) {
        return SurfacePoint{c + size * ((u - 0.5f) * right + (v - 0.5f) * down), n, right, down};
    });
}

// A disc of the given radius at height y facing +Y (up) or -Y, mapped planarly.
void appendCap(Mesh& mesh, float radius, float y, bool up, uint32_t segments) {
    glm::vec3 n(0.0f, up ? 1.0f : -1.0f, 0.0f);
    glm::vec3 down(0.0f, 0.0f, up ? 1.0f : -1.0f);
    float w = glm::dot(glm::cross(n, glm::vec3(1, 0, 0)), down) < 0.0f ? -1.0f : 1.0f;
    auto uvOf = [&](glm::vec3 p) {
        return glm::vec2(0.5f + p.x / (2 * radius), 0.5f + glm::dot(p, down) / (2 * radius));
    };
    uint32_t centre = static_cast<uint32_t>(mesh.vertices.size());
    glm::vec3 cp(0.0f, y, 0.0f);
    mesh.vertices.push_back({cp, n, glm::vec4(1, 0, 0, w), uvOf(cp)});
    for (uint32_t i = 0; i <= segments; ++i) {
        glm::vec3 p = cp + radius * around(phiOf(static_cast<float>(i) / segments));
        mesh.vertices.push_back({p, n, glm::vec4(1, 0, 0, w), uvOf(p)});
    }
    for (uint32_t i = 0; i < segments; ++i) {
        uint32_t a = centre + 1 + i, b = a + 1;
        // With phi growing the ring goes +Z -> +X: counter-clockwise seen from +Y, clockwise
        // seen from -Y. So the top cap keeps ring order and the bottom one reverses it.
        if (up)
            mesh.indices.insert(mesh.indices.end(), {centre, a, b});
        else
            mesh.indices.insert(mesh.indices.end(), {centre, b, a});
    }
}

Mesh named(Mesh m, const char* name, bool tangents = true) {
    m.name = name;
    m.hasUVs = true;
    m.hasTangents = tangents;
    return m;
}

} // namespace

Mesh makePlane(float size, uint32_t segments) {
    Mesh m;
    appendFace(m, glm::vec3(0.0f), {1, 0, 0}, {0, 0, 1}, size, std::max(segments, 1u));
    return named(std::move(m), "plane");
}

Mesh makeCube(float size) {
    Mesh m;
    float h = size * 0.5f;
    const glm::vec3 X(1, 0, 0), Y(0, 1, 0), Z(0, 0, 1);
    // Side faces: down = -Y, right = cross(up, n).
    appendFace(m, h * X, -Z, -Y, size, 1);
    appendFace(m, -h * X, Z, -Y, size, 1);
    appendFace(m, h * Z, X, -Y, size, 1);
    appendFace(m, -h * Z, -X, -Y, size, 1);
    appendFace(m, h * Y, X, Z, size, 1);
    appendFace(m, -h * Y, X, -Z, size, 1);
    return named(std::move(m), "cube");
}

Mesh makeSphere(float radius, uint32_t segmentsU, uint32_t segmentsV) {
    Mesh m;
    appendGrid(m, std::max(segmentsU, 3u), std::max(segmentsV, 2u), [=](float u, float v) {
        float phi = phiOf(u), theta = kPi * v;
        // Exact poles: sin(pi) is not 0 in float, which would leave slivers instead of a point.
        float st = v == 1.0f ? 0.0f : std::sin(theta), ct = v == 1.0f ? -1.0f : std::cos(theta);
        glm::vec3 n = st * around(phi) + glm::vec3(0.0f, ct, 0.0f);
        glm::vec3 dPdv = ct * around(phi) - glm::vec3(0.0f, st, 0.0f);
        return SurfacePoint{radius * n, n, eastward(phi), dPdv};
    });
    return named(std::move(m), "sphere");
}

Mesh makeCylinder(float radius, float height, uint32_t segments, bool caps) {
    Mesh m;
    segments = std::max(segments, 3u);
    appendGrid(m, segments, 1, [=](float u, float v) {
        float phi = phiOf(u);
        glm::vec3 p = radius * around(phi) + glm::vec3(0.0f, height * (0.5f - v), 0.0f);
        return SurfacePoint{p, around(phi), eastward(phi), glm::vec3(0, -1, 0)};
    });
    if (caps) {
        appendCap(m, radius, 0.5f * height, true, segments);
        appendCap(m, radius, -0.5f * height, false, segments);
    }
    return named(std::move(m), "cylinder");
}

Mesh makeTorus(float majorRadius, float minorRadius, uint32_t segmentsU, uint32_t segmentsV) {
    Mesh m;
    appendGrid(m, std::max(segmentsU, 3u), std::max(segmentsV, 3u), [=](float u, float v) {
        float phi = phiOf(u), theta = 2.0f * kPi * v;
        glm::vec3 n = std::cos(theta) * around(phi) - glm::vec3(0.0f, std::sin(theta), 0.0f);
        glm::vec3 p = majorRadius * around(phi) + minorRadius * n;
        glm::vec3 dPdv = -std::sin(theta) * around(phi) - glm::vec3(0.0f, std::cos(theta), 0.0f);
        return SurfacePoint{p, n, eastward(phi), dPdv};
    });
    return named(std::move(m), "torus");
}

Mesh makeShape(const std::string& name) {
    if (name == "plane") return makePlane();
    if (name == "cube") return makeCube();
    if (name == "sphere") return makeSphere();
    if (name == "cylinder") return makeCylinder();
    if (name == "torus") return makeTorus();
    throw InputError("unknown shape '" + name + "' (valid: plane, cube, sphere, cylinder, torus)");
}

} // namespace texel
