#include "passes/technique.h"

#include "engine/core/error.h"
#include "passes/forward/forward_pass.h"

namespace texel {
namespace {

class ForwardTechnique : public Technique {
  public:
    ForwardTechnique(Context& ctx, SamplerCache& samplers) : pass_(ctx, samplers) {}
    ImageHandle record(RenderGraph& graph, const GpuScene& scene, BufferHandle frame,
                       VkExtent2D extent) const override {
        return pass_.record(graph, scene, frame, extent);
    }

  private:
    ForwardPass pass_;
};

template <class T> std::unique_ptr<Technique> make(Context& ctx, SamplerCache& samplers) {
    return std::make_unique<T>(ctx, samplers);
}

} // namespace

const std::vector<TechniqueInfo>& techniques() {
    static const std::vector<TechniqueInfo> list = {
        {"forward",
         "base texture (image or function; uv, planar, cylindrical, spherical, cube or triplanar "
         "mapping; nearest, bilinear, trilinear, anisotropic, sat or reference filter), "
         "Blinn-Phong lighting",
         make<ForwardTechnique>},
    };
    return list;
}

const TechniqueInfo& findTechnique(const std::string& name) {
    std::string known;
    for (const TechniqueInfo& t : techniques()) {
        if (t.name == name) return t;
        known += (known.empty() ? "" : ", ") + t.name;
    }
    throw InputError("unknown technique '" + name + "' (known: " + known + ")");
}

} // namespace texel
