#pragma once
// Vertex attribute generation for meshes that arrive without them (OBJ files).
#include "engine/mesh/mesh.h"

namespace texel {

// Smooth normals: each vertex gets the area-weighted sum of the normals of the triangles that
// use a vertex at the same position (so splits for UV seams do not crease the shading).
void computeSmoothNormals(Mesh& mesh);

// Per-vertex tangents from the UVs: each triangle contributes its dP/du and dP/dv (weighted by
// its area in position space); the sum is orthogonalized against the normal and the sign w is
// chosen so that w * cross(n, t) agrees with the summed dP/dv. Vertices with no usable UV
// gradient get an arbitrary tangent orthogonal to the normal. Sets hasTangents = hasUVs.
void computeTangents(Mesh& mesh);

// Any unit vector orthogonal to the unit vector n (used where no tangent is defined).
glm::vec3 anyOrthogonal(const glm::vec3& n);

} // namespace texel
