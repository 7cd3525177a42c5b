#include "tools/texel-view/shadow_layers.h"

#include "passes/shadow/shadow_pass.h"

#include <cstdio>

namespace texel {

uint32_t shadowLayerCount(const Scene& scene) {
    uint32_t layers = 0;
    for (const Light& light : scene.lights)
        if (light.shadow) layers += light.type == Light::Type::Point ? 6 : 1;
    return layers;
}

std::string shadowLayerText(const GpuScene& scene, uint32_t layer) {
    const ShadowPlan plan = planShadows(scene.scene(), scene.worldBounds());
    for (const ShadowPlan::Caster& c : plan.casters)
        if (layer >= c.firstLayer && layer < c.firstLayer + c.faces.size()) {
            const glm::mat4& m = c.faces[layer - c.firstLayer];
            std::string text = ": light " + std::to_string(c.light) + ", world to clip [";
            for (int col = 0; col < 4; ++col)
                for (int row = 0; row < 4; ++row) {
                    char number[32];
                    std::snprintf(number, sizeof number, "%s%.9g", col + row ? " " : "",
                                  m[col][row]);
                    text += number;
                }
            return text + "]";
        }
    return {};
}

} // namespace texel
