#include "engine/render/instance_mesh.h"

#include "engine/mesh/gltf_loader.h"
#include "engine/mesh/obj_loader.h"
#include "engine/mesh/shapes.h"
#include "engine/mesh/teapot.h"

namespace texel {

Mesh instanceMesh(const MeshInstance& instance) {
    if (instance.model)
        return instance.model->meshes.at(
            size_t(instance.model->draws.at(size_t(instance.modelDraw)).mesh));
    if (!instance.file.empty()) return loadObj(instance.file);
    if (instance.shape == "teapot") return makeTeapot(kTeapotSegments, true);
    return makeShape(instance.shape);
}

} // namespace texel
