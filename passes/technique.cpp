#include "passes/technique.h"

#include "engine/core/error.h"
#include "engine/scene/solid_texture.h"
#include "engine/scene/toml_reader.h"
#include "passes/bump/bump_technique.h"
#include "passes/displacement/displacement_technique.h"
#include "passes/envmap/embm_technique.h"
#include "passes/envmap/envmap_technique.h"
#include "passes/facets/facets_technique.h"
#include "passes/forward/forward_pass.h"
#include "passes/fur/fur_technique.h"
#include "passes/mirror/mirror_technique.h"
#include "passes/normal/normal_technique.h"
#include "passes/parallax/parallax_technique.h"
#include "passes/pattern/pattern_technique.h"

#include <algorithm>
#include <cmath>

namespace texel {
namespace {

template <class T> std::unique_ptr<Technique> make(Context& ctx, SamplerCache& samplers) {
    return std::make_unique<T>(ctx, samplers);
}

// The parallax family: one technique class, one registry entry per method.
TechniqueInfo parallaxInfo(const char* name, const char* description, ParallaxMethod method) {
    return {name, description, parallaxParams(method),
            [method](Context& ctx, SamplerCache& samplers) -> std::unique_ptr<Technique> {
                return std::make_unique<ParallaxTechnique>(ctx, samplers, method);
            },
            checkParallaxMesh};
}

// The displacement technique's work budget (README, "Input limits"): the triangles its
// tessellation can generate per frame for one mesh, from the scene alone. A uniform level is
// exact: patches^2 x 2 x level^2; adaptive levels are bounded by the largest level and by the
// frame, a surface covering it with edges of tess_edge_pixels (2 W H / edge^2 triangles).
void checkTessellationBudget(const Scene& scene, size_t i) {
    const TechniqueParams& p = scene.meshes[i].material.params;
    if (p.choice("displacement_path") != "tessellation") return;
    const double patches = p.integer("tess_patches"), maxLevel = p.integer("tess_max_level");
    const double uniform = std::min(std::ceil(p.number("tess_uniform_level")), maxLevel);
    const std::string prefix = "'mesh." + std::to_string(i) + ".material.";
    double triangles = patches * patches * 2 * maxLevel * maxLevel;
    std::string key = prefix + "tess_patches' with tess_max_level " + formatNumber(maxLevel);
    if (uniform > 0) {
        triangles = patches * patches * 2 * uniform * uniform;
        key = prefix + "tess_uniform_level' " + formatNumber(uniform) + " on " +
              formatNumber(patches) + "x" + formatNumber(patches) + " patches";
    } else if (p.number("tess_error_pixels") == 0) {
        const double edge = p.number("tess_edge_pixels");
        const double screen = 2.0 * scene.output.width * scene.output.height / (edge * edge);
        if (screen < triangles) {
            triangles = screen;
            key = prefix + "tess_edge_pixels' " + formatNumber(edge) + " at " +
                  std::to_string(scene.output.width) + "x" + std::to_string(scene.output.height);
        }
    }
    if (triangles > double(kMaxTessellatedTriangles))
        throw InputError(key + " can generate " + std::to_string(uint64_t(triangles)) +
                         " triangles per frame, over texel's budget of " +
                         std::to_string(kMaxTessellatedTriangles) +
                         " for one mesh (README, \"Input limits\")");
}

// The parallax family's work budget (README, "Input limits"): the height-field samples its
// fragments may take per frame for one mesh, from the scene alone. Each pixel of the frame the
// mesh may cover marches at most the method's search (1 lookup for parallax, parallax_steps
// (+ pom_refine), relief's steps + relief_refine halvings, or relief_quadtree_steps nodes) plus
// parallax_shadow_steps toward each light; a mesh that casts its relief (parallax_depth or a
// silhouette) searches again in every shadowed light's layers, at shadow_map_size^2 each.
bool isParallaxFamily(const std::string& name) {
    return name == "parallax" || name == "parallax-limited" || name == "steep" || name == "pom" ||
           name == "relief";
}

void checkParallaxBudget(const Scene& scene, size_t i) {
    const TechniqueParams& p = scene.meshes[i].material.params;
    auto has = [&](const char* name) { return p.values().count(name) != 0; };
    const std::string prefix = "'mesh." + std::to_string(i) + ".material.";
    double search = 1;
    std::string key = prefix + "technique' " + scene.meshes[i].material.technique;
    if (has("relief_accel") && p.choice("relief_accel") == "quadtree") {
        search = p.integer("relief_quadtree_steps");
        key = prefix + "relief_quadtree_steps' " + formatNumber(search);
    } else if (has("parallax_steps")) {
        search = p.integer("parallax_steps") +
                 (has("relief_refine") ? p.integer("relief_refine") : 0) +
                 (has("pom_refine") ? p.integer("pom_refine") : 0);
        key = prefix + "parallax_steps' " + std::to_string(p.integer("parallax_steps"));
        if (has("relief_refine"))
            key += " with relief_refine " + std::to_string(p.integer("relief_refine"));
        if (has("pom_refine") && p.integer("pom_refine") > 0)
            key += " with pom_refine " + std::to_string(p.integer("pom_refine"));
    }
    double shadow = 0;
    if (has("parallax_shadow") && p.choice("parallax_shadow") != "none") {
        shadow = double(p.integer("parallax_shadow_steps")) * double(scene.lights.size());
        key += ", parallax_shadow_steps " + std::to_string(p.integer("parallax_shadow_steps")) +
               " x " + std::to_string(scene.lights.size()) + " lights";
    }
    const double pixels = double(scene.output.width) * scene.output.height;
    double work = pixels * (search + shadow);
    const bool casts = (has("parallax_depth") && p.flag("parallax_depth")) ||
                       (has("parallax_silhouette") && p.choice("parallax_silhouette") != "none");
    if (casts)
        for (const Light& l : scene.lights)
            if (l.shadow)
                work += search * (l.type == Light::Type::Point ? 6.0 : 1.0) *
                        double(l.shadowMapSize) * l.shadowMapSize;
    if (work > double(kMaxParallaxSamples))
        throw InputError(
            key + " at " + std::to_string(scene.output.width) + "x" +
            std::to_string(scene.output.height) + (casts ? " and in the shadow maps" : "") +
            " can take " + std::to_string(uint64_t(work)) +
            " height-field samples per frame, over texel's budget of " +
            std::to_string(kMaxParallaxSamples) + " for one mesh (README, \"Input limits\")");
}

std::vector<TechniqueInfo>& registry() {
    static std::vector<TechniqueInfo> list = {
        {"forward",
         "base texture (image or function; uv, planar, cylindrical, spherical, cube or triplanar "
         "mapping; nearest, bilinear, trilinear, anisotropic, sat or reference filter), "
         "Blinn-Phong lighting with shadows; alpha (opaque, mask, blend), one- or two-sided, "
         "an occlusion map on the ambient term and emission (glTF's material data)",
         forwardParams(), make<ForwardPass>, checkForwardMesh},
        {"facets",
         "the material colour, flat-shaded by each triangle's own normal (Blinn-Phong with "
         "shadows), or that normal as a colour; no texture",
         facetsParams(), make<FacetsTechnique>},
        {"bump",
         "Blinn bump mapping: the base texture at the mesh uv, lit (with shadows) by the "
         "lecture's perturbed normal N~ = Pu x Pv + Fu (N x Pv) + Fv (Pu x N) of a built-in "
         "height field",
         bumpParams(), make<BumpTechnique>, checkBumpMesh},
        {"pattern",
         "texture mapping of a decal pattern (solid, dome, box or an image) tiled over the mesh "
         "uv, "
         "Blinn-Phong lit with shadows: the detail-methods scene's texture-mapped surface",
         patternParams(), make<PatternTechnique>},
        {"normal",
         "tangent-space normal mapping: the base texture at the mesh uv, lit (with shadows) by a "
         "normal map's normal in the surface's T, B, N frame (OpenGL or DirectX green), the map "
         "an image file or derived from a height field by a compute pass",
         normalParams(), make<NormalTechnique>, checkNormalMesh},
        {"displacement",
         "the built-in plane, sphere or torus moved along its normal by a built-in height field "
         "(P~ = P + F N), by tessellation with screen-space edge levels or a dense vertex grid; "
         "lit with the displaced surface's normal, casting displaced shadows",
         displacementParams(), make<DisplacementTechnique>, checkDisplacementMesh},
        parallaxInfo("parallax",
                     "parallax mapping (Kaneko 2001): the base texture and bump's normal at the "
                     "uv offset by one height lookup along the view, F(s0) V.xy / V.z",
                     ParallaxMethod::Parallax),
        parallaxInfo("parallax-limited",
                     "parallax mapping with offset limiting (Welsh 2004): the offset F(s0) V.xy, "
                     "bounded at grazing angles",
                     ParallaxMethod::Limited),
        parallaxInfo("steep",
                     "steep parallax mapping (McGuire 2005): a linear march through height "
                     "layers, shaded at the first sample under the field",
                     ParallaxMethod::Steep),
        parallaxInfo("pom",
                     "parallax occlusion mapping (Tatarchuk 2006): a linear search with more "
                     "layers at grazing angles, then the secant between the last two samples; "
                     "fades to normal mapping with distance",
                     ParallaxMethod::Pom),
        parallaxInfo("relief",
                     "relief mapping (Policarpo 2005): a linear search then a binary search of "
                     "the view ray against the height field",
                     ParallaxMethod::Relief),
        {"envmap",
         "environment mapping (Blinn and Newell): the view ray reflected at the surface looks up "
         "the scene's [environment] (cube, lat-long or sphere map), Fresnel-weighted over the "
         "lit base colour",
         envmapParams(), make<EnvmapTechnique>},
        {"embm",
         "environment map + bump map: the view ray reflected off bump's perturbed normal N~ "
         "(the lecture's formula, bump's height keys) looks up the scene's [environment] as "
         "envmap does (cube, lat-long or sphere map, Fresnel, roughness, env_mix)",
         embmParams(), make<EmbmTechnique>, checkBumpMesh},
        {"mirror",
         "a planar mirror by the virtual viewpoint: the whole frame recorded again for the camera "
         "reflected about the mirror's plane (oblique near plane at the mirror), read at the "
         "mirror's own pixels; on any planar mesh (the plane found from its vertices)",
         mirrorParams(), make<MirrorTechnique>},
        {"fur",
         "fur by shells (Lengyel et al. 2001): the base surface and `shells` instanced shells "
         "offset along the normal and bent by gravity, each showing a hashed strand density "
         "over (u, v, height), alpha-blended inside out, Kajiya-Kay lit with root occlusion and "
         "self-shadowing, fins at the silhouette, fewer shells with distance; casts its "
         "alpha-tested shells into the shadow maps",
         furParams(), make<FurTechnique>, checkFurMesh},
    };
    return list;
}

} // namespace

const std::vector<TechniqueInfo>& techniques() {
    return registry();
}

void registerTechnique(TechniqueInfo info) {
    for (const TechniqueInfo& t : registry())
        if (t.name == info.name) throw Error("technique '" + info.name + "' is registered twice");
    registry().push_back(std::move(info));
}

const TechniqueInfo& findTechnique(const std::string& name) {
    std::string known;
    for (const TechniqueInfo& t : techniques()) {
        if (t.name == name) return t;
        known += (known.empty() ? "" : ", ") + t.name;
    }
    throw InputError("unknown technique '" + name + "' (known: " + known + ")");
}

void checkTechniques(Scene& scene) {
    if (scene.technique.empty()) throw InputError("'technique' must not be empty");
    // Checked whether or not a mesh uses it: a key that is never checked would hide a mistake.
    try {
        findTechnique(scene.technique);
    } catch (const InputError& e) {
        throw InputError(std::string("'technique': ") + e.what());
    }
    for (size_t i = 0; i < scene.meshes.size(); ++i) {
        Material& m = scene.meshes[i].material;
        const std::string prefix = "mesh." + std::to_string(i) + ".material";
        // A technique checkTechniques filled in earlier follows the scene's (a re-check after a
        // live change of `technique`).
        const bool own = !m.technique.empty() && !m.techniqueFromScene;
        if (!own) m.technique = scene.technique;
        m.techniqueFromScene = !own;
        const TechniqueInfo* info = nullptr;
        try {
            info = &findTechnique(m.technique);
        } catch (const InputError& e) {
            throw InputError("'" + (own ? prefix + ".technique" : std::string("technique")) +
                             "': " + e.what());
        }
        // A solid texture's parameters are every technique's (engine/scene/solid_texture.h).
        std::vector<ParamDecl> decls = info->params;
        for (ParamDecl& d : solidParamsFor(m, prefix))
            decls.push_back(std::move(d));
        m.params.check(decls, info->name, prefix, scene.baseDir);
        checkSolidParams(m, prefix);
        if (info->name == "displacement") checkTessellationBudget(scene, i);
        if (isParallaxFamily(info->name)) checkParallaxBudget(scene, i);
        if (info->checkMesh) {
            try {
                info->checkMesh(scene.meshes[i]);
            } catch (const InputError& e) {
                throw InputError("'mesh." + std::to_string(i) + "': " + e.what());
            }
        }
    }
}

} // namespace texel
