#pragma once
// What a live change (FrameRenderer::apply) touches, found once by comparing the checked scene
// before and after it, so each part of the renderer does only its share: camera, lights and
// output are values; a mesh's draw constants and mapping uniforms are rewritten; a material key
// that is a specialization constant gets its pipeline created; an image is uploaded (and what
// derives from it re-derived); a changed technique moves that mesh to another instance.
#include "engine/scene/scene.h"

#include <cstdint>
#include <string>
#include <vector>

namespace texel {

// The cost classes of one change, cheapest first (docs/architecture.md, "Live changes").
enum class ChangeKind {
    None,
    Value,     // camera, lights, output, draw constants, mapping uniforms, technique values
    Pipeline,  // a specialization constant or variant: pipelines created during the change
    Image,     // a file uploaded / an image derived again, in one upload graph
    Technique, // a mesh moved to another technique (created and prepared if new)
};
const char* changeKindName(ChangeKind kind);

struct SceneChangePlan {
    bool camera = false;
    bool lights = false;  // any light value (the frame uniforms)
    bool shadows = false; // a light's type, direction, position, shadow settings or count: the
                          // shadow plan is made again (colour and intensity leave it)
    bool output = false; // exposure, background, size
    // Meshes whose instance changed (transform or material), ascending: GpuScene::updateMeshes
    // and, for their material, the technique's prepare().
    std::vector<uint32_t> meshes;
    std::vector<uint32_t> techniqueMoves; // of those, whose technique changed
    bool transforms = false;              // a mesh moved: world bounds, shadow fit, decals
    // The costliest class in the batch, by the declarations; FrameRenderer::apply raises it to
    // what the change cost (pipelines created, images derived).
    ChangeKind kind = ChangeKind::None;
    std::vector<std::string> keys;        // what changed, dotted ("mesh.0.material.color")
};

// `before` and `after` are checked scenes (checkTechniques). InputError for what cannot change
// while rendering (a mesh's shape or file, the number of meshes, decals): that needs a new
// FrameRenderer, i.e. a restart with --set.
SceneChangePlan planSceneChange(const Scene& before, const Scene& after);

} // namespace texel
