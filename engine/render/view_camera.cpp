#include "engine/render/view_camera.h"

#include "engine/render/frame_data.h"

#include <cmath>

namespace texel {
namespace {

// The spec's table: sc, tc, ma axes per face (+X, -X, +Y, -Y, +Z, -Z).
struct FaceAxes {
    glm::vec3 s, t, m;
};
constexpr FaceAxes kFaces[6] = {
    {{0, 0, -1}, {0, -1, 0}, {1, 0, 0}},  {{0, 0, 1}, {0, -1, 0}, {-1, 0, 0}},
    {{1, 0, 0}, {0, 0, 1}, {0, 1, 0}},    {{1, 0, 0}, {0, 0, -1}, {0, -1, 0}},
    {{1, 0, 0}, {0, -1, 0}, {0, 0, 1}},   {{-1, 0, 0}, {0, -1, 0}, {0, 0, -1}},
};

float sign(float x) {
    return x > 0.0f ? 1.0f : (x < 0.0f ? -1.0f : 0.0f);
}

// Row r of a column-major glm matrix.
glm::vec4 row(const glm::mat4& m, int r) {
    return {m[0][r], m[1][r], m[2][r], m[3][r]};
}

} // namespace

ViewCamera ViewCamera::of(const Camera& camera, float aspect) {
    return {viewMatrix(camera), projectionMatrix(camera, aspect), camera.position, camera.far};
}

bool ViewCamera::mirrored() const {
    return glm::determinant(glm::mat3(view)) < 0.0f;
}

glm::mat4 reflectionAbout(glm::vec4 plane) {
    const glm::vec3 n(plane);
    const float k = 2.0f / glm::dot(n, n);
    glm::mat4 r(1.0f);
    for (int c = 0; c < 3; ++c)
        for (int rr = 0; rr < 3; ++rr)
            r[c][rr] -= k * n[rr] * n[c];
    r[3] = glm::vec4(-k * plane.w * n, 1.0f);
    return r;
}

ViewCamera reflectedView(const ViewCamera& camera, glm::vec4 plane) {
    const glm::mat4 r = reflectionAbout(plane);
    ViewCamera v = camera;
    v.view = camera.view * r;
    v.position = glm::vec3(r * glm::vec4(camera.position, 1.0f));
    return v;
}

ViewCamera withObliqueNearPlane(const ViewCamera& camera, glm::vec4 plane) {
    // The plane in view space (planes transform by the inverse transpose) and in clip space.
    const glm::vec4 c = glm::transpose(glm::inverse(camera.view)) * plane;
    const glm::mat4& m = camera.projection;
    const glm::vec4 cClip = glm::transpose(glm::inverse(m)) * c;
    // The frustum corner opposite the plane, in view space: it must stay inside the far plane.
    const glm::vec4 q = glm::inverse(m) * glm::vec4(sign(cClip.x), sign(cClip.y), 1.0f, 1.0f);
    // Depth row = a c: z_clip = 0 on the plane; a puts q on the far plane (z_clip = w_clip).
    const glm::vec4 depthRow = c * (glm::dot(row(m, 3), q) / glm::dot(c, q));
    ViewCamera v = camera;
    for (int col = 0; col < 4; ++col)
        v.projection[col][2] = depthRow[col];
    return v;
}

ViewCamera cubeFaceView(glm::vec3 position, int face, float near, float far) {
    const FaceAxes& f = kFaces[face];
    // View space: x = sc, y = -tc, z = -ma, so the projection's x / -z = sc / ma and its
    // flipped y / -z = tc / ma, which are 2 s - 1 and 2 t - 1.
    glm::mat4 view(1.0f);
    const glm::vec3 rows[3] = {f.s, -f.t, -f.m};
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c)
            view[c][r] = rows[r][c];
        view[3][r] = -glm::dot(rows[r], position);
    }
    Camera square;
    square.fov = 90.0f;
    square.near = near;
    square.far = far;
    return {view, projectionMatrix(square, 1.0f), position, far};
}

CubeTexel cubeFaceOf(glm::vec3 r) {
    const glm::vec3 a = glm::abs(r);
    int face;
    if (a.x >= a.y && a.x >= a.z) {
        face = r.x >= 0 ? 0 : 1;
    } else if (a.y >= a.z) {
        face = r.y >= 0 ? 2 : 3;
    } else {
        face = r.z >= 0 ? 4 : 5;
    }
    const FaceAxes& f = kFaces[face];
    const float ma = std::abs(glm::dot(f.m, r));
    return {face, glm::vec2(glm::dot(f.s, r) / ma + 1.0f, glm::dot(f.t, r) / ma + 1.0f) * 0.5f};
}

} // namespace texel
