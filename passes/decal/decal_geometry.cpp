#include "passes/decal/decal_geometry.h"

#include "engine/core/error.h"
#include "engine/mesh/gltf_loader.h"
#include "engine/mesh/obj_loader.h"
#include "engine/mesh/shapes.h"
#include "engine/mesh/teapot.h"
#include "engine/scene/toml_reader.h"
#include "passes/decal/polygon_triangulate.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace texel {
namespace {

float smoothstep(float e0, float e1, float x) {
    const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

// Barycentric weights of p in the 2-D triangle (a, b, c); false when it is degenerate.
bool barycentric2(glm::vec2 p, glm::vec2 a, glm::vec2 b, glm::vec2 c, glm::vec3& w) {
    const glm::vec2 e0 = b - a, e1 = c - a, q = p - a;
    const float det = e0.x * e1.y - e0.y * e1.x;
    if (std::abs(det) < 1e-12f) return false;
    const float wb = (q.x * e1.y - q.y * e1.x) / det;
    const float wc = (e0.x * q.y - e0.y * q.x) / det;
    w = {1.0f - wb - wc, wb, wc};
    return true;
}

// The point of triangle (a, b, c) closest to p, as barycentric weights (Ericson, "Real-Time
// Collision Detection", 5.1.5: Voronoi regions of the vertices, then edges, then the face).
glm::vec3 closestOnTriangle(glm::vec3 p, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
    const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return {1, 0, 0};
    const glm::vec3 bp = p - b;
    const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return {0, 1, 0};
    const float vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        const float v = d1 / (d1 - d3);
        return {1 - v, v, 0};
    }
    const glm::vec3 cp = p - c;
    const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return {0, 0, 1};
    const float vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        const float w = d2 / (d2 - d6);
        return {1 - w, 0, w};
    }
    const float va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        const float w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return {0, 1 - w, w};
    }
    const float denom = 1.0f / (va + vb + vc);
    const float v = vb * denom, w = vc * denom;
    return {1 - v - w, v, w};
}

glm::vec3 worldPoint(const glm::mat4& model, glm::vec3 p) {
    return glm::vec3(model * glm::vec4(p, 1));
}

float cross2(glm::vec2 a, glm::vec2 b) {
    return a.x * b.y - a.y * b.x;
}

// Andrew's monotone chain: the convex hull of `points`, counter-clockwise in (s, t), without
// collinear points.
std::vector<glm::vec2> convexHull(std::vector<glm::vec2> points) {
    std::sort(points.begin(), points.end(),
              [](glm::vec2 a, glm::vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    points.erase(std::unique(points.begin(), points.end()), points.end());
    if (points.size() < 3) return points;
    std::vector<glm::vec2> hull(2 * points.size());
    size_t k = 0;
    for (size_t i = 0; i < points.size(); ++i) { // lower chain
        while (k >= 2 && cross2(hull[k - 1] - hull[k - 2], points[i] - hull[k - 2]) <= 0)
            --k;
        hull[k++] = points[i];
    }
    for (size_t i = points.size() - 1, lower = k + 1; i-- > 0;) { // upper chain
        while (k >= lower && cross2(hull[k - 1] - hull[k - 2], points[i] - hull[k - 2]) <= 0)
            --k;
        hull[k++] = points[i];
    }
    hull.resize(k - 1);
    return hull;
}

// A vertex of a triangle being clipped: its decal coordinates and its weights on the triangle.
struct ClipVertex {
    glm::vec3 local; // (s, t, d)
    glm::vec3 weights;
};

// Sutherland-Hodgman against one half-space f(local) >= 0, f affine.
template <class F> std::vector<ClipVertex> clip(const std::vector<ClipVertex>& in, F f) {
    std::vector<ClipVertex> out;
    for (size_t i = 0; i < in.size(); ++i) {
        const ClipVertex& a = in[i];
        const ClipVertex& b = in[(i + 1) % in.size()];
        const float fa = f(a.local), fb = f(b.local);
        if (fa >= 0) out.push_back(a);
        if ((fa >= 0) != (fb >= 0)) {
            const float x = fa / (fa - fb);
            out.push_back(
                {a.local + x * (b.local - a.local), a.weights + x * (b.weights - a.weights)});
        }
    }
    return out;
}

} // namespace

float decalPatternAlpha(const std::string& pattern, glm::vec2 st) {
    if (st.x < 0 || st.x > 1 || st.y < 0 || st.y > 1) return 0;
    if (pattern == "dome") {
        const glm::vec2 d = st - 0.5f;
        const float r2 = 4.0f * glm::dot(d, d);
        return r2 < 1 ? (1 - r2) * (1 - r2) : 0.0f;
    }
    if (pattern == "box") {
        auto b = [](float x) { return smoothstep(0.2f, 0.3f, x) - smoothstep(0.7f, 0.8f, x); };
        return b(st.x) * b(st.y);
    }
    return 1; // solid
}

Mesh meshOf(const MeshInstance& instance) {
    // A glTF primitive's mesh was loaded with the scene (its node transform is in transform()).
    if (instance.model)
        return instance.model->meshes.at(instance.model->draws.at(size_t(instance.modelDraw)).mesh);
    return !instance.file.empty()       ? loadObj(instance.file)
           : instance.shape == "teapot" ? makeTeapot(8, false)
                                        : makeShape(instance.shape);
}

DecalFrame placeDecal(const Decal& decal, const Mesh& mesh, const glm::mat4& model,
                      const std::string& key) {
    const std::string meshName = "mesh " + std::to_string(decal.mesh);
    // The triangle holding the centre and its weights there.
    size_t found = SIZE_MAX;
    glm::vec3 weights{0.0f};
    if (!decal.hasPosition) {
        if (!mesh.hasUVs)
            throw InputError("'" + key + ".uv': " + meshName +
                             " has no texture coordinates; place the decal by '" + key +
                             ".position'");
        for (size_t i = 0; i + 2 < mesh.indices.size() && found == SIZE_MAX; i += 3) {
            glm::vec3 w;
            if (!barycentric2(decal.uv, mesh.vertices[mesh.indices[i]].uv,
                              mesh.vertices[mesh.indices[i + 1]].uv,
                              mesh.vertices[mesh.indices[i + 2]].uv, w))
                continue;
            if (w.x >= -1e-6f && w.y >= -1e-6f && w.z >= -1e-6f) found = i, weights = w;
        }
        if (found == SIZE_MAX)
            throw InputError("'" + key + ".uv' (" + std::to_string(decal.uv.x) + ", " +
                             std::to_string(decal.uv.y) + ") lies on no triangle of " + meshName);
    } else {
        float best = INFINITY;
        for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
            const glm::vec3 a = worldPoint(model, mesh.vertices[mesh.indices[i]].position);
            const glm::vec3 b = worldPoint(model, mesh.vertices[mesh.indices[i + 1]].position);
            const glm::vec3 c = worldPoint(model, mesh.vertices[mesh.indices[i + 2]].position);
            const glm::vec3 w = closestOnTriangle(decal.position, a, b, c);
            const glm::vec3 q = w.x * a + w.y * b + w.z * c;
            const float d = glm::length(q - decal.position);
            if (d < best) best = d, found = i, weights = w;
        }
        if (found == SIZE_MAX)
            throw InputError("'" + key + ".mesh': " + meshName + " has no triangles");
    }
    glm::vec3 p{0.0f}, n{0.0f};
    glm::vec4 tangent{0.0f};
    for (int k = 0; k < 3; ++k) {
        const Vertex& v = mesh.vertices[mesh.indices[found + k]];
        p += weights[k] * v.position;
        n += weights[k] * v.normal;
        tangent += weights[k] * v.tangent;
    }
    const glm::mat3 m3(model);
    DecalFrame f;
    f.center = worldPoint(model, p);
    // Where the vertex normals cancel (a zero interpolated normal, which normalize would turn
    // into NaN and the decal into nothing), the triangle's own normal by its winding is used.
    if (!(glm::length(n) > 1e-6f)) {
        const glm::vec3& a = mesh.vertices[mesh.indices[found]].position;
        n = glm::cross(mesh.vertices[mesh.indices[found + 1]].position - a,
                       mesh.vertices[mesh.indices[found + 2]].position - a);
        if (!(glm::length(n) > 0.0f))
            throw InputError("'" + key + "': " + meshName +
                             "'s vertex normals cancel at the decal's centre and its triangle "
                             "there has no area: the decal has no normal to lie along");
    }
    f.n = glm::normalize(glm::transpose(glm::inverse(m3)) * n);
    glm::vec3 t = m3 * glm::vec3(tangent);
    t -= f.n * glm::dot(f.n, t);
    if (glm::length(t) < 1e-6f) // no usable dP/du: any direction across N
        t = glm::cross(f.n, std::abs(f.n.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0));
    t = glm::normalize(t);
    const glm::vec3 b = (tangent.w < 0 ? -1.0f : 1.0f) * glm::cross(f.n, t); // along dP/dv
    const float a = glm::radians(decal.rotate);
    f.t = std::cos(a) * t + std::sin(a) * b;
    f.b = -std::sin(a) * t + std::cos(a) * b;
    f.size = decal.size;
    f.depth = decal.depth;
    return f;
}

AlphaGrid patternAlpha(const Decal& decal, const ImageData* image) {
    AlphaGrid g;
    if (image) {
        g.width = image->width, g.height = image->height;
        g.values.resize(size_t(g.width) * g.height);
        // The RGBA8 bytes the GPU samples (loadPatternImage): alpha = byte / 255.
        if (image->type != PixelType::U8 || image->channels != 4)
            throw Error("patternAlpha: the pattern image is not RGBA8");
        const uint8_t* v = image->data<uint8_t>();
        for (size_t p = 0; p < g.values.size(); ++p)
            g.values[p] = float(v[4 * p + 3]) / 255.0f;
        return g;
    }
    g.width = g.height = kFunctionPatternTexels;
    g.values.resize(size_t(g.width) * g.height);
    for (uint32_t y = 0; y < g.height; ++y)
        for (uint32_t x = 0; x < g.width; ++x)
            g.values[size_t(y) * g.width + x] = decalPatternAlpha(
                decal.pattern, (glm::vec2(x, y) + 0.5f) / float(kFunctionPatternTexels));
    return g;
}

std::vector<ConvexPiece> decalOutline(const Decal& decal, const AlphaGrid& alpha) {
    if (decal.outline == Decal::Outline::Traced) {
        const char* advice = " (a smoother or smaller pattern, a higher outline_threshold, or "
                             "outline = 'hull' stays within it)";
        std::vector<Loop> traced;
        try {
            traced = traceOutline(alpha, decal.outlineThreshold, kMaxTracedOutlineVertices);
        } catch (const InputError& e) {
            throw InputError(std::string(e.what()) + ", over texel's budget of " +
                             std::to_string(kMaxTracedOutlineVertices) +
                             " vertices for a traced outline" + advice);
        }
        // Tracing is linear in the texels; simplifying and triangulating grow much faster: with
        // the vertices, and, as every hole is joined to its outer loop, with vertices x loops.
        // Those are the budget (README, "Input limits").
        size_t vertices = 0;
        for (const Loop& loop : traced)
            vertices += loop.size();
        const std::string traced_ = "the outline traced at outline_threshold " +
                                    formatNumber(decal.outlineThreshold) + " has " +
                                    std::to_string(vertices) + " vertices in " +
                                    std::to_string(traced.size()) + " loops";
        if (vertices > kMaxTracedOutlineVertices)
            throw InputError(traced_ + ", over texel's budget of " +
                             std::to_string(kMaxTracedOutlineVertices) +
                             " vertices for a traced outline" + advice);
        if (vertices * traced.size() > kMaxTracedOutlineWork)
            throw InputError(traced_ +
                             ": vertices x loops = " + std::to_string(vertices * traced.size()) +
                             ", over texel's budget of " + std::to_string(kMaxTracedOutlineWork) +
                             " for a traced outline" + advice);
        const std::vector<Loop> loops =
            simplifyOutline(traced, decal.outlineTolerance, alpha.width, alpha.height);
        std::vector<ConvexPiece> pieces;
        for (const Triangle2& t : triangulateRegion(loops))
            pieces.push_back({t[0], t[1], t[2]});
        return pieces;
    }
    constexpr float kCutoff = 1.0f / 512.0f;
    std::vector<glm::vec2> corners;
    glm::vec2 lo{1.0f}, hi{0.0f};
    auto cover = [&](glm::vec2 c0, glm::vec2 c1) {
        c0 = glm::clamp(c0, 0.0f, 1.0f), c1 = glm::clamp(c1, 0.0f, 1.0f);
        lo = glm::min(lo, c0), hi = glm::max(hi, c1);
        for (glm::vec2 c : {c0, glm::vec2(c1.x, c0.y), c1, glm::vec2(c0.x, c1.y)})
            corners.push_back(c);
    };
    if (!decal.patternImage.empty()) {
        const glm::vec2 texel(1.0f / float(alpha.width), 1.0f / float(alpha.height));
        for (uint32_t y = 0; y < alpha.height; ++y)
            for (uint32_t x = 0; x < alpha.width; ++x)
                if (alpha.at(x, y) > kCutoff)
                    cover((glm::vec2(x, y) - 0.5f) * texel, (glm::vec2(x, y) + 1.5f) * texel);
    } else {
        constexpr int kCells = 64, kSamples = 4; // samples per cell side, corners included
        for (int y = 0; y < kCells; ++y)
            for (int x = 0; x < kCells; ++x) {
                bool covered = false;
                for (int j = 0; j <= kSamples && !covered; ++j)
                    for (int i = 0; i <= kSamples && !covered; ++i) {
                        const glm::vec2 st =
                            (glm::vec2(x, y) + glm::vec2(i, j) / float(kSamples)) / float(kCells);
                        covered = decalPatternAlpha(decal.pattern, st) > kCutoff;
                    }
                if (covered)
                    cover(glm::vec2(x, y) / float(kCells), glm::vec2(x + 1, y + 1) / float(kCells));
            }
    }
    if (corners.empty()) return {};
    if (decal.outline == Decal::Outline::Quad) return {{lo, {hi.x, lo.y}, hi, {lo.x, hi.y}}};
    return {convexHull(std::move(corners))};
}

std::vector<Vertex> detailPolygons(const DecalFrame& frame, const std::vector<ConvexPiece>& pieces,
                                   const Mesh& mesh, const glm::mat4& model) {
    std::vector<Vertex> out;
    // Each piece's bounds, to skip the pieces a triangle cannot reach.
    std::vector<std::pair<glm::vec2, glm::vec2>> bounds;
    for (const ConvexPiece& piece : pieces) {
        glm::vec2 lo(INFINITY), hi(-INFINITY);
        for (glm::vec2 p : piece)
            lo = glm::min(lo, p), hi = glm::max(hi, p);
        bounds.push_back({lo, hi});
    }
    const float half = 0.5f * frame.depth;
    for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        const std::array<const Vertex*, 3> v = {&mesh.vertices[mesh.indices[i]],
                                                &mesh.vertices[mesh.indices[i + 1]],
                                                &mesh.vertices[mesh.indices[i + 2]]};
        std::array<glm::vec3, 3> w;
        for (int k = 0; k < 3; ++k)
            w[k] = worldPoint(model, v[k]->position);
        // Only the side of the surface the decal faces (not the far side of a thin object).
        if (!(glm::dot(glm::cross(w[1] - w[0], w[2] - w[0]), frame.n) > 0)) continue;
        const std::array<glm::vec3, 3> l = {frame.local(w[0]), frame.local(w[1]),
                                            frame.local(w[2])};
        // A triangle wholly outside the decal's box clips to nothing: skipped before any of the
        // clipping's work (most of a large mesh's triangles, for each decal on it).
        const glm::vec3 lo3 = glm::min(l[0], glm::min(l[1], l[2]));
        const glm::vec3 hi3 = glm::max(l[0], glm::max(l[1], l[2]));
        if (hi3.z < -half || lo3.z > half || hi3.x < 0 || lo3.x > 1 || hi3.y < 0 || lo3.y > 1)
            continue;
        std::vector<ClipVertex> poly = {{l[0], {1, 0, 0}}, {l[1], {0, 1, 0}}, {l[2], {0, 0, 1}}};
        poly = clip(poly, [&](glm::vec3 l) { return l.z + half; });
        poly = clip(poly, [&](glm::vec3 l) { return half - l.z; });
        // The pattern's square: traced pieces may reach past it by rounding.
        poly = clip(poly, [](glm::vec3 l) { return l.x; });
        poly = clip(poly, [](glm::vec3 l) { return 1 - l.x; });
        poly = clip(poly, [](glm::vec3 l) { return l.y; });
        poly = clip(poly, [](glm::vec3 l) { return 1 - l.y; });
        if (poly.size() < 3) continue;
        glm::vec2 lo(INFINITY), hi(-INFINITY);
        for (const ClipVertex& c : poly)
            lo = glm::min(lo, glm::vec2(c.local)), hi = glm::max(hi, glm::vec2(c.local));
        auto vertex = [&](const ClipVertex& c) {
            Vertex r;
            r.position = glm::vec3(0.0f);
            r.normal = glm::vec3(0.0f);
            glm::vec3 t(0.0f);
            for (int k = 0; k < 3; ++k) {
                r.position += c.weights[k] * v[k]->position;
                r.normal += c.weights[k] * v[k]->normal;
                t += c.weights[k] * glm::vec3(v[k]->tangent);
            }
            // Vertex normals that cancel: the triangle's own normal (as placeDecal does).
            if (!(glm::length(r.normal) > 1e-6f))
                r.normal =
                    glm::cross(v[1]->position - v[0]->position, v[2]->position - v[0]->position);
            r.normal = glm::normalize(r.normal);
            r.tangent = glm::vec4(glm::length(t) > 0 ? glm::normalize(t) : glm::vec3(1, 0, 0),
                                  v[0]->tangent.w);
            r.uv = glm::vec2(c.local);
            return r;
        };
        for (size_t p = 0; p < pieces.size(); ++p) {
            if (bounds[p].first.x > hi.x || bounds[p].second.x < lo.x || bounds[p].first.y > hi.y ||
                bounds[p].second.y < lo.y)
                continue;
            std::vector<ClipVertex> cut = poly;
            const ConvexPiece& piece = pieces[p];
            for (size_t e = 0; e < piece.size() && cut.size() >= 3; ++e) {
                // An edge two pieces share is evaluated from the same end in both (the sign
                // flipped), so both cut the triangle at the same points, to the last bit.
                glm::vec2 a = piece[e], b = piece[(e + 1) % piece.size()];
                const bool swap = b.x < a.x || (b.x == a.x && b.y < a.y);
                if (swap) std::swap(a, b);
                const float sign = swap ? -1.0f : 1.0f;
                cut =
                    clip(cut, [&](glm::vec3 l) { return sign * cross2(b - a, glm::vec2(l) - a); });
            }
            for (size_t k = 1; k + 1 < cut.size(); ++k) {
                out.push_back(vertex(cut[0]));
                out.push_back(vertex(cut[k]));
                out.push_back(vertex(cut[k + 1]));
            }
        }
    }
    return out;
}

} // namespace texel
