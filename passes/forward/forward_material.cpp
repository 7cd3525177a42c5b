#include "passes/forward/forward_material.h"

#include "engine/core/error.h"
#include "passes/material/surface_material.h"

namespace texel {
namespace {

const std::vector<std::string> kAlphaModes = {"opaque", "mask", "blend"};

} // namespace

std::vector<ParamDecl> forwardParams() {
    std::vector<ParamDecl> p;
    p.push_back(choiceParam(
        "alpha_mode", kAlphaModes,
        "opaque: alpha ignored; mask: a fragment whose alpha (opacity times the base image's "
        "alpha at the mesh uv) is below alpha_cutoff is discarded (a pipeline variant); blend: "
        "drawn after every opaque draw, back to front by its bounds' centre, over what is behind "
        "(alpha, 1 - alpha), depth tested but not written (glTF alphaMode)"));
    p.push_back(specialized(numberParam("alpha_cutoff", 0, 1, 0.5,
                                        "mask: fragments with alpha below this are discarded "
                                        "(glTF alphaCutoff; a specialization constant)"))
                    .readWhen("alpha_mode", {"mask"}));
    p.push_back(numberParam("opacity", 0, 1, 1,
                            "the alpha that multiplies the base image's (glTF baseColorFactor's "
                            "alpha)")
                    .readWhen("alpha_mode", {"mask", "blend"}));
    p.push_back(boolParam("double_sided", true,
                          "true: both faces drawn, a back face lit with its normal flipped; "
                          "false: back faces culled (a pipeline variant; glTF doubleSided)"));
    p.push_back(imageParam(
        "occlusion_map", MapKind::Normal, {"none"},
        "an ambient-occlusion image (its red channel, read as data at the mesh uv after "
        "uv_scale/uv_rotate, trilinear): the ambient term times 1 + occlusion_strength * "
        "(r - 1) (glTF occlusionTexture); none: no occlusion"));
    p.push_back(numberParam("occlusion_strength", 0, 1, 1,
                            "how much of occlusion_map's darkening applies (glTF "
                            "occlusionTexture.strength)")
                    .readWhenImageFile("occlusion_map"));
    p.push_back(numberListParam("emissive", 1, 3, 0, 1e4, NumberList{{0.0}, 1},
                                "light the surface gives off, added to the lit colour: one "
                                "number (grey) or three (rgb), times emissive_map (glTF "
                                "emissiveFactor)"));
    p.push_back(imageParam("emissive_map", MapKind::Pattern, {"none"},
                           "an sRGB colour image multiplying emissive at the mesh uv after "
                           "uv_scale/uv_rotate, trilinear (glTF emissiveTexture); none: "
                           "emissive alone"));
    return p;
}

void checkForwardMesh(const MeshInstance& mesh) {
    const NumberList& e = mesh.material.params.numbers("emissive");
    if (e.items() == 2)
        throw InputError("material.emissive must be one number (grey) or three (rgb), got two");
}

ForwardMaterial ForwardMaterial::of(const Material& m) {
    ForwardMaterial f;
    const TechniqueParams& p = m.params;
    f.key.alpha = Alpha(p.choiceIndex("alpha_mode", kAlphaModes));
    if (f.key.alpha == Alpha::Mask) f.key.cutoff = float(p.number("alpha_cutoff"));
    f.key.doubleSided = p.flag("double_sided");
    f.key.occlusionMap = p.isImage("occlusion_map");
    f.key.emissiveMap = p.isImage("emissive_map");
    f.opacity = float(p.number("opacity"));
    const NumberList& e = p.numbers("emissive");
    f.emissive = e.items() == 3 ? glm::vec3(e.values[0], e.values[1], e.values[2])
                                : glm::vec3(float(e.values.at(0)));
    f.occlusionStrength = float(p.number("occlusion_strength"));
    f.key.greyEmission = MaterialKey::of(m).grey && !f.key.emissiveMap &&
                         f.emissive.r == f.emissive.g && f.emissive.g == f.emissive.b;
    return f;
}

bool forwardBlended(const Material& m) {
    return m.params.choice("alpha_mode") == "blend";
}

} // namespace texel
