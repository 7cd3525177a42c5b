#pragma once
// The camera of one view of the frame (passes/frame/view.h): a view matrix, a projection and
// the eye, as matrices rather than a look-at Camera, so the frame can render for cameras no
// Camera describes: a planar mirror's virtual viewpoint (the view matrix composed with a
// reflection, det < 0), a projection whose near plane is the mirror (oblique clipping), and
// the six faces of a cube map (which are mirrored by the cube map's own convention).
#include "engine/scene/scene.h"

#include <glm/glm.hpp>

namespace texel {

struct ViewCamera {
    glm::mat4 view{1.0f};       // world -> view space (right-handed, looking down -Z)
    glm::mat4 projection{1.0f}; // view -> Vulkan clip space (depth 0..1, y down)
    glm::vec3 position{0.0f};   // the eye in world space (lighting's view vector)
    float far = 100.0f;         // the far plane's distance (filters.glsl's reference footprint)

    // The scene camera's view at `aspect` (width / height).
    static ViewCamera of(const Camera& camera, float aspect);
    glm::mat4 viewProj() const { return projection * view; }
    // The view matrix reverses orientation (det < 0): triangles' winding on screen is reversed,
    // so the view renders with clockwise front faces (PassBuilder::frontFace).
    bool mirrored() const;
};

// Reflection about the plane dot(n, x) + d = 0 (plane = (n, d), n of any length): the
// Householder matrix I - 2 n n^T / |n|^2 with its translation. Its determinant is -1.
glm::mat4 reflectionAbout(glm::vec4 plane);

// The lecture's virtual viewpoint (虚视点) of a planar mirror: the scene as seen in the mirror
// is the scene seen by `camera` after reflecting every point about `plane`: view * R. The eye
// moves to its mirror image (lighting is computed for the reflected eye, which sees the same
// world points along the same rays as the mirror shows). The result is mirrored().
ViewCamera reflectedView(const ViewCamera& camera, glm::vec4 plane);

// Oblique near-plane clipping (Lengyel 2005, "Oblique View Frustum Depth Projection and
// Clipping", adapted to Vulkan's 0..1 depth): the projection's near plane is replaced by
// `plane` (world space, dot(n, x) + d >= 0 kept), and the far plane tilted so the original
// frustum stays inside. Used by mirror views so nothing behind the mirror is drawn into them.
// `plane` must not contain the eye; depth values are the oblique projection's own.
ViewCamera withObliqueNearPlane(const ViewCamera& camera, glm::vec4 plane);

// One face of a cube map seen from `position`, by Vulkan's face selection ("Cube Map Face
// Selection" in the specification): layer f = +X, -X, +Y, -Y, +Z, -Z; texel (s, t) of face f
// holds direction r with (sc, tc, ma) from the spec's table, s = (sc / |ma| + 1) / 2 across the
// row, t = (tc / |ma| + 1) / 2 down the rows. A 90-degree square view whose rows are
// (sc, -tc, -ma) axes: mirrored() for every face (a cube map is seen from inside).
ViewCamera cubeFaceView(glm::vec3 position, int face, float near, float far);

// The face and (s, t) in [0, 1]^2 where a cube map stores direction `r` (the spec's table;
// ties between axes go to x, then y). For references and tests.
struct CubeTexel {
    int face = 0;
    glm::vec2 st{0.0f};
};
CubeTexel cubeFaceOf(glm::vec3 r);

} // namespace texel
