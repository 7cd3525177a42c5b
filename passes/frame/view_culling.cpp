#include "passes/frame/view_culling.h"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace texel {
namespace {

// How far draw d's technique may move its surface off the mesh, object units: displacement's
// height_scale (h + bias, h in [0, 1]) and fur's shells (fur_length). Parallax-family
// techniques draw inside the surface.
float surfaceMargin(const GpuDraw& d) {
    const TechniqueParams& p = d.instance->material.params;
    float margin = 0.0f;
    if (p.values().count("height_scale"))
        margin +=
            float(p.number("height_scale")) *
            (1.0f +
             (p.values().count("height_bias") ? std::abs(float(p.number("height_bias"))) : 0.0f));
    if (p.values().count("fur_length")) margin += float(p.number("fur_length"));
    return margin;
}

} // namespace

bool outsideView(const GpuDraw& d, const ViewCamera& camera) {
    const float m = surfaceMargin(d);
    const glm::vec3 lo = d.mesh->bounds.min - m, hi = d.mesh->bounds.max + m;
    const glm::mat4 toClip = camera.viewProj() * d.constants.model;
    int outside[6] = {0, 0, 0, 0, 0, 0};
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec4 c =
            toClip * glm::vec4((corner & 1) ? hi.x : lo.x, (corner & 2) ? hi.y : lo.y,
                               (corner & 4) ? hi.z : lo.z, 1.0f);
        outside[0] += c.x < -c.w;
        outside[1] += c.x > c.w;
        outside[2] += c.y < -c.w;
        outside[3] += c.y > c.w;
        outside[4] += c.z < 0.0f;
        outside[5] += c.z > c.w;
    }
    return std::find(std::begin(outside), std::end(outside), 8) != std::end(outside);
}

void hideDrawsOutsideView(ViewDesc& view, const GpuScene& scene) {
    const size_t hiddenBefore = view.hidden.size();
    for (uint32_t j = 0; j < scene.draws().size(); ++j) {
        const auto end = view.hidden.begin() + std::ptrdiff_t(hiddenBefore);
        if (std::find(view.hidden.begin(), end, j) == end &&
            outsideView(scene.draws()[j], view.camera))
            view.hidden.push_back(j);
    }
}

} // namespace texel
