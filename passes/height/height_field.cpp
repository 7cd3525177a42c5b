#include "passes/height/height_field.h"

#include "engine/core/error.h"

namespace texel {
namespace {

// Index = TEXEL_HEIGHT_* - 1 (TEXEL_HEIGHT_IMAGE is 0).
const std::vector<std::string> kHeightFunctions = {"sine", "dome", "box"};

ParamDecl number(const char* name, double min, double max, double value, const char* doc) {
    ParamDecl d;
    d.name = name;
    d.type = ParamType::Float;
    d.min = min;
    d.max = max;
    d.defaultValue = value;
    d.doc = doc;
    return d;
}

} // namespace

std::vector<ParamDecl> heightFieldParams() {
    ParamDecl height;
    height.name = "height";
    height.type = ParamType::Image;
    height.mapKind = MapKind::Height;
    height.choices = kHeightFunctions;
    height.defaultValue = std::string("sine");
    height.doc = "the height field h in [0, 1] over each tile of uv_scale * uv: sine (egg-crate "
                 "bumps and dips), dome (a round bump per tile), box (a raised square with "
                 "smoothstep edges), all with exact derivatives; or a gray image (black 0, "
                 "white 1), differentiated by central differences";
    return {height,
            number("height_scale", 0.0, 10.0, 0.02,
                   "object units from h = 0 to h = 1, along the outward normal"),
            number("height_bias", -1.0, 1.0, 0.0,
                   "added to h before scaling, F = height_scale * (h + height_bias); moves the "
                   "surface, not its slope, so a bump-mapped image does not change")};
}

int heightFieldKind(const Material& material) {
    if (material.params.isImage("height")) return 0;
    const std::string& name = material.params.choice("height");
    for (size_t i = 0; i < kHeightFunctions.size(); ++i)
        if (kHeightFunctions[i] == name) return int(i) + 1;
    throw Error("height '" + name + "' was not checked against its declaration");
}

std::string heightFieldName(const Material& material) {
    if (material.params.isImage("height"))
        return std::filesystem::path(material.params.choice("height")).filename().string();
    return material.params.choice("height");
}

} // namespace texel
