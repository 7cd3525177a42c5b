#include "engine/reference/mapping.h"

#include <algorithm>
#include <cmath>

namespace texel::ref {
namespace {

double wrap01(double u) {
    return u - std::floor(u);
}

// Right and up of cube face `axis` with outward sign `sign`, seen from outside: side faces
// (x, y) have up = +z, right = z x n; the top (+z) has up +y, the bottom up -y, right +x.
void faceFrame(int axis, double sign, dvec3& right, dvec3& up) {
    dvec3 n(0.0);
    n[axis] = sign;
    if (axis == 2) {
        right = dvec3(1, 0, 0);
        up = dvec3(0, sign, 0);
    } else {
        up = dvec3(0, 0, 1);
        right = glm::cross(up, n);
    }
}

} // namespace

dvec3 cylinderPoint(double u, double v) {
    return {std::cos(2 * kPi * u), std::sin(2 * kPi * u), v};
}

dvec3 spherePoint(double u, double v) {
    return {std::cos(2 * kPi * u) * std::cos(2 * kPi * v),
            std::sin(2 * kPi * u) * std::cos(2 * kPi * v), std::sin(2 * kPi * v)};
}

dvec2 cylinderInverseExact(dvec3 p) {
    return {wrap01(std::atan2(p.y, p.x) / (2 * kPi)), p.z};
}

dvec2 sphereInverseExact(dvec3 p) {
    const double z = std::clamp(p.z / glm::length(p), -1.0, 1.0);
    return {wrap01(std::atan2(p.y, p.x) / (2 * kPi)), std::asin(z) / (2 * kPi)};
}

dvec2 cylinderInverseLecture(dvec3 p) {
    const double x = p.x, y = p.y, z = p.z;
    if (x == 0) return {y, z};
    if (y == 0) return {x, z};
    return {(std::sqrt(x * x + y * y) - std::abs(y)) / x, z};
}

dvec2 sphereInverseLecture(dvec3 p) {
    const double x = p.x, y = p.y;
    if (x == 0 && y == 0) return {0, 0};
    const double r2 = x * x + y * y;
    const double k = (1 - std::sqrt(std::max(1 - r2, 0.0))) / r2;
    return {k * x, k * y};
}

dvec2 cylinderLectureClosedForm(dvec3 p) {
    return {p.x / (1 + std::abs(p.y)), p.z};
}
dvec2 sphereLectureClosedForm(dvec3 p) {
    return dvec2(p.x, p.y) / (1 + std::abs(p.z));
}

dvec3 upperHalfCircleFromStereo(double s, double z) {
    return {2 * s / (1 + s * s), (1 - s * s) / (1 + s * s), z};
}

dvec3 upperHemisphereFromStereo(dvec2 st) {
    const double d = 1 + glm::dot(st, st);
    return {2 * st.x / d, 2 * st.y / d, (1 - glm::dot(st, st)) / d};
}

dvec3 Frame::point(dvec3 p) const {
    const dvec3 d = p - centre;
    return dvec3(glm::dot(d, r), glm::dot(d, u), glm::dot(d, a)) / scale;
}

dvec3 Frame::direction(dvec3 d) const {
    return {glm::dot(d, r), glm::dot(d, u), glm::dot(d, a)};
}

Frame makeFrame(dvec3 axis, dvec3 centre, double scale) {
    Frame f;
    f.a = glm::normalize(axis);
    dvec3 up(0, 1, 0);
    if (std::abs(f.a.y) > 0.999) up = f.a.y > 0 ? dvec3(0, 0, -1) : dvec3(0, 0, 1);
    f.r = glm::normalize(glm::cross(up, f.a));
    f.u = glm::cross(f.a, f.r);
    f.centre = centre;
    f.scale = scale;
    return f;
}

int cubeMajorAxis(dvec3 q) {
    const dvec3 m = glm::abs(q);
    return (m.x >= m.y && m.x >= m.z) ? 0 : (m.y >= m.z ? 1 : 2);
}

dvec2 textureCoordinate(MapMode mode, bool lecture, dvec3 q) {
    switch (mode) {
    case MapMode::Planar:
        return {0.5 + 0.5 * q.x, 0.5 - 0.5 * q.y};
    case MapMode::Cylindrical: {
        if (!lecture) {
            const dvec2 st = cylinderInverseExact(q);
            return {st.x, 1 - st.y};
        }
        const double rho = std::hypot(q.x, q.y);
        const dvec2 st = cylinderInverseLecture(dvec3(q.x / rho, q.y / rho, q.z));
        return {st.x, 1 - st.y};
    }
    case MapMode::Spherical: {
        if (!lecture) {
            const dvec2 st = sphereInverseExact(q);
            return {st.x, 0.5 - 2 * st.y};
        }
        const dvec2 st = sphereInverseLecture(q / glm::length(q));
        return {st.x, 1 - st.y};
    }
    case MapMode::Cube: {
        const int axis = cubeMajorAxis(q);
        const double m = q[axis];
        dvec3 right, up;
        faceFrame(axis, m < 0 ? -1.0 : 1.0, right, up);
        return {0.5 + 0.5 * glm::dot(q, right) / std::abs(m),
                0.5 - 0.5 * glm::dot(q, up) / std::abs(m)};
    }
    default:
        return {0, 0};
    }
}

TriplanarSample triplanar(dvec3 q, dvec3 n, double k) {
    TriplanarSample s;
    n = glm::normalize(n);
    double sum = 0;
    for (int i = 0; i < 3; ++i) {
        dvec3 right, up;
        faceFrame(i, n[i] < 0 ? -1.0 : 1.0, right, up);
        s.uv[i] = {0.5 + 0.5 * glm::dot(q, right), 0.5 - 0.5 * glm::dot(q, up)};
        s.weight[i] = std::pow(std::abs(n[i]), k);
        sum += s.weight[i];
    }
    for (double& w : s.weight)
        w /= sum;
    return s;
}

} // namespace texel::ref
