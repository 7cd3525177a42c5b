#pragma once
// The forward technique's own material parameters: what glTF's material data maps to
// (docs/scene.md, "glTF models"), usable by any scene. alpha_mode (opaque / mask with
// alpha_cutoff / blend, and opacity), double_sided (back faces culled or lit as seen),
// occlusion_map (its red channel darkens the ambient term, scaled by occlusion_strength) and
// emissive (times emissive_map) added to the lit colour. Every choice that changes the shader's
// code is a pipeline variant (ForwardPass::Variant): mask's discard, blend's pipeline state, the
// cull mode, whether a map is read; numbers ride in the push constants.
#include "engine/scene/scene.h"
#include "engine/scene/technique_params.h"

#include <glm/glm.hpp>

#include <compare>
#include <vector>

namespace texel {

std::vector<ParamDecl> forwardParams();
// Refuses an emissive list of 2 numbers (1: grey, 3: rgb).
void checkForwardMesh(const MeshInstance& mesh);

// The material's forward parameters, resolved once (prepare) after checkTechniques.
struct ForwardMaterial {
    enum class Alpha { Opaque = 0, Mask = 1, Blend = 2 };
    // The pipeline's choices.
    struct Key {
        Alpha alpha = Alpha::Opaque;
        float cutoff = 0.5f; // mask only (else 0.5, so equal keys share a pipeline)
        bool doubleSided = true;
        bool occlusionMap = false, emissiveMap = false;
        // mesh.frag's GREY_EMISSION: a grey material (MaterialKey::grey) whose emissive is grey
        // and has no map, read as .rrr (the same numbers; the channels stay one computation).
        bool greyEmission = false;
        auto operator<=>(const Key&) const = default;
    };
    Key key;
    float opacity = 1;
    glm::vec3 emissive{0.0f};
    float occlusionStrength = 1;

    static ForwardMaterial of(const Material& material);
};

// Whether a material drawn by forward is drawn in the frame's blended stage.
bool forwardBlended(const Material& material);

} // namespace texel
