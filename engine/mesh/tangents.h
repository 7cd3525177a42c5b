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

// MikkTSpace tangents (M. Mikkelsen, "Simulation of Wrinkled Surfaces Revisited", 2008, and the
// documented behaviour of its reference implementation with default settings), what glTF 2.0
// asks for when a primitive has no TANGENT (spec 3.7.2.1). Written here from that description:
//  1. Vertices with bit-identical position, normal and uv are one vertex (welded).
//  2. Each triangle's face tangent is normalize(dP/du), its bitangent normalize(dP/dv), from
//     its positions and uvs; the triangle is orientation preserving when its signed uv area
//     is > 0. A triangle with no uv area (or a zero dP/du or dP/dv) groups with any.
//     A triangle with two equal positions is degenerate and takes no part in grouping.
//  3. At each welded vertex the triangles around it form groups: those reached from one
//     another across shared edges (consistently wound: edge a->b meets b->a) with the same
//     orientation; a group-with-any triangle takes the orientation of the first group that
//     reaches it. Groups start only at triangles with a uv gradient.
//  4. A group's tangent is normalize(sum over its triangles of angle * T_f'), T_f' the face
//     tangent projected into the vertex normal's plane and normalized, angle the triangle's
//     angle at the vertex between its two edges projected the same way. w = +1 for an
//     orientation-preserving group, else -1, and bitangent = w * cross(N, T).
//  5. A corner in no group (degenerate triangles, groups-with-any no group reached) takes the
//     tangent of another corner of the same welded vertex, else anyOrthogonal(N), w = +1.
// Convention: the uv is used as the mesh holds it (texel's and glTF's: v = 0 at the image's top
// row), so the bitangent points along +v, texel's Vertex convention. Tools that run MikkTSpace
// on v-up texture coordinates (1 - v, Blender's) get the same T and the opposite w.
// A vertex whose corners fall in different groups is split (one copy per group), so the vertex
// count may grow; the index order of the triangles is kept. Sets hasTangents = hasUVs.
void computeMikkTSpaceTangents(Mesh& mesh);

// Any unit vector orthogonal to the unit vector n (used where no tangent is defined).
glm::vec3 anyOrthogonal(const glm::vec3& n);

} // namespace texel
