#pragma once
// The glTF part of the scene loader: a [[mesh]] whose file is a .gltf or .glb becomes one
// MeshInstance per primitive the model's scene draws, each with the entry's translate/rotate/
// scale over the node's transform and its own material: the file's, mapped to texel's
// (docs/scene.md, "glTF models"), under the scene's own [mesh.material] keys.
#include "engine/scene/scene.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace texel {

// The file's material `index` (-1: glTF's default material) as a texel Material for a mesh
// drawn by `technique`: what the technique can use of it (see docs/scene.md).
Material gltfMaterial(const GltfModel& model, int index, const std::string& technique);

// The instances of `entry` (a [[mesh]] of a glTF file, already read): one per draw of `model`.
// `overScene(start)` applies the entry's [mesh.material] keys over `start`; `sceneTechnique` is
// the scene's `technique`, used where the entry's material names none.
std::vector<MeshInstance> expandGltfMesh(const MeshInstance& entry,
                                         std::shared_ptr<const GltfModel> model,
                                         const std::string& sceneTechnique,
                                         const std::function<Material(const Material&)>& overScene);

// The camera `index` of `entry`'s model (a glTF [[mesh]]'s instance), placed by its node under
// the entry's translate/rotate/scale. InputError (no location) when the model has no such
// camera, no node of the drawn scene places it, or it is orthographic.
Camera gltfCamera(const MeshInstance& entry, int index);

} // namespace texel
