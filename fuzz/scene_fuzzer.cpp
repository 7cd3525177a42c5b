// libFuzzer target: the scene loader, from TOML text and a list of --set overrides, through
// the technique check texel-render runs before it makes a device.
// Input: the TOML text, then each override after a NUL byte ("camera.fov=30").
// Contract: InputError, or a Scene whose every field is within what docs/scene.md states.
#include "engine/scene/scene_loader.h"
#include "fuzz/fuzz_contract.h"
#include "passes/technique.h"

#include <glm/geometric.hpp>

#include <algorithm>

namespace texel::fuzz {
namespace {

bool oneOf(const std::string& v, const std::vector<std::string>& names) {
    return std::find(names.begin(), names.end(), v) != names.end();
}

template <int N> void requireFinite(const glm::vec<N, float>& v, const std::string& what) {
    for (int i = 0; i < N; ++i)
        fuzz::requireFinite(v[i], what + "[" + std::to_string(i) + "]");
}
using fuzz::requireFinite;

void checkMaterial(const Material& m, const std::string& at) {
    require(!m.technique.empty(), at + ".technique is empty after checkTechniques");
    require(isBuiltinTexture(m.texture) || std::filesystem::path(m.texture).is_absolute(),
            at + ".texture '" + m.texture + "' is neither built in nor an absolute path");
    requireFinite(m.color, at + ".color");
    require(m.color.x >= 0 && m.color.y >= 0 && m.color.z >= 0, at + ".color < 0");
    require(m.ambient >= 0 && m.ambient <= 1, at + ".ambient outside [0, 1]");
    requireFinite(m.specular, at + ".specular");
    require(m.specular >= 0, at + ".specular < 0");
    requireFinite(m.shininess, at + ".shininess");
    require(m.shininess > 0, at + ".shininess <= 0");
    requireFinite(m.uvScale, at + ".uv_scale");
    require(m.uvScale.x != 0 && m.uvScale.y != 0, at + ".uv_scale has a 0");
    requireFinite(m.uvRotate, at + ".uv_rotate");
    require(oneOf(m.filter, textureFilterNames()), at + ".filter '" + m.filter + "'");
    requireFinite(m.projectionAxis, at + ".projection_axis");
    require(glm::length(m.projectionAxis) > 0, at + ".projection_axis is zero");
    requireFinite(m.projectionCenter, at + ".projection_center");
    requireFinite(m.projectionScale, at + ".projection_scale");
    require(m.projectionScale > 0, at + ".projection_scale <= 0");
    requireFinite(m.triplanarSharpness, at + ".triplanar_sharpness");
    require(m.triplanarSharpness > 0, at + ".triplanar_sharpness <= 0");
    for (const auto& [name, value] : m.params.values())
        if (const double* d = std::get_if<double>(&value)) requireFinite(*d, at + "." + name);
    for (const ParamImage& image : m.params.images())
        require(image.path.is_absolute(), at + "." + image.param + " is not an absolute path");
}

void checkScene(const Scene& s) {
    require(!s.technique.empty(), "technique is empty");
    const Camera& c = s.camera;
    requireFinite(c.position, "camera.position");
    requireFinite(c.target, "camera.target");
    requireFinite(c.up, "camera.up");
    require(c.fov > 0 && c.fov < 180, "camera.fov outside (0, 180)");
    require(c.near > 0 && std::isfinite(c.far) && c.far > c.near, "camera near/far");
    require(glm::length(c.target - c.position) > 0, "camera.target == position");
    for (size_t i = 0; i < s.lights.size(); ++i) {
        const Light& l = s.lights[i];
        const std::string at = "light." + std::to_string(i);
        requireFinite(l.direction, at + ".direction");
        requireFinite(l.position, at + ".position");
        requireFinite(l.color, at + ".color");
        require(l.color.x >= 0 && l.color.y >= 0 && l.color.z >= 0, at + ".color < 0");
        requireFinite(l.intensity, at + ".intensity");
        require(l.intensity >= 0, at + ".intensity < 0");
        if (l.type == Light::Type::Directional)
            require(glm::length(l.direction) > 0, at + ".direction is zero");
        require(l.shadowMapSize >= 16 && l.shadowMapSize <= 8192, at + ".shadow_map_size");
        require(l.shadowPcf >= 1 && l.shadowPcf <= 9 && l.shadowPcf % 2 == 1, at + ".shadow_pcf");
        require(l.shadowSlopeBias >= 0 && l.shadowSlopeBias <= 100, at + ".shadow_slope_bias");
        require(l.shadowConstantBias >= 0 && l.shadowConstantBias <= 10000,
                at + ".shadow_constant_bias");
    }
    for (size_t i = 0; i < s.meshes.size(); ++i) {
        const MeshInstance& m = s.meshes[i];
        const std::string at = "mesh." + std::to_string(i);
        require(m.shape.empty() != m.file.empty(), at + " has both or neither shape and file");
        require(m.shape.empty() || oneOf(m.shape, shapeNames()), at + ".shape '" + m.shape + "'");
        require(m.file.empty() || m.file.is_absolute(), at + ".file is not an absolute path");
        requireFinite(m.translate, at + ".translate");
        requireFinite(m.rotate, at + ".rotate");
        requireFinite(m.scale, at + ".scale");
        require(m.scale.x > 0 && m.scale.y > 0 && m.scale.z > 0, at + ".scale <= 0");
        const glm::mat4 t = m.transform();
        for (int col = 0; col < 4; ++col)
            requireFinite(t[col], at + " transform column " + std::to_string(col));
        checkMaterial(m.material, at + ".material");
    }
    for (size_t i = 0; i < s.decals.size(); ++i) {
        const Decal& d = s.decals[i];
        const std::string at = "decal." + std::to_string(i);
        require(d.mesh < s.meshes.size(), at + ".mesh names no mesh");
        requireFinite(d.uv, at + ".uv");
        requireFinite(d.position, at + ".position");
        requireFinite(d.size, at + ".size");
        require(d.size.x > 0 && d.size.y > 0, at + ".size <= 0");
        requireFinite(d.depth, at + ".depth");
        require(d.depth > 0, at + ".depth <= 0");
        requireFinite(d.rotate, at + ".rotate");
        require(oneOf(d.pattern, decalPatternNames()), at + ".pattern '" + d.pattern + "'");
        requireFinite(d.color, at + ".color");
        require(d.opacity >= 0 && d.opacity <= 1, at + ".opacity outside [0, 1]");
    }
    const Output& o = s.output;
    require(o.width >= 1 && o.width <= 16384 && o.height >= 1 && o.height <= 16384,
            "output size outside 1..16384");
    requireFinite(o.background, "output.background");
    require(o.background.x >= 0 && o.background.y >= 0 && o.background.z >= 0,
            "output.background < 0");
    requireFinite(o.exposure, "output.exposure");
    require(o.exposure > 0, "output.exposure <= 0");
}

} // namespace
} // namespace texel::fuzz

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace texel;
    using namespace texel::fuzz;
    std::vector<std::string> parts = splitAtNul(data, size, 9);
    const std::string text = std::move(parts[0]);
    const std::vector<std::string> overrides(parts.begin() + 1, parts.end());
    inputErrorOrValid([&] {
        // Relative paths resolve in an empty private folder: a file the input names is absent
        // there, unless it names an absolute path that exists (then it is checked as a file).
        Scene scene = loadSceneText(text, "fuzz.toml", privateTempDir(), overrides);
        checkTechniques(scene);
        checkScene(scene);
    });
    return 0;
}
