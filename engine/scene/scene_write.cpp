#include "engine/scene/scene_write.h"

#include "engine/scene/scene_convert.h"
#include "engine/scene/scene_overrides.h"

#include <type_traits>
#include <variant>

namespace texel {
namespace {

// float -> double -> float is exact, so every number reads back as the same float.
toml::array vec(const glm::vec2& v) {
    return toml::array{double(v.x), double(v.y)};
}
toml::array vec(const glm::vec3& v) {
    return toml::array{double(v.x), double(v.y), double(v.z)};
}
double num(float f) {
    return double(f);
}
int64_t integer(uint32_t u) {
    return int64_t(u);
}
// A NumberList parameter as the scene wrote it: numbers, or arrays of `width` numbers.
toml::array numberListArray(const NumberList& l) {
    toml::array a;
    if (l.width == 1) {
        for (double x : l.values)
            a.push_back(x);
        return a;
    }
    for (size_t i = 0; i < l.items(); ++i) {
        toml::array item;
        for (int c = 0; c < l.width; ++c)
            item.push_back(l.values[i * size_t(l.width) + size_t(c)]);
        a.push_back(std::move(item));
    }
    return a;
}

toml::table cameraTable(const Camera& c) {
    return toml::table{
        {"position", vec(c.position)}, {"target", vec(c.target)}, {"up", vec(c.up)},
        {"fov", num(c.fov)},           {"near", num(c.near)},     {"far", num(c.far)}};
}

// Only the keys the light's type and shadow setting read: the loader refuses the others.
toml::table lightTable(const Light& l) {
    const bool point = l.type == Light::Type::Point;
    toml::table t{
        {"type", point ? "point" : "directional"},
        {"color", vec(l.color)},
        {"intensity", num(l.intensity)},
        {"shadow", l.shadow},
    };
    t.insert(point ? "position" : "direction", vec(point ? l.position : l.direction));
    if (l.shadow) {
        t.insert("shadow_map_size", integer(l.shadowMapSize));
        t.insert("shadow_pcf", integer(l.shadowPcf));
        t.insert("shadow_slope_bias", num(l.shadowSlopeBias));
        t.insert("shadow_constant_bias", num(l.shadowConstantBias));
    }
    return t;
}

toml::table materialTable(const Material& m, bool complete) {
    toml::table t{
        {"texture", m.texture},
        {"color", vec(m.color)},
        {"ambient", num(m.ambient)},
        {"specular", num(m.specular)},
        {"shininess", num(m.shininess)},
        {"uv_scale", vec(m.uvScale)},
        {"uv_rotate", num(m.uvRotate)},
        {"filter", m.filter},
        {"mapping", mappingNames().at(size_t(m.mapping))},
        {"inverse", mappingInverseNames().at(size_t(m.inverse))},
        {"seam", seamHandlingNames().at(size_t(m.seam))},
        {"projection_axis", vec(m.projectionAxis)},
        {"projection_center", vec(m.projectionCenter)},
        {"projection_scale", num(m.projectionScale)},
        {"triplanar_sharpness", num(m.triplanarSharpness)},
        {"solid_translate", vec(m.solidTranslate)},
        {"solid_rotate", vec(m.solidRotate)},
        {"solid_scale", vec(m.solidScale)},
    };
    if (!m.technique.empty() && (complete || !m.techniqueFromScene))
        t.insert("technique", m.technique);
    for (const auto& [name, value] : m.params.values()) {
        if (!complete && !m.params.given(name)) continue;
        if (const NumberList* l = std::get_if<NumberList>(&value)) {
            t.insert(name, numberListArray(*l));
            continue;
        }
        std::visit(
            [&, &name = name](const auto& v) {
                if constexpr (!std::is_same_v<std::decay_t<decltype(v)>, NumberList>)
                    t.insert(name, v);
            },
            value);
    }
    return t;
}

toml::table meshTable(const MeshInstance& mesh) {
    toml::table t{{"translate", vec(mesh.translate)},
                  {"rotate", vec(mesh.rotate)},
                  {"scale", vec(mesh.scale)},
                  {"material", materialTable(mesh.material, false)}};
    if (mesh.file.empty())
        t.insert("shape", mesh.shape);
    else
        t.insert("file", mesh.file.string());
    // A glTF primitive: which of the file's draws it is, so the scene reads back one instance
    // per instance (not the whole file again for each).
    if (mesh.model) {
        t.insert("gltf_draw", integer(uint32_t(mesh.modelDraw)));
        if (mesh.gltfScene >= 0) t.insert("gltf_scene", integer(uint32_t(mesh.gltfScene)));
    }
    return t;
}

toml::table decalTable(const Decal& d) {
    toml::table t{
        {"kind", decalKindNames().at(size_t(d.kind))},
        {"mesh", integer(d.mesh)},
        {"size", vec(d.size)},
        {"depth", num(d.depth)},
        {"rotate", num(d.rotate)},
        {"pattern", d.patternImage.empty() ? d.pattern : d.patternImage.string()},
        {"color", vec(d.color)},
        {"opacity", num(d.opacity)},
    };
    if (d.hasPosition)
        t.insert("position", vec(d.position));
    else
        t.insert("uv", vec(d.uv));
    // The outline keys only where the decal's kind and outline read them.
    if (d.kind == Decal::Kind::Polygon) {
        t.insert("outline", decalOutlineNames().at(size_t(d.outline)));
        if (d.outline == Decal::Outline::Traced) {
            t.insert("outline_threshold", num(d.outlineThreshold));
            t.insert("outline_tolerance", num(d.outlineTolerance));
        }
    }
    return t;
}

// faces_from as its prefix (which finds the same files, with their naming's turns), else faces.
toml::table environmentTable(const Environment& e) {
    toml::table t{{"rotation", num(e.rotation)},
                  {"intensity", num(e.intensity)},
                  {"background", e.background}};
    if (e.source == Environment::Source::File) t.insert("file", e.file.string());
    if (!e.facesFrom.empty()) {
        t.insert("faces_from", e.facesFrom.string());
    } else if (e.source == Environment::Source::Faces) {
        toml::array faces;
        for (const std::filesystem::path& f : e.faces)
            faces.push_back(f.string());
        t.insert("faces", std::move(faces));
    }
    return t;
}

} // namespace

toml::table materialToToml(const Material& material, bool complete) {
    return materialTable(material, complete);
}

Scene changedScene(const Scene& scene, const std::vector<std::string>& overrides) {
    toml::table root = sceneToToml(scene);
    applyOverrides(root, overrides);
    // Nodes written here have no source: only the overrides' nodes can be wrong, and they
    // carry their "--set KEY=VALUE" text.
    Scene next = convertScene(root, "the scene", scene.baseDir);
    if (next.name.empty()) next.name = scene.name;
    // Still the same file's scene (the viewer's reload button, file watch and screenshots
    // beside it follow it): a live change does not make it a scene of no file.
    next.file = scene.file;
    return next;
}

toml::table sceneToToml(const Scene& scene) {
    toml::table root{{"technique", scene.technique}, {"camera", cameraTable(scene.camera)}};
    if (!scene.name.empty()) root.insert("name", scene.name);
    toml::array lights, meshes, decals;
    for (const Light& l : scene.lights)
        lights.push_back(lightTable(l));
    for (const MeshInstance& m : scene.meshes)
        meshes.push_back(meshTable(m));
    for (const Decal& d : scene.decals)
        decals.push_back(decalTable(d));
    if (!lights.empty()) root.insert("light", std::move(lights));
    if (!meshes.empty()) root.insert("mesh", std::move(meshes));
    if (!decals.empty()) root.insert("decal", std::move(decals));
    if (scene.environment.present())
        root.insert("environment", environmentTable(scene.environment));
    root.insert("output", toml::table{{"width", integer(scene.output.width)},
                                      {"height", integer(scene.output.height)},
                                      {"background", vec(scene.output.background)},
                                      {"exposure", num(scene.output.exposure)}});
    return root;
}

} // namespace texel
