#pragma once
// The CPU half of decals (passes/decal): where a decal sits on its target mesh, and the
// lecture's detail polygons ("表面细节多边形": "根据待生成的纹理构造细节多边形, 将细节多边形贴到
// 物体表面") -- polygons built from the pattern's alpha, attached to the surface by cutting them
// out of the target's own triangles, so they lie in the surface's planes exactly (up to float
// rounding) instead of on chords of a curved surface.
//
// The decal frame at centre C: N the surface normal there, T the mesh's dP/du turned by
// `rotate` about N (counter-clockwise from u towards v), B = w N x T along dP/dv turned the same
// way. A point p has decal coordinates
//   s = (p - C).T / size.x + 1/2,   t = (p - C).B / size.y + 1/2,   d = (p - C).N
// -- an orthographic projection along N, so (s, t) on a flat target is an undistorted copy of
// the pattern, and an image's row 0 (t = 0) lies towards -v as on a texture-mapped mesh.
#include "engine/core/image_data.h"
#include "engine/mesh/mesh.h"
#include "engine/scene/scene.h"
#include "passes/decal/outline_trace.h"

#include <glm/glm.hpp>

#include <vector>

namespace texel {

struct DecalFrame {
    glm::vec3 center{0.0f}, t{1, 0, 0}, b{0, 0, 1}, n{0, 1, 0}; // world space, orthonormal
    glm::vec2 size{1.0f};
    float depth = 1; // the slab |d| <= depth / 2 is the decal's (its box along N)

    // (s, t, d) of a world point.
    glm::vec3 local(const glm::vec3& p) const {
        const glm::vec3 q = p - center;
        return {glm::dot(q, t) / size.x + 0.5f, glm::dot(q, b) / size.y + 0.5f, glm::dot(q, n)};
    }
};

// The pattern's alpha at (s, t) (shaders/decal/patterns.inc has the same formulas):
//   solid 1; dome (1 - r^2)^2 for r = 2 |(s, t) - 1/2| < 1; box b(s) b(t) with
//   b(x) = smoothstep(0.2, 0.3, x) - smoothstep(0.7, 0.8, x) -- one tile of the height fields
//   of the same names (shaders/common/height_fields.glsl), so bump mapping shows the same shape.
float decalPatternAlpha(const std::string& pattern, glm::vec2 st);

// The CPU mesh the GPU draws for a MeshInstance (engine/render/gpu_scene.cpp builds the same).
Mesh meshOf(const MeshInstance& instance);

// The decal's frame on `mesh` drawn with `model`. InputError naming `key` ("decal.N") when its
// uv lies on no triangle of the mesh, or the mesh has no uv and no position is given.
DecalFrame placeDecal(const Decal& decal, const Mesh& mesh, const glm::mat4& model,
                      const std::string& key);

// Texels per side of the grid a built-in pattern is sampled on for a traced outline (its
// outline_tolerance is in these texels).
inline constexpr uint32_t kFunctionPatternTexels = 256;

// The alpha a traced outline follows: an image pattern's alpha channel (`image`, the RGBA8
// of loadPatternImage, byte / 255), or a built-in pattern at the texel centres of a
// kFunctionPatternTexels grid.
AlphaGrid patternAlpha(const Decal& decal, const ImageData* image);

// A convex polygon in (s, t), counter-clockwise.
using ConvexPiece = std::vector<glm::vec2>;

// The detail polygon's region in (s, t) as convex pieces that do not overlap:
//   Outline::Quad: one, the bounding square of the pattern's alpha > 1/512;
//   Outline::Hull: one, the convex hull of that region;
//   Outline::Traced: the triangles of the outline traced at alpha > outline_threshold and
//     simplified within outline_tolerance texels (outline_trace.h), concave, in pieces, with
//     holes (polygon_triangulate.h).
// For a built-in pattern, Quad and Hull take the cells of a 64 x 64 grid over [0, 1]^2 where
// any of 5 x 5 samples has alpha > 1/512; for an image, its texels with alpha > 1/512, each
// grown by half a texel (the reach of bilinear filtering).
// A traced outline with more than kMaxTracedOutlineVertices vertices before simplifying, or
// vertices x loops over kMaxTracedOutlineWork, is an InputError (the work budget of README
// "Input limits": simplifying and triangulating a 256^2 random-noise outline, 66,000 vertices in
// 4,400 loops, took 33 s).
std::vector<ConvexPiece> decalOutline(const Decal& decal, const AlphaGrid& alpha);
inline constexpr size_t kMaxTracedOutlineVertices = size_t(1) << 17;
inline constexpr size_t kMaxTracedOutlineWork = size_t(1) << 25;

// The detail polygons: the target's triangles facing N (N.face > 0) clipped to the slab
// |d| <= depth / 2, to the square [0, 1]^2 and to each piece (in (s, t)), as a triangle list of
// object-space vertices (the target's own model matrix draws them), each interpolated from its
// triangle's vertices with the same weights (position, normal, tangent), its uv the decal's
// (s, t).
std::vector<Vertex> detailPolygons(const DecalFrame& frame, const std::vector<ConvexPiece>& pieces,
                                   const Mesh& mesh, const glm::mat4& model);

} // namespace texel
