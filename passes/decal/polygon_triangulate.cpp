#include "passes/decal/polygon_triangulate.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace texel {
namespace {

using P = glm::dvec2;

double cross2(P a, P b) {
    return a.x * b.y - a.y * b.x;
}
double orient(P a, P b, P c) {
    return cross2(b - a, c - a);
}

bool insideLoop(const Loop& loop, glm::vec2 p) {
    bool in = false;
    for (size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
        const glm::vec2 a = loop[i], b = loop[j];
        if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x)
            in = !in;
    }
    return in;
}

// Segments ab and cd cross at a point inside both (not at an end, not collinear).
bool properlyCross(P a, P b, P c, P d) {
    const double o1 = orient(a, b, c), o2 = orient(a, b, d);
    const double o3 = orient(c, d, a), o4 = orient(c, d, b);
    return ((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0));
}

// c in the closed triangle (a, b, d), counter-clockwise.
bool inTriangle(P a, P b, P d, P c) {
    return orient(a, b, c) >= 0 && orient(b, d, c) >= 0 && orient(d, a, c) >= 0;
}

// Joins `hole` (clockwise) into `poly` (counter-clockwise, maybe already bridged) by a bridge
// from the hole's rightmost vertex M to a vertex of poly that M sees: the ray from M along +s
// hits poly's nearest edge at I; that edge's rightmost end P sees M unless a reflex vertex of
// poly lies in the triangle (M, I, P), in which case the one with the smallest angle to the ray
// does (Eberly 2002, section 3).
void bridge(std::vector<P>& poly, const std::vector<P>& hole) {
    size_t m = 0;
    for (size_t i = 1; i < hole.size(); ++i)
        if (hole[i].x > hole[m].x) m = i;
    const P M = hole[m];
    const size_t n = poly.size();
    double best = std::numeric_limits<double>::infinity();
    size_t pick = SIZE_MAX;
    P I{0.0};
    for (size_t i = 0; i < n; ++i) {
        const P a = poly[i], b = poly[(i + 1) % n];
        // A vertex on M's row (traced vertices share rows: crossings of one grid row) is hit
        // where it is, whichever side its edges leave it to.
        if (a.y == M.y && a.x >= M.x && a.x < best) {
            best = a.x, I = a, pick = i;
            continue;
        }
        // Edges crossing M's row strictly between their ends.
        if (!((a.y < M.y && b.y > M.y) || (a.y > M.y && b.y < M.y))) continue;
        const double x = a.x + (M.y - a.y) * (b.x - a.x) / (b.y - a.y);
        if (x < M.x || x >= best) continue;
        best = x;
        I = {x, M.y};
        pick = a.x > b.x ? i : (i + 1) % n;
    }
    if (pick == SIZE_MAX) return; // not inside: cannot happen for a hole of this boundary
    if (poly[pick] != I) {
        // Reflex vertices inside (M, I, P) would hide P from M.
        const P Pp = poly[pick];
        double bestAngle = std::numeric_limits<double>::infinity(), bestDist = bestAngle;
        size_t reflexPick = SIZE_MAX;
        for (size_t i = 0; i < n; ++i) {
            const P v = poly[i];
            if (v == Pp) continue;
            const P prev = poly[(i + n - 1) % n], next = poly[(i + 1) % n];
            if (orient(prev, v, next) >= 0) continue; // convex or flat
            const bool in =
                orient(M, I, Pp) > 0 ? inTriangle(M, I, Pp, v) : inTriangle(M, Pp, I, v);
            if (!in) continue;
            const double angle = std::atan2(std::abs(v.y - M.y), v.x - M.x);
            const double dist = glm::length(v - M);
            if (angle < bestAngle || (angle == bestAngle && dist < bestDist))
                bestAngle = angle, bestDist = dist, reflexPick = i;
        }
        if (reflexPick != SIZE_MAX) pick = reflexPick;
    }
    // Bridges make copies of a vertex: join at the copy whose inner angle holds the direction
    // to M (measured counter-clockwise from its outgoing edge, the inside being on the left).
    const P to = M - poly[pick];
    auto ccw = [](P from, P d) {
        const double a = std::atan2(cross2(from, d), glm::dot(from, d));
        return a < 0 ? a + 2 * 3.14159265358979323846 : a;
    };
    for (size_t i = 0; i < n; ++i) {
        if (poly[i] != poly[pick]) continue;
        const P out = poly[(i + 1) % n] - poly[i], in = poly[(i + n - 1) % n] - poly[i];
        if (ccw(out, to) < ccw(out, in)) {
            pick = i;
            break;
        }
    }
    std::vector<P> out(poly.begin(), poly.begin() + long(pick) + 1);
    for (size_t k = 0; k <= hole.size(); ++k)
        out.push_back(hole[(m + k) % hole.size()]);
    out.push_back(poly[pick]);
    out.insert(out.end(), poly.begin() + long(pick) + 1, poly.end());
    poly = std::move(out);
}

// Ear clipping of a weakly simple counter-clockwise polygon. A vertex is an ear when its corner
// is convex and no other vertex (other than copies of the corner's own, which bridges make)
// lies in its triangle; flat corners are dropped without a triangle.
void clipEars(const std::vector<P>& poly, std::vector<Triangle2>& out) {
    const size_t n = poly.size();
    if (n < 3) return;
    std::vector<size_t> prev(n), next(n);
    for (size_t i = 0; i < n; ++i)
        prev[i] = (i + n - 1) % n, next[i] = (i + 1) % n;
    size_t left = n, i = 0, sinceEar = 0;
    auto remove = [&](size_t v) {
        next[prev[v]] = next[v], prev[next[v]] = prev[v];
        --left;
        sinceEar = 0;
    };
    while (left >= 3) {
        const size_t a = prev[i], c = next[i];
        const P pa = poly[a], pb = poly[i], pc = poly[c];
        const double turn = orient(pa, pb, pc);
        if (turn == 0) { // flat or a spike of zero width: no area to cover
            remove(i);
            i = a;
            continue;
        }
        bool ear = turn > 0;
        for (size_t k = next[c]; ear && k != a; k = next[k]) {
            const P q = poly[k];
            if (q == pa || q == pb || q == pc) continue;
            // Only a reflex (or flat) vertex can be the first to enter the triangle: a convex
            // one inside it comes with a reflex one (Eberly 2002, section 2).
            if (orient(poly[prev[k]], q, poly[next[k]]) > 0) continue;
            if (inTriangle(pa, pb, pc, q)) ear = false;
        }
        // A bridge leaving a copy of b can cross the diagonal a-c with no vertex inside the
        // triangle: the diagonal must cross no edge (touching at shared ends is not crossing).
        for (size_t k = c; ear && next[k] != a; k = next[k])
            if (properlyCross(pa, pc, poly[k], poly[next[k]])) ear = false;
        // After a whole round without an ear (rounding on a nearly flat polygon), the next
        // convex corner is cut anyway rather than looping.
        if (ear || (turn > 0 && sinceEar > 2 * left)) {
            out.push_back({glm::vec2(pa), glm::vec2(pb), glm::vec2(pc)});
            remove(i);
            i = a;
            continue;
        }
        i = c;
        if (++sinceEar > 4 * left)
            break; // nothing convex left: degenerate remains // nothing convex left: degenerate
                   // remains
    }
}

} // namespace

bool insideRegion(const std::vector<Loop>& loops, glm::vec2 p) {
    bool in = false;
    for (const Loop& l : loops)
        if (insideLoop(l, p)) in = !in;
    return in;
}

std::vector<Triangle2> triangulateRegion(const std::vector<Loop>& loops) {
    std::vector<size_t> outers, holes;
    for (size_t l = 0; l < loops.size(); ++l)
        (signedArea(loops[l]) > 0 ? outers : holes).push_back(l);
    // Each hole belongs to the smallest outer boundary around it.
    std::vector<std::vector<size_t>> holesOf(loops.size());
    for (size_t h : holes) {
        size_t owner = SIZE_MAX;
        for (size_t o : outers)
            if (insideLoop(loops[o], loops[h][0]) &&
                (owner == SIZE_MAX || signedArea(loops[o]) < signedArea(loops[owner])))
                owner = o;
        if (owner != SIZE_MAX) holesOf[owner].push_back(h);
    }
    std::vector<Triangle2> out;
    for (size_t o : outers) {
        std::vector<P> poly(loops[o].begin(), loops[o].end());
        // Rightmost holes first, so each bridge sees the boundary with the holes right of it
        // already joined.
        std::vector<std::pair<double, size_t>> order;
        for (size_t h : holesOf[o]) {
            double x = -std::numeric_limits<double>::infinity();
            for (glm::vec2 v : loops[h])
                x = std::max(x, double(v.x));
            order.push_back({x, h});
        }
        std::sort(order.begin(), order.end(), std::greater<>());
        for (const auto& [x, h] : order)
            bridge(poly, std::vector<P>(loops[h].begin(), loops[h].end()));
        clipEars(poly, out);
    }
    return out;
}

} // namespace texel
