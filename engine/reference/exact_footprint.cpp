#include "engine/reference/exact_footprint.h"

#include "engine/core/error.h"
#include "engine/reference/mapping_textures.h"

#include <algorithm>
#include <cmath>

namespace texel::ref {
namespace {

using Polygon = std::vector<glm::dvec2>;

// Sutherland-Hodgman against the half plane sign * (y - bound) >= 0.
Polygon clipY(const Polygon& in, double bound, double sign) {
    Polygon out;
    const size_t n = in.size();
    for (size_t i = 0; i < n; ++i) {
        const glm::dvec2 a = in[i], b = in[(i + 1) % n];
        const double da = sign * (a.y - bound), db = sign * (b.y - bound);
        if (da >= 0) out.push_back(a);
        if ((da >= 0) != (db >= 0)) {
            const double t = da / (da - db);
            out.push_back({a.x + t * (b.x - a.x), bound});
        }
    }
    return out;
}

// Vertical extent of a convex polygon at x (0 outside it).
double heightAt(const Polygon& p, double x) {
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < p.size(); ++i) {
        const glm::dvec2 a = p[i], b = p[(i + 1) % p.size()];
        if (x < std::min(a.x, b.x) || x > std::max(a.x, b.x)) continue;
        if (a.x == b.x) {
            lo = std::min({lo, a.y, b.y}), hi = std::max({hi, a.y, b.y});
        } else {
            const double y = a.y + (x - a.x) / (b.x - a.x) * (b.y - a.y);
            lo = std::min(lo, y), hi = std::max(hi, y);
        }
    }
    return hi > lo ? hi - lo : 0.0;
}

// Sum of texel value * covered area over one row slab polygon (convex, inside y in [j, j+1]).
// A(X) = area left of X is the integral of the piecewise-linear height h; its breakpoints are the
// vertices' x, between them h is linear, so A is a trapezoid sum.
glm::dvec3 rowIntegral(const PeriodicTexels& tex, const Polygon& p, int64_t row, double& area) {
    std::vector<double> xs;
    for (const glm::dvec2& v : p)
        xs.push_back(v.x);
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
    if (xs.size() < 2) return glm::dvec3(0);
    std::vector<double> hs(xs.size()), cumulative(xs.size(), 0.0);
    for (size_t k = 0; k < xs.size(); ++k)
        hs[k] = heightAt(p, xs[k]);
    for (size_t k = 1; k < xs.size(); ++k)
        cumulative[k] = cumulative[k - 1] + 0.5 * (hs[k] + hs[k - 1]) * (xs[k] - xs[k - 1]);
    size_t k = 0;
    auto areaLeftOf = [&](double x) { // x non-decreasing over the calls
        if (x <= xs.front()) return 0.0;
        if (x >= xs.back()) return cumulative.back();
        while (xs[k + 1] < x)
            ++k;
        const double t = (x - xs[k]) / (xs[k + 1] - xs[k]);
        const double h = hs[k] + t * (hs[k + 1] - hs[k]);
        return cumulative[k] + 0.5 * (hs[k] + h) * (x - xs[k]);
    };
    glm::dvec3 sum(0);
    const int64_t first = int64_t(std::floor(xs.front())), last = int64_t(std::ceil(xs.back()));
    double left = 0.0;
    for (int64_t i = first; i < last; ++i) {
        const double right = areaLeftOf(double(i + 1));
        sum += (right - left) * tex.at(i, row);
        area += right - left;
        left = right;
    }
    return sum;
}

glm::dvec3 srgbTexel(double r, double g, double b) {
    return {srgbByteToLinear(r), srgbByteToLinear(g), srgbByteToLinear(b)};
}

} // namespace

PeriodicTexels texelsOfImage(const ImageData& image) {
    if (image.type != PixelType::U8 || image.empty() || image.bytes.size() != image.byteSize())
        throw Error("exact footprint reference: needs a consistent 8-bit image");
    PeriodicTexels t;
    t.width = image.width, t.height = image.height;
    t.texelsPerUv = {double(image.width), double(image.height)};
    const uint8_t* p = image.data<uint8_t>();
    const bool srgb = image.colorSpace == ColorSpace::SRGB;
    for (size_t i = 0; i < size_t(image.width) * image.height; ++i, p += image.channels) {
        glm::dvec3 c;
        for (uint32_t k = 0; k < 3; ++k) {
            const double byte = p[std::min(k, image.channels - 1)];
            c[k] = srgb ? srgbByteToLinear(byte) : byte / 255.0;
        }
        t.texels.push_back(c);
    }
    return t;
}

PeriodicTexels checkerTexels() {
    const glm::dvec3 light = srgbTexel(230, 230, 230), dark = srgbTexel(40, 40, 40);
    PeriodicTexels t;
    t.width = t.height = 2;
    t.texels = {light, dark, dark, light};
    t.texelsPerUv = {8.0, 8.0};
    return t;
}

double polygonArea(std::span<const glm::dvec2> p) {
    double a = 0;
    for (size_t i = 0; i < p.size(); ++i) {
        const glm::dvec2 u = p[i], v = p[(i + 1) % p.size()];
        a += u.x * v.y - v.x * u.y;
    }
    return 0.5 * std::abs(a);
}

glm::dvec3 polygonAverage(const PeriodicTexels& tex, std::span<const glm::dvec2> polygon) {
    if (polygon.empty()) throw Error("exact footprint reference: empty polygon");
    const Polygon poly(polygon.begin(), polygon.end());
    double ymin = INFINITY, ymax = -INFINITY;
    for (const glm::dvec2& v : poly)
        ymin = std::min(ymin, v.y), ymax = std::max(ymax, v.y);
    glm::dvec3 sum(0);
    double area = 0;
    for (int64_t j = int64_t(std::floor(ymin)); j < int64_t(std::ceil(ymax)); ++j) {
        const Polygon slab = clipY(clipY(poly, double(j), 1.0), double(j + 1), -1.0);
        if (slab.size() >= 3) sum += rowIntegral(tex, slab, j, area);
    }
    if (!(area > 0)) return tex.at(int64_t(std::floor(poly[0].x)), int64_t(std::floor(poly[0].y)));
    return sum / area;
}

glm::dvec3 boxAverage(const PeriodicTexels& tex, glm::dvec2 lo, glm::dvec2 hi) {
    const glm::dvec2 rect[4] = {lo, {hi.x, lo.y}, hi, {lo.x, hi.y}};
    return polygonAverage(tex, rect);
}

} // namespace texel::ref
