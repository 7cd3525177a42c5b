#pragma once
// A technique turns a GpuScene into linear HDR radiance; the frame renderer then resolves it
// for display. Techniques are selected by name (`--technique NAME`, `technique = "NAME"`),
// and this registry is the single list of them.
#include "engine/graph/render_graph.h"
#include "engine/render/gpu_scene.h"
#include "engine/resources/sampler_cache.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace texel {

class Technique {
  public:
    virtual ~Technique() = default;
    // Adds the technique's passes; returns the HDR radiance image of size `extent`.
    virtual ImageHandle record(RenderGraph& graph, const GpuScene& scene, BufferHandle frame,
                               VkExtent2D extent) const = 0;
};

struct TechniqueInfo {
    std::string name;
    std::string description;
    std::function<std::unique_ptr<Technique>(Context&, SamplerCache&)> create;
};

const std::vector<TechniqueInfo>& techniques();
// InputError naming the technique and listing the known ones.
const TechniqueInfo& findTechnique(const std::string& name);

} // namespace texel
