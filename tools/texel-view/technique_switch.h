#pragma once
// Switching a mesh's technique in the viewer. A --set of `technique` alone is refused when the
// scene gave the mesh parameters of its old technique (bump's `height` is not a facets key),
// so the viewer switches with a whole scene instead (FrameRenderer::applyScene): the parameters
// the new technique also declares are kept (the height techniques share height, height_scale,
// height_bias), the others dropped; if the new technique still refuses the kept ones (a mode
// they are not read in), it gets its defaults.
#include "passes/frame/frame_renderer.h"

#include <optional>
#include <string>

namespace texel {

// `mesh` empty: every mesh. InputError when the technique refuses the mesh itself (its
// checkMesh, e.g. the parallax family and a mapping other than uv); the renderer is then as it was.
ChangeResult switchTechnique(FrameRenderer& renderer, std::optional<uint32_t> mesh,
                             const std::string& technique);

} // namespace texel
