#pragma once
// Which exact surface a fragment shader differentiates (shaders/common/parametric_surfaces.glsl,
// TEXEL_SURFACE_*): a built-in shape's analytic Pu, Pv, or the mesh's own tangent frame.
#include "engine/scene/scene.h"

namespace texel {

enum class ParametricSurface : int {
    MeshFrame = 0, // TEXEL_SURFACE_MESH: OBJ files, the cube
    Plane = 1,
    Sphere = 2,
    Torus = 3,
    Teapot = 4,   // its Bezier patches (bump only)
    Cylinder = 5, // side and caps (bump only)
};

// The mesh's surface among those a shader implements: `withPatches` for shaders that also
// evaluate the teapot's patches and the cylinder (bump); others draw those by their frame.
inline ParametricSurface parametricSurfaceOf(const MeshInstance& mesh, bool withPatches) {
    if (!mesh.file.empty()) return ParametricSurface::MeshFrame;
    if (mesh.shape == "plane") return ParametricSurface::Plane;
    if (mesh.shape == "sphere") return ParametricSurface::Sphere;
    if (mesh.shape == "torus") return ParametricSurface::Torus;
    if (withPatches && mesh.shape == "teapot") return ParametricSurface::Teapot;
    if (withPatches && mesh.shape == "cylinder") return ParametricSurface::Cylinder;
    return ParametricSurface::MeshFrame;
}

} // namespace texel
