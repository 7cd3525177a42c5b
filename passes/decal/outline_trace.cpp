#include "passes/decal/outline_trace.h"

#include "engine/core/error.h"
#include "engine/scene/toml_reader.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <set>
#include <string>

namespace texel {
namespace {

// The traced grid: the texel centres, a ring at the square's border holding the edge texels'
// values (clamp to edge), and a ring of zeros kEps outside it, so every loop closes inside the
// grid. Crossings in the zero ring lie within kEps of the border and are moved onto it.
constexpr double kEps = 1e-5;

struct Grid {
    const AlphaGrid& alpha;
    int nx, ny; // nodes per row and column

    explicit Grid(const AlphaGrid& a) : alpha(a), nx(int(a.width) + 4), ny(int(a.height) + 4) {}

    static double coord(int i, uint32_t texels) {
        if (i == 0) return -kEps;
        if (i == 1) return 0;
        if (i == int(texels) + 2) return 1;
        if (i == int(texels) + 3) return 1 + kEps;
        return (i - 2 + 0.5) / texels;
    }
    glm::dvec2 position(int i, int j) const {
        return {coord(i, alpha.width), coord(j, alpha.height)};
    }
    double value(int i, int j) const {
        if (i == 0 || j == 0 || i == nx - 1 || j == ny - 1) return 0;
        const int x = std::clamp(i - 2, 0, int(alpha.width) - 1);
        const int y = std::clamp(j - 2, 0, int(alpha.height) - 1);
        return alpha.at(uint32_t(x), uint32_t(y));
    }
    // Edge ids: 2 * node + 0 for the edge to the node's right, + 1 for the edge above it.
    int64_t horizontal(int i, int j) const { return 2 * (int64_t(j) * nx + i); }
    int64_t vertical(int i, int j) const { return 2 * (int64_t(j) * nx + i) + 1; }

    // Where the bilinear interpolant crosses `threshold` on edge `id` (linear along an edge).
    glm::vec2 crossing(int64_t id, double threshold) const {
        const int64_t node = id / 2;
        const int i = int(node % nx), j = int(node / nx);
        const int i1 = i + (id % 2 == 0), j1 = j + (id % 2 == 1);
        const double va = value(i, j), vb = value(i1, j1);
        const double x = (threshold - va) / (vb - va);
        const glm::dvec2 p = position(i, j) + x * (position(i1, j1) - position(i, j));
        return glm::vec2(glm::clamp(p, glm::dvec2(0.0), glm::dvec2(1.0)));
    }
};

double cross2(glm::dvec2 a, glm::dvec2 b) {
    return a.x * b.y - a.y * b.x;
}

// Douglas-Peucker on the chain pts[first..last] (indices modulo n), in texel units: marks
// the vertices kept.
void simplifyChain(const std::vector<glm::dvec2>& pts, size_t first, size_t last, double tol,
                   std::vector<bool>& keep) {
    const size_t n = pts.size();
    std::vector<std::pair<size_t, size_t>> stack{{first, last}};
    while (!stack.empty()) {
        const auto [a, b] = stack.back();
        stack.pop_back();
        const glm::dvec2 pa = pts[a % n], pb = pts[b % n];
        const glm::dvec2 d = pb - pa;
        const double len = glm::length(d);
        double worst = -1;
        size_t at = a;
        for (size_t k = a + 1; k < b; ++k) {
            const glm::dvec2 q = pts[k % n] - pa;
            // Distance to the segment (not the line: a chain can turn back past its ends).
            const double along = len > 0 ? glm::dot(q, d) / (len * len) : 0;
            const double dist = along <= 0   ? glm::length(q)
                                : along >= 1 ? glm::length(pts[k % n] - pb)
                                             : std::abs(cross2(d, q)) / len;
            if (dist > worst) worst = dist, at = k;
        }
        if (worst > tol) {
            keep[at % n] = true;
            stack.push_back({a, at});
            stack.push_back({at, b});
        }
    }
}

Loop simplifyLoop(const Loop& loop, double tol, glm::dvec2 scale) {
    const size_t n = loop.size();
    std::vector<glm::dvec2> pts(n);
    for (size_t i = 0; i < n; ++i)
        pts[i] = glm::dvec2(loop[i]) * scale;
    // Anchors: vertex 0 and the vertex farthest from it; each half simplified on its own.
    size_t far = 0;
    for (size_t i = 1; i < n; ++i)
        if (glm::length(pts[i] - pts[0]) > glm::length(pts[far] - pts[0])) far = i;
    std::vector<bool> keep(n, false);
    keep[0] = keep[far] = true;
    simplifyChain(pts, 0, far, tol, keep);
    simplifyChain(pts, far, n, tol, keep);
    Loop out;
    for (size_t i = 0; i < n; ++i)
        if (keep[i]) out.push_back(loop[i]);
    return out;
}

struct Segment {
    glm::dvec2 a, b;
    size_t loop, index; // edge `index` of loop `loop`: vertex index -> index + 1
};

// Closed segments ab and cd share a point.
bool touch(const Segment& p, const Segment& q) {
    auto orient = [](glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
        const double v = cross2(b - a, c - a);
        return v > 0 ? 1 : v < 0 ? -1 : 0;
    };
    auto within = [](glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) { // c on ab's box
        return std::min(a.x, b.x) <= c.x && c.x <= std::max(a.x, b.x) &&
               std::min(a.y, b.y) <= c.y && c.y <= std::max(a.y, b.y);
    };
    const int o1 = orient(p.a, p.b, q.a), o2 = orient(p.a, p.b, q.b);
    const int o3 = orient(q.a, q.b, p.a), o4 = orient(q.a, q.b, p.b);
    if (o1 != o2 && o3 != o4) return true;
    return (o1 == 0 && within(p.a, p.b, q.a)) || (o2 == 0 && within(p.a, p.b, q.b)) ||
           (o3 == 0 && within(q.a, q.b, p.a)) || (o4 == 0 && within(q.a, q.b, p.b));
}

// The loops that touch another loop or themselves (other than at the shared vertex of
// consecutive edges), found through a uniform grid of buckets over the square.
std::set<size_t> touchingLoops(const std::vector<Loop>& loops) {
    constexpr int kBuckets = 64;
    std::vector<Segment> segs;
    for (size_t l = 0; l < loops.size(); ++l)
        for (size_t i = 0; i < loops[l].size(); ++i)
            segs.push_back(
                {glm::dvec2(loops[l][i]), glm::dvec2(loops[l][(i + 1) % loops[l].size()]), l, i});
    std::vector<std::vector<size_t>> bucket(kBuckets * kBuckets);
    auto cell = [](double v) { return std::clamp(int(v * kBuckets), 0, kBuckets - 1); };
    for (size_t k = 0; k < segs.size(); ++k) {
        const Segment& s = segs[k];
        for (int y = cell(std::min(s.a.y, s.b.y)); y <= cell(std::max(s.a.y, s.b.y)); ++y)
            for (int x = cell(std::min(s.a.x, s.b.x)); x <= cell(std::max(s.a.x, s.b.x)); ++x)
                bucket[size_t(y) * kBuckets + size_t(x)].push_back(k);
    }
    std::set<size_t> bad;
    for (const std::vector<size_t>& b : bucket)
        for (size_t u = 0; u < b.size(); ++u)
            for (size_t v = u + 1; v < b.size(); ++v) {
                const Segment &p = segs[b[u]], &q = segs[b[v]];
                if (p.loop == q.loop) {
                    const size_t n = loops[p.loop].size();
                    if ((p.index + 1) % n == q.index || (q.index + 1) % n == p.index) continue;
                }
                if (touch(p, q)) bad.insert(p.loop), bad.insert(q.loop);
            }
    return bad;
}

} // namespace

double signedArea(const Loop& loop) {
    double a = 0;
    for (size_t i = 0; i < loop.size(); ++i)
        a += cross2(glm::dvec2(loop[i]), glm::dvec2(loop[(i + 1) % loop.size()]));
    return 0.5 * a;
}

std::vector<Loop> traceOutline(const AlphaGrid& alpha, float threshold, size_t maxVertices) {
    std::vector<Loop> loops;
    if (alpha.width == 0 || alpha.height == 0) return loops;
    const Grid g(alpha);
    const double thr = threshold;
    // (edge, next): the crossing the boundary goes to from the crossing on `edge`. An edge is
    // an exit of one of its two cells at most, so each edge appears once.
    std::vector<std::pair<int64_t, int64_t>> next;
    auto link = [&](int64_t from, int64_t to) {
        if (next.size() >= maxVertices)
            throw InputError("the outline traced at outline_threshold " + formatNumber(threshold) +
                             " has more than " + std::to_string(maxVertices) + " vertices");
        next.push_back({from, to});
    };
    for (int j = 0; j + 1 < g.ny; ++j)
        for (int i = 0; i + 1 < g.nx; ++i) {
            // Corners and edges counter-clockwise in (s, t): edge k runs corner k -> k + 1.
            const double v[4] = {g.value(i, j), g.value(i + 1, j), g.value(i + 1, j + 1),
                                 g.value(i, j + 1)};
            bool in[4];
            for (int k = 0; k < 4; ++k)
                in[k] = v[k] > thr;
            if (in[0] == in[1] && in[1] == in[2] && in[2] == in[3]) continue; // no boundary
            const int64_t edge[4] = {g.horizontal(i, j), g.vertical(i + 1, j),
                                     g.horizontal(i, j + 1), g.vertical(i, j)};
            int exits[2], entries[2], ne = 0, nn = 0;
            for (int k = 0; k < 4; ++k) {
                if (in[k] && !in[(k + 1) % 4]) exits[ne++] = k;
                if (!in[k] && in[(k + 1) % 4]) entries[nn++] = k;
            }
            if (ne == 1) {
                // Leaving the region on one edge, entering on the other: region on the left.
                link(edge[exits[0]], edge[entries[0]]);
            } else if (ne == 2) {
                // A saddle: the centre (the corners' mean) decides whether the inside corners
                // join through it (each exit turns to the next edge) or are cut off apart.
                const bool centreIn = (v[0] + v[1] + v[2] + v[3]) / 4 > thr;
                for (int e : exits)
                    link(edge[e], edge[centreIn ? (e + 1) % 4 : (e + 3) % 4]);
            }
        }
    // Followed from the lowest edge id up, as a table indexed by edge would be.
    std::sort(next.begin(), next.end());
    std::vector<bool> used(next.size(), false);
    auto find = [&](int64_t e) -> size_t {
        const auto it = std::lower_bound(next.begin(), next.end(), std::pair{e, INT64_MIN});
        return it != next.end() && it->first == e ? size_t(it - next.begin()) : SIZE_MAX;
    };
    for (size_t start = 0; start < next.size(); ++start) {
        if (used[start]) continue;
        Loop loop;
        for (size_t k = start; k != SIZE_MAX && !used[k]; k = find(next[k].second)) {
            const glm::vec2 p = g.crossing(next[k].first, thr);
            if (loop.empty() || p != loop.back()) loop.push_back(p);
            used[k] = true;
        }
        while (loop.size() > 1 && loop.back() == loop.front())
            loop.pop_back();
        if (loop.size() >= 3 && signedArea(loop) != 0) loops.push_back(std::move(loop));
    }
    return loops;
}

std::vector<Loop> simplifyOutline(const std::vector<Loop>& loops, float tolerance, uint32_t width,
                                  uint32_t height) {
    std::vector<Loop> out;
    const glm::dvec2 scale(width, height);
    for (const Loop& l : loops) {
        Loop s = tolerance > 0 ? simplifyLoop(l, tolerance, scale) : l;
        // A loop that keeps less than a triangle, or turns over, stays as traced.
        if (s.size() < 3 || (signedArea(s) > 0) != (signedArea(l) > 0)) s = l;
        out.push_back(std::move(s));
    }
    // Simplified loops may cut into each other where the traced ones came close: those keep
    // their traced vertices (which never touch), until none touch.
    for (int round = 0; round < 8; ++round) {
        const std::set<size_t> bad = touchingLoops(out);
        bool changed = false;
        for (size_t l : bad)
            if (out[l] != loops[l]) out[l] = loops[l], changed = true;
        if (!changed) break;
    }
    return out;
}

} // namespace texel
