#pragma once
// Parametric shapes with exact normals, analytic tangents and UVs equal to the surface
// parameters (u, v) in [0,1].
//
// Shared orientation: seen from outside, u grows to the right and v grows downwards, so an
// image (row 0 = v 0, Vulkan convention) appears upright and unmirrored on every face. Hence
//   outward normal N = normalize(dP/dv x dP/du) and the tangent sign w = -1 everywhere
//   (bitangent w * cross(N, T) = dP/dv, "down" on the texture).
// Angles below: phi = 2*pi*(u - 1/2) so that u = 1/2 faces +Z (towards a default camera).
// Grids have (segU + 1) x (segV + 1) vertices: the seam column u = 1 duplicates u = 0 with a
// different UV so no triangle interpolates across the wrap.
#include "engine/mesh/mesh.h"

#include <string>

namespace texel {

// Square in the XZ plane, facing +Y, centred at the origin, segments x segments quads.
//   P(u,v) = size * (u - 1/2, 0, v - 1/2)    N = +Y    T = +X    (v runs towards +Z)
Mesh makePlane(float size = 2.0f, uint32_t segments = 1);

// Axis-aligned cube centred at the origin, 24 vertices: each face is its own [0,1]^2 UV square,
// oriented as if seen from outside with +Y up on the side faces; on the top face u runs along
// +X and v along +Z (like makePlane); on the bottom face u along +X and v along -Z.
Mesh makeCube(float size = 2.0f);

// UV sphere. theta = pi * v (v = 0 north pole +Y, v = 1 south pole).
//   P(u,v) = radius * (sin(theta) sin(phi), cos(theta), sin(theta) cos(phi))
//   N = P / radius    T = (cos(phi), 0, -sin(phi)) (the direction of dP/du, also at the poles)
// Pole rows keep segmentsU + 1 vertices (one UV each); their degenerate triangles are dropped.
Mesh makeSphere(float radius = 1.0f, uint32_t segmentsU = 64, uint32_t segmentsV = 32);

// Cylinder around the Y axis, centred at the origin. Side:
//   P(u,v) = (radius sin(phi), height (1/2 - v), radius cos(phi))
//   N = (sin(phi), 0, cos(phi))    T = (cos(phi), 0, -sin(phi))
// Caps (optional, separate vertices, hard edge) are mapped planarly onto the disc's bounding
// square: top (+Y) u = 1/2 + x / 2r, v = 1/2 + z / 2r, T = +X (like makePlane);
// bottom (-Y) u = 1/2 + x / 2r, v = 1/2 - z / 2r, T = +X (like the cube's bottom face).
Mesh makeCylinder(float radius = 1.0f, float height = 2.0f, uint32_t segments = 64,
                  bool caps = true);

// Torus around the Y axis; majorRadius R to the tube centre, minorRadius r of the tube (r < R).
// theta = 2*pi*v (v = 0 at the outer equator, moving down the outside first).
//   P(u,v) = ((R + r cos(theta)) sin(phi), -r sin(theta), (R + r cos(theta)) cos(phi))
//   N = (cos(theta) sin(phi), -sin(theta), cos(theta) cos(phi))    T = (cos(phi), 0, -sin(phi))
Mesh makeTorus(float majorRadius = 0.7f, float minorRadius = 0.3f, uint32_t segmentsU = 64,
               uint32_t segmentsV = 32);

// "plane", "cube", "sphere", "cylinder" or "torus" with the defaults above (all fit in
// [-1,1]^3). Other names are an InputError listing the valid ones.
Mesh makeShape(const std::string& name);

} // namespace texel
