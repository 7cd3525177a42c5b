#pragma once
// The Utah teapot as the parametric surface it is: Martin Newell's 32 bicubic Bezier patches
// (1975), with the analytic partial derivatives Pu, Pv of each patch.
//   P(u, v) = sum_ij B_i(v) B_j(u) C_ij,  B the cubic Bernstein polynomials, u, v in [0, 1]
//   Pu = sum_ij B_i(v) B_j'(u) C_ij,  Pv = sum_ij B_i'(v) B_j(u) C_ij,  N = normalize(Pu x Pv)
// Where a patch row collapses to a point (the lid's knob, the bottom's centre) Pu = 0; the
// normal there is taken at v = 1e-3 instead. The data is z-up; it is turned to texel's y-up
// world by (x, y, z) -> (x, z, -y) (a rotation, so orientation is kept): spout on +X, handle
// on -X. It is then centred on the control points' bounding box and scaled by 2 / 6.525 (its
// length), so the teapot fits in [-1, 1]^3 like the other shapes.
#include "engine/mesh/mesh.h"

#include <glm/glm.hpp>

namespace texel {

constexpr int kTeapotPatchCount = 32;
// The segments per patch side of the teapot texel draws (GpuScene): (8 + 1)^2 vertices a patch.
constexpr int kTeapotSegments = 8;

struct PatchSample {
    glm::vec3 position, du, dv; // P, Pu, Pv in texel's frame (after the turn and scale)
};

// Patch `patch` (0..31) at (u, v).
PatchSample evalTeapotPatch(int patch, float u, float v);

// The 16 control points C_ij of every patch in texel's frame (after the turn and scale, which
// are affine, so the patches they span are the same), patch-major, index i * 4 + j (i along v,
// j along u), w = 1: what a shader needs to evaluate P, Pu, Pv exactly.
std::vector<glm::vec4> teapotControlPoints();

// Every patch tessellated into segments x segments quads (own vertices per patch, analytic
// normals and tangents, triangles CCW about Pu x Pv, degenerate triangles dropped). With
// `keepUVs` each patch carries its own (u, v) as texture coordinates; without, uv is zero and
// hasUVs false: a mesh that needs a projection mapping, like an OBJ without `vt`.
Mesh makeTeapot(int segments = 8, bool keepUVs = true);

} // namespace texel
