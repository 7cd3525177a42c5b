#pragma once
// --list of texel-render and texel-view: every technique with its declared parameters, the solid
// textures' parameters, then the built-in scenes.
#include "engine/scene/builtin_scenes.h"
#include "engine/scene/solid_texture.h"
#include "passes/technique.h"

#include <cstdio>

namespace texel {

inline void printList() {
    std::printf("techniques:\n");
    for (const TechniqueInfo& t : techniques()) {
        std::printf("  %-16s %s\n", t.name.c_str(), t.description.c_str());
        for (const ParamDecl& p : t.params)
            std::printf("    material.%s: %s. %s\n", p.name.c_str(), describeParam(p).c_str(),
                        p.doc.c_str());
    }
    // Every technique's, for a solid texture (engine/scene/solid_texture.h).
    std::printf("solid textures (material.texture = noise, fbm, turbulence, wood, marble), "
                "for every technique:\n");
    for (const ParamDecl& p : solidTextureParams())
        std::printf("    material.%s: %s. %s\n", p.name.c_str(), describeParam(p).c_str(),
                    p.doc.c_str());
    std::printf("built-in scenes (use the name where a scene file would go):\n");
    for (const std::string& s : builtinSceneNames())
        std::printf("  %s\n", s.c_str());
}

} // namespace texel
