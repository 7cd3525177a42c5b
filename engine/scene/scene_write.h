#pragma once
// A validated Scene written back as the TOML tree convertScene reads, so a live change
// (FrameRenderer::apply) goes through exactly the --set syntax and the loader's checks:
// convertScene(applyOverrides(sceneToToml(s), changes)) is the scene a fresh load with those
// --set options would give. Defaults that checkTechniques filled in are left out (a mesh's
// technique taken from the scene's, technique parameters the file did not give), so a changed
// technique re-checks only what the user wrote.
#include "engine/scene/scene.h"

#include <toml++/toml.h>

namespace texel {

toml::table sceneToToml(const Scene& scene);

// One material's table as sceneToToml writes it; `complete` also writes what checkTechniques
// filled in (the technique and every declared parameter), for comparing two checked materials
// key by key.
toml::table materialToToml(const Material& material, bool complete = false);

// The scene `scene` becomes with `overrides` ("KEY=VALUE", --set's syntax, applied in order),
// through the loader's own checks: InputError naming the override otherwise. The result is not
// yet checkTechniques'd (passes/ does that). Relative paths resolve against scene.baseDir; the
// result keeps scene.file (the file it came from).
Scene changedScene(const Scene& scene, const std::vector<std::string>& overrides);

} // namespace texel
