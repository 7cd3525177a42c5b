#pragma once
// Independent CPU model of the environment's conventions (docs/environment.md), written from the
// documentation, not from shaders/common/environment.glsl: which face and where on its upright
// picture a world direction lands, the lat-long map's (u, v), its bilinear lookup, and the ray
// reflected off the analytic unit sphere at the origin.
#include "engine/core/image_data.h"
#include "engine/scene/environment.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

namespace texel::test {

constexpr float kPi = 3.14159265358979f;

// A point on one face's picture: a grows to the picture's right, b downwards, both in [-1, 1].
struct FacePoint {
    CubeFace face;
    float a, b;
};

// Sides: +y up; looking +x the right is +z, looking -x it is -z, looking -z (front) +x, looking
// +z -x. Looking up (+y): +z at the top, +x right; looking down (-y): -z at the top, +x right.
inline FacePoint facePoint(glm::vec3 d) {
    const glm::vec3 m = glm::abs(d);
    if (m.x >= m.y && m.x >= m.z)
        return d.x > 0 ? FacePoint{CubeFace::PosX, d.z / m.x, -d.y / m.x}
                       : FacePoint{CubeFace::NegX, -d.z / m.x, -d.y / m.x};
    if (m.y >= m.z)
        return d.y > 0 ? FacePoint{CubeFace::PosY, d.x / m.y, -d.z / m.y}
                       : FacePoint{CubeFace::NegY, d.x / m.y, d.z / m.y};
    return d.z < 0 ? FacePoint{CubeFace::NegZ, d.x / m.z, -d.y / m.z}
                   : FacePoint{CubeFace::PosZ, -d.x / m.z, -d.y / m.z};
}

// The direction through a face picture's point (the inverse of facePoint).
inline glm::vec3 faceDirection(CubeFace f, float a, float b) {
    switch (f) {
    case CubeFace::PosX:
        return glm::normalize(glm::vec3(1, -b, a));
    case CubeFace::NegX:
        return glm::normalize(glm::vec3(-1, -b, -a));
    case CubeFace::PosY:
        return glm::normalize(glm::vec3(a, 1, -b));
    case CubeFace::NegY:
        return glm::normalize(glm::vec3(a, -1, b));
    case CubeFace::NegZ:
        return glm::normalize(glm::vec3(a, -b, -1));
    case CubeFace::PosZ:
        return glm::normalize(glm::vec3(-a, -b, 1));
    }
    return {};
}

// Lat-long: the centre column looks down -z, u grows towards +x, the top row is +y.
inline glm::vec2 latLongUV(glm::vec3 d) {
    d = glm::normalize(d);
    return {0.5f + std::atan2(d.x, -d.z) / (2 * kPi),
            std::acos(std::clamp(d.y, -1.0f, 1.0f)) / kPi};
}
inline glm::vec3 latLongDirection(float u, float v) {
    const float phi = 2 * kPi * (u - 0.5f), theta = kPi * v;
    return {std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)};
}

// Bilinear lookup of an RGBA32F lat-long image at (u, v): u wraps, v clamps.
inline glm::vec3 sampleLatLong(const ImageData& img, glm::vec2 uv) {
    const float x = uv.x * float(img.width) - 0.5f, y = uv.y * float(img.height) - 0.5f;
    const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
    const float fx = x - float(x0), fy = y - float(y0);
    auto at = [&](int xi, int yi) {
        xi = ((xi % int(img.width)) + int(img.width)) % int(img.width);
        yi = std::clamp(yi, 0, int(img.height) - 1);
        const float* p = img.data<float>() + (size_t(yi) * img.width + size_t(xi)) * 4;
        return glm::vec3(p[0], p[1], p[2]);
    };
    return glm::mix(glm::mix(at(x0, y0), at(x0 + 1, y0), fx),
                    glm::mix(at(x0, y0 + 1), at(x0 + 1, y0 + 1), fx), fy);
}

// A smooth environment with structure in every direction (a few cycles around the horizon and
// from pole to pole), as an RGBA32F lat-long image.
inline ImageData syntheticLatLong(uint32_t w, uint32_t h) {
    ImageData img = ImageData::make(w, h, 4, PixelType::F32, ColorSpace::Linear);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const glm::vec3 d =
                latLongDirection((float(x) + 0.5f) / float(w), (float(y) + 0.5f) / float(h));
            float* p = img.data<float>() + (size_t(y) * w + x) * 4;
            p[0] = 0.5f + 0.4f * std::sin(3 * d.x + 1) * std::cos(2 * d.y);
            p[1] = 0.5f + 0.4f * std::sin(4 * d.z - 2 * d.y);
            p[2] = 0.5f + 0.3f * d.y + 0.15f * std::cos(5 * d.x * d.z);
            p[3] = 1;
        }
    return img;
}

// The reflection of the ray (origin o, unit direction d) off the unit sphere at the origin, and
// the cosine between the normal and the view there; nothing when the ray misses.
struct SphereReflection {
    glm::vec3 point, normal, reflected;
    float cosView;
};
inline std::optional<SphereReflection> reflectOffUnitSphere(glm::vec3 o, glm::vec3 d) {
    const float b = glm::dot(o, d), c = glm::dot(o, o) - 1.0f, disc = b * b - c;
    if (disc <= 0) return std::nullopt;
    const float t = -b - std::sqrt(disc);
    if (t <= 0) return std::nullopt;
    SphereReflection r;
    r.point = o + t * d;
    r.normal = glm::normalize(r.point);
    r.reflected = d - 2 * glm::dot(d, r.normal) * r.normal;
    r.cosView = -glm::dot(d, r.normal);
    return r;
}

} // namespace texel::test
