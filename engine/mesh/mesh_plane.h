#pragma once
// The plane a mesh lies in, found from its own triangles (for the techniques that need a planar
// mesh: the mirror), and how far its vertices stray from it, so that a caller can accept a
// planar OBJ or glTF primitive and refuse a bent one with the figure.
#include "engine/mesh/mesh.h"

#include <glm/glm.hpp>

namespace texel {

struct MeshPlane {
    // Object space. `normal` is unit length, or zero when the mesh has no triangle with an area
    // (no plane to speak of). `point` lies on the plane, halfway between the vertices farthest
    // from it on either side, so `deviation` is the largest distance of a vertex from it.
    glm::vec3 point{0.0f};
    glm::vec3 normal{0.0f};
    float deviation = 0.0f;
    bool valid() const { return normal != glm::vec3(0.0f); }
};

// The normal is the triangles' area vectors summed (Newell's method), each turned to agree with
// the largest triangle's so that a mesh drawn from both sides does not cancel out; exact for a
// planar mesh, the mean orientation of a bent one (whose deviation then says it is bent).
MeshPlane fitPlane(const Mesh& mesh);

// The same plane after `model` (an affine object-to-world transform): its world point and unit
// normal (by the cofactor, the inverse transpose up to a positive factor), and the vertices'
// largest distance from it in world units (distances along the normal scale by
// |det M| / |cofactor(M) n|, exactly). Invalid when `plane` is, or `model` is singular.
MeshPlane transformPlane(const MeshPlane& plane, const glm::mat4& model);

} // namespace texel
