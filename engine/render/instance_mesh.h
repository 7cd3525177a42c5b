#pragma once
// The CPU mesh a scene's mesh instance draws, from whichever source it names: a glTF primitive
// of its loaded model, an OBJ file, the teapot (Newell's patches, each with its own (u, v):
// engine/mesh/teapot.h) or another built-in shape. GpuScene uploads it; a technique that needs
// the geometry itself (the mirror's plane) builds it again from the same place.
#include "engine/mesh/mesh.h"
#include "engine/scene/scene.h"

namespace texel {

Mesh instanceMesh(const MeshInstance& instance);

} // namespace texel
