#include "engine/scene/scene_convert.h"

#include "engine/core/error.h"
#include "engine/mesh/gltf_loader.h"
#include "engine/scene/gltf_mesh.h"
#include "engine/scene/model_images.h"
#include "engine/scene/output_size.h"
#include "engine/scene/scene_paths.h"
#include "engine/scene/technique_params.h"
#include "engine/scene/toml_reader.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace texel {

namespace {

bool oneOf(const std::string& value, const std::vector<std::string>& names) {
    return std::find(names.begin(), names.end(), value) != names.end();
}

// Reads `key` as one of `names` into the enum `out` (names are in enum order).
template <class E>
void readEnum(const TableReader& r, std::string_view key, const std::vector<std::string>& names,
              E& out) {
    std::string value;
    if (!r.string(key, value)) return;
    auto it = std::find(names.begin(), names.end(), value);
    if (it == names.end())
        r.fail(key, "must be one of " + joinNames(names) + "; got '" + value + "'");
    out = E(it - names.begin());
}

bool allAtLeast(const glm::vec3& v, float lo) {
    return v.x >= lo && v.y >= lo && v.z >= lo;
}

// resolveScenePath, its complaint (an "assets:" path without an assets folder) as key's.
std::filesystem::path resolve(const TableReader& r, std::string_view key,
                              const std::filesystem::path& base, const std::string& path) {
    try {
        return resolveScenePath(base, path);
    } catch (const InputError& e) {
        r.fail(key, e.what());
    }
}

// A key that only some modes of its table read (docs/scene.md says which): set in another mode
// it would do nothing, so it is an input error naming the key, the mode that reads it and the
// table's own.
struct ModeKey {
    std::string_view key;
    bool read;            // whether this table's mode reads it
    std::string readWhen; // "kind = 'polygon'"
};
bool fromOverride(const TableReader& r, std::string_view key) {
    if (!r.has(key)) return false;
    const auto& path = r.at(key).source().path;
    return path && path->rfind("--set ", 0) == 0;
}
// `modeKeys` decide the mode: a --set of one of them that switches the mode leaves the file's
// keys of the old mode unread, which is not the user's mistake (the file cannot be changed from
// the command line), so those are let through.
void refuseUnreadKeys(const TableReader& r, std::initializer_list<ModeKey> keys,
                      std::initializer_list<std::string_view> modeKeys, const std::string& mode) {
    bool modeOverridden = false;
    for (std::string_view m : modeKeys)
        modeOverridden = modeOverridden || fromOverride(r, m);
    for (const ModeKey& k : keys)
        if (r.has(k.key) && !k.read && !(modeOverridden && !fromOverride(r, k.key)))
            r.fail(k.key,
                   "does nothing here: it is read only when " + k.readWhen + ", and " + mode);
}

Camera readCamera(const TableReader& r) {
    Camera c;
    if (r.has("gltf")) {
        uint32_t index = 0;
        r.integer("gltf", index);
        c.gltf = int(index);
    }
    r.vec3("position", c.position);
    r.vec3("target", c.target);
    r.vec3("up", c.up);
    if (r.number("fov", c.fov) && !(c.fov > 0 && c.fov < 180))
        r.fail("fov", "must be between 0 and 180 degrees (exclusive), got " + formatNumber(c.fov));
    if (r.number("near", c.near) && !(c.near > 0))
        r.fail("near", "must be greater than 0, got " + formatNumber(c.near));
    if (r.number("far", c.far) && !(c.far > c.near))
        r.fail("far", "must be greater than near (" + formatNumber(c.near) + "), got " +
                          formatNumber(c.far));
    if (!(c.far > c.near)) r.fail("near", "must be less than far (" + formatNumber(c.far) + ")");
    glm::vec3 view = c.target - c.position;
    if (glm::length(view) == 0)
        r.fail(r.has("target") ? "target" : "position", "must differ from camera position/target");
    if (glm::length(glm::cross(view, c.up)) <= 1e-6f * glm::length(view) * glm::length(c.up))
        r.fail(r.has("up") ? "up" : "target",
               "makes the view direction parallel to 'up' (or 'up' is zero)");
    return c;
}

Light readLight(const TableReader& r) {
    Light l;
    std::string type;
    if (r.string("type", type)) {
        if (type == "directional")
            l.type = Light::Type::Directional;
        else if (type == "point")
            l.type = Light::Type::Point;
        else
            r.fail("type", "must be one of directional, point; got '" + type + "'");
    }
    r.vec3("direction", l.direction);
    r.vec3("position", l.position);
    if (r.vec3("color", l.color) && !allAtLeast(l.color, 0))
        r.fail("color", "components must be >= 0");
    if (r.number("intensity", l.intensity) && !(l.intensity >= 0))
        r.fail("intensity", "must be >= 0, got " + formatNumber(l.intensity));
    if (l.type == Light::Type::Directional && glm::length(l.direction) == 0)
        r.fail("direction", "must not be zero for a directional light");
    if (r.has("shadow")) {
        if (!r.at("shadow").is_boolean()) r.fail("shadow", "must be true or false");
        l.shadow = r.at("shadow").value<bool>().value();
    }
    if (r.integer("shadow_map_size", l.shadowMapSize) &&
        !(l.shadowMapSize >= 16 && l.shadowMapSize <= 8192))
        r.fail("shadow_map_size",
               "must be between 16 and 8192, got " + std::to_string(l.shadowMapSize));
    if (r.integer("shadow_pcf", l.shadowPcf) &&
        !(l.shadowPcf >= 1 && l.shadowPcf <= 9 && l.shadowPcf % 2 == 1))
        r.fail("shadow_pcf",
               "must be an odd kernel width from 1 to 9, got " + std::to_string(l.shadowPcf));
    if (r.number("shadow_slope_bias", l.shadowSlopeBias) &&
        !(l.shadowSlopeBias >= 0 && l.shadowSlopeBias <= 100))
        r.fail("shadow_slope_bias",
               "must be between 0 and 100, got " + formatNumber(l.shadowSlopeBias));
    if (r.number("shadow_constant_bias", l.shadowConstantBias) &&
        !(l.shadowConstantBias >= 0 && l.shadowConstantBias <= 10000))
        r.fail("shadow_constant_bias",
               "must be between 0 and 10000, got " + formatNumber(l.shadowConstantBias));
    const bool point = l.type == Light::Type::Point;
    const std::string mode = std::string("this light has type = '") +
                             (point ? "point" : "directional") +
                             "' and shadow = " + (l.shadow ? "true" : "false");
    refuseUnreadKeys(r,
                     {{"direction", !point, "type = 'directional'"},
                      {"position", point, "type = 'point'"},
                      {"shadow_map_size", l.shadow, "shadow = true"},
                      {"shadow_pcf", l.shadow, "shadow = true"},
                      {"shadow_slope_bias", l.shadow, "shadow = true"},
                      {"shadow_constant_bias", l.shadow, "shadow = true"}},
                     {"type", "shadow"}, mode);
    return l;
}

// An array parameter (ParamType::NumberList): numbers, or arrays of numbers of one length
// (vectors); its length and range are the declaration's to check.
NumberList readNumberList(const TableReader& r, const std::string& key, const toml::array& a) {
    NumberList list;
    const auto number = [&](const toml::node& x) {
        if (!x.is_number())
            r.fail(key, "must be an array of numbers or of arrays of numbers, got an array "
                        "holding " +
                            std::string(tomlTypeName(x)));
        list.values.push_back(tomlNumber(x));
    };
    for (size_t i = 0; i < a.size(); ++i) {
        const toml::node& item = *a.get(i);
        if (const toml::array* v = item.as_array()) {
            if (i == 0) list.width = int(v->size());
            if (v->empty() || int(v->size()) != list.width)
                r.fail(key, "must hold arrays of one length (vectors), got lengths " +
                                std::to_string(list.width) + " and " + std::to_string(v->size()));
            for (const toml::node& x : *v)
                number(x);
        } else {
            if (list.width != 1 || (i > 0 && a.get(0)->is_array()))
                r.fail(key, "must hold numbers or arrays, not both");
            number(item);
        }
    }
    return list;
}

// A key the shared material does not know: kept raw for the mesh's technique to check.
void readTechniqueParam(const TableReader& r, const std::string& key, Material& m) {
    const toml::node& n = r.at(key);
    ParamValue value;
    if (n.is_boolean())
        value = n.value<bool>().value();
    else if (n.is_number())
        value = tomlNumber(n);
    else if (n.is_string())
        value = n.value<std::string>().value();
    else if (n.is_array())
        value = readNumberList(r, key, *n.as_array());
    else
        r.fail(key, "must be a boolean, number, string or array (a technique parameter), got " +
                        std::string(tomlTypeName(n)));
    m.params.setRaw(key, value, r.locate(key));
}

// The material's keys over `m` (the defaults, or a glTF file's material).
Material readMaterial(const TableReader& r, const std::filesystem::path& baseDir, Material m) {
    if (r.string("technique", m.technique) && m.technique.empty())
        r.fail("technique", "must not be empty (omit it for the scene's technique)");
    for (const std::string& key : r.otherKeys())
        readTechniqueParam(r, key, m);
    if (r.string("texture", m.texture)) {
        if (m.texture.empty())
            r.fail("texture", "must not be empty (built-in: " + joinNames(builtinTextureNames()) +
                                  ", or an image path)");
        // Existence is the texture loader's to report; here we only make the path absolute.
        // An image inside a loaded model (written back by sceneToToml) names no file.
        if (!isBuiltinTexture(m.texture) && !isModelImageName(m.texture))
            m.texture = resolve(r, "texture", baseDir, m.texture).string();
    }
    if (r.vec3("color", m.color) && !allAtLeast(m.color, 0))
        r.fail("color", "components must be >= 0");
    if (r.number("ambient", m.ambient) && !(m.ambient >= 0 && m.ambient <= 1))
        r.fail("ambient", "must be between 0 and 1, got " + formatNumber(m.ambient));
    if (r.number("specular", m.specular) && !(m.specular >= 0))
        r.fail("specular", "must be >= 0, got " + formatNumber(m.specular));
    if (r.number("shininess", m.shininess) && !(m.shininess > 0))
        r.fail("shininess", "must be greater than 0, got " + formatNumber(m.shininess));
    if (r.vec2("uv_scale", m.uvScale) && (m.uvScale.x == 0 || m.uvScale.y == 0))
        r.fail("uv_scale", "components must not be 0");
    if (r.number("uv_rotate", m.uvRotate) && !std::isfinite(m.uvRotate))
        r.fail("uv_rotate", "must be a finite number of degrees, got " + formatNumber(m.uvRotate));
    if (r.string("filter", m.filter) && !oneOf(m.filter, textureFilterNames()))
        r.fail("filter",
               "must be one of " + joinNames(textureFilterNames()) + "; got '" + m.filter + "'");
    readEnum(r, "mapping", mappingNames(), m.mapping);
    readEnum(r, "inverse", mappingInverseNames(), m.inverse);
    readEnum(r, "seam", seamHandlingNames(), m.seam);
    // The lecture gives inverse formulas for the cylinder and the sphere only.
    if (m.inverse == MappingInverse::Lecture && m.mapping != Mapping::Cylindrical &&
        m.mapping != Mapping::Spherical)
        r.fail("inverse",
               "'lecture' needs mapping cylindrical or spherical (the lecture's formulas), "
               "mapping is '" +
                   nameOf(m.mapping) + "'");
    // A zero axis has no direction to project along (and normalizing it gives NaN).
    if (r.vec3("projection_axis", m.projectionAxis) && !(glm::length(m.projectionAxis) > 1e-6f))
        r.fail("projection_axis", "must not be zero");
    r.vec3("projection_center", m.projectionCenter);
    if (r.number("projection_scale", m.projectionScale) && !(m.projectionScale > 0))
        r.fail("projection_scale",
               "must be greater than 0, got " + formatNumber(m.projectionScale));
    if (r.number("triplanar_sharpness", m.triplanarSharpness) && !(m.triplanarSharpness > 0))
        r.fail("triplanar_sharpness",
               "must be greater than 0, got " + formatNumber(m.triplanarSharpness));
    // The solid texture's frame: a zero or negative scale has no inverse that keeps it a frame.
    r.vec3("solid_translate", m.solidTranslate);
    r.vec3("solid_rotate", m.solidRotate);
    if (r.vec3("solid_scale", m.solidScale) &&
        !(m.solidScale.x > 0 && m.solidScale.y > 0 && m.solidScale.z > 0))
        r.fail("solid_scale", "components must be greater than 0");
    return m;
}

// The mesh's [mesh.material] table over `start`.
Material readMeshMaterial(const TableReader& r, const std::filesystem::path& baseDir,
                          Material start) {
    const toml::table* t = r.table("material");
    if (!t) return start;
    // Other keys are the technique's parameters (TechniqueParams).
    TableReader mr = TableReader::allowingOthers(
        *t, r.dotted("material"),
        {"technique", "texture", "color", "ambient", "specular", "shininess", "uv_scale",
         "uv_rotate", "filter", "mapping", "inverse", "seam", "projection_axis",
         "projection_center", "projection_scale", "triplanar_sharpness", "solid_translate",
         "solid_rotate", "solid_scale"},
        r.fallback());
    return readMaterial(mr, baseDir, std::move(start));
}

MeshInstance readMesh(const TableReader& r, const std::filesystem::path& baseDir) {
    MeshInstance mesh;
    std::string file;
    bool hasShape = r.string("shape", mesh.shape);
    bool hasFile = r.string("file", file);
    if (hasShape == hasFile)
        r.failTable(hasShape ? "sets both 'shape' and 'file'; give exactly one"
                             : "needs exactly one of 'shape' or 'file'");
    if (hasShape && !oneOf(mesh.shape, shapeNames()))
        r.fail("shape", "must be one of " + joinNames(shapeNames()) + "; got '" + mesh.shape + "'");
    if (hasFile) {
        if (file.empty()) r.fail("file", "must not be empty");
        mesh.file = resolve(r, "file", baseDir, file);
    }
    r.vec3("translate", mesh.translate);
    r.vec3("rotate", mesh.rotate);
    // Zero collapses the mesh and a negative factor flips its winding (culling would hide it).
    if (r.vec3("scale", mesh.scale) && !(mesh.scale.x > 0 && mesh.scale.y > 0 && mesh.scale.z > 0))
        r.fail("scale", "components must be greater than 0");
    if (r.has("gltf_scene")) {
        uint32_t index = 0;
        r.integer("gltf_scene", index);
        if (!hasFile || !isGltfFile(mesh.file))
            r.fail("gltf_scene", "needs a glTF 'file' (.gltf or .glb)");
        mesh.gltfScene = int(index);
    }
    // Written by sceneToToml (a live change's round trip): the entry is that one draw.
    if (r.has("gltf_draw")) {
        uint32_t index = 0;
        r.integer("gltf_draw", index);
        if (!hasFile || !isGltfFile(mesh.file))
            r.fail("gltf_draw", "needs a glTF 'file' (.gltf or .glb)");
        mesh.modelDraw = int(index);
    }
    mesh.material = readMeshMaterial(r, baseDir, Material{});
    return mesh;
}

// A [[mesh]] of a glTF file: its instances, one per drawn primitive (engine/scene/gltf_mesh.h);
// each model file (and scene of it) is loaded once per scene file.
std::vector<MeshInstance>
readGltfMesh(const TableReader& r, const MeshInstance& entry, const std::string& technique,
             const std::filesystem::path& baseDir,
             std::map<std::pair<std::string, int>, std::shared_ptr<const GltfModel>>& models,
             std::vector<std::string>& notes) {
    auto& model = models[{entry.file.string(), entry.gltfScene}];
    if (!model) {
        try {
            model = std::make_shared<const GltfModel>(loadGltf(entry.file, entry.gltfScene));
        } catch (const InputError& e) {
            r.fail("file", e.what());
        }
        for (const std::string& note : model->notes)
            notes.push_back(entry.file.filename().string() + ": " + note);
    }
    std::vector<MeshInstance> all =
        expandGltfMesh(entry, model, technique,
                       [&](const Material& start) { return readMeshMaterial(r, baseDir, start); });
    if (entry.modelDraw < 0) return all;
    if (size_t(entry.modelDraw) >= all.size())
        r.fail("gltf_draw", "names no draw: " + std::to_string(entry.modelDraw) +
                                " (the file draws " + std::to_string(all.size()) + ")");
    return {all[size_t(entry.modelDraw)]};
}

// After the meshes: `mesh` must name one of them.
Decal readDecal(const TableReader& r, size_t meshCount, const std::filesystem::path& baseDir) {
    Decal d;
    readEnum(r, "kind", decalKindNames(), d.kind);
    readEnum(r, "outline", decalOutlineNames(), d.outline);
    if (!r.has("mesh")) r.failTable("needs 'mesh', the index of the [[mesh]] it is attached to");
    r.integer("mesh", d.mesh);
    if (d.mesh >= meshCount)
        r.fail("mesh", "names no mesh: " + std::to_string(d.mesh) + " (the scene has " +
                           std::to_string(meshCount) + " meshes, 0-based)");
    if (r.has("uv") && r.has("position"))
        r.failTable("sets both 'uv' and 'position'; give at most one (the centre)");
    r.vec2("uv", d.uv);
    d.hasPosition = r.vec3("position", d.position);
    if (r.vec2("size", d.size) && !(d.size.x > 0 && d.size.y > 0))
        r.fail("size", "components must be greater than 0");
    if (r.number("depth", d.depth) && !(d.depth > 0))
        r.fail("depth", "must be greater than 0, got " + formatNumber(d.depth));
    if (d.depth == 0) d.depth = 0.5f * std::max(d.size.x, d.size.y);
    r.number("rotate", d.rotate);
    if (r.string("pattern", d.pattern) && !oneOf(d.pattern, decalPatternNames())) {
        // An image file (engine/io/load_pattern.h); whether it decodes is passes/decal's to say.
        const std::string expected =
            "must be one of " + joinNames(decalPatternNames()) + " or an image file";
        if (d.pattern.empty()) r.fail("pattern", expected + ", got ''");
        d.patternImage = resolve(r, "pattern", baseDir, d.pattern);
        const std::string bad = imageFileProblem(d.patternImage);
        if (!bad.empty())
            r.fail("pattern", expected + ": '" + d.patternImage.string() + "': " + bad);
        d.pattern = d.patternImage.string();
    }
    if (r.number("outline_threshold", d.outlineThreshold) &&
        !(d.outlineThreshold >= 0 && d.outlineThreshold < 1))
        r.fail("outline_threshold", "must be in [0, 1), got " + formatNumber(d.outlineThreshold));
    if (r.number("outline_tolerance", d.outlineTolerance) &&
        !(d.outlineTolerance >= 0 && d.outlineTolerance <= 64))
        r.fail("outline_tolerance",
               "must be between 0 and 64 texels, got " + formatNumber(d.outlineTolerance));
    if (r.vec3("color", d.color) && !allAtLeast(d.color, 0))
        r.fail("color", "components must be >= 0");
    if (r.number("opacity", d.opacity) && !(d.opacity >= 0 && d.opacity <= 1))
        r.fail("opacity", "must be between 0 and 1, got " + formatNumber(d.opacity));
    const bool polygon = d.kind == Decal::Kind::Polygon;
    const bool traced = polygon && d.outline == Decal::Outline::Traced;
    const std::string mode =
        "this decal has kind = '" + decalKindNames()[size_t(d.kind)] + "'" +
        (polygon ? " and outline = '" + decalOutlineNames()[size_t(d.outline)] + "'" : "");
    refuseUnreadKeys(r,
                     {{"outline", polygon, "kind = 'polygon'"},
                      {"outline_threshold", traced, "kind = 'polygon' and outline = 'traced'"},
                      {"outline_tolerance", traced, "kind = 'polygon' and outline = 'traced'"}},
                     {"kind", "outline"}, mode);
    return d;
}

Output readOutput(const TableReader& r) {
    Output o;
    for (auto [key, value] : {std::pair{"width", &o.width}, std::pair{"height", &o.height}})
        if (r.integer(key, *value) && (*value == 0 || *value > kMaxOutputSize))
            r.fail(key, "must be between 1 and " + std::to_string(kMaxOutputSize) + ", got " +
                            std::to_string(*value));
    if (r.vec3("background", o.background) && !allAtLeast(o.background, 0))
        r.fail("background", "components must be >= 0");
    if (r.number("exposure", o.exposure) && !(o.exposure > 0))
        r.fail("exposure", "must be greater than 0, got " + formatNumber(o.exposure));
    return o;
}

} // namespace

Scene convertScene(const toml::table& root, const std::string& label,
                   const std::filesystem::path& baseDir) {
    Scene scene;
    scene.baseDir = baseDir;
    TableReader r(
        root, "",
        {"name", "technique", "camera", "light", "mesh", "decal", "output", "environment"}, label);
    r.string("name", scene.name);
    if (r.string("technique", scene.technique) && scene.technique.empty())
        r.fail("technique", "must not be empty");

    if (const toml::table* t = r.table("camera"))
        scene.camera = readCamera(TableReader(
            *t, "camera", {"position", "target", "up", "fov", "near", "far", "gltf"}, label));

    if (const toml::array* lights = r.tableArray("light")) {
        for (size_t i = 0; i < lights->size(); ++i) {
            TableReader lr(*lights->get(i)->as_table(), "light." + std::to_string(i),
                           {"type", "direction", "position", "color", "intensity", "shadow",
                            "shadow_map_size", "shadow_pcf", "shadow_slope_bias",
                            "shadow_constant_bias"},
                           label);
            scene.lights.push_back(readLight(lr));
        }
    }
    // A glTF entry's first primitive takes the entry's own place and the others go after every
    // entry, so "mesh.N" (decals, --set, messages) still names the scene file's N-th [[mesh]].
    std::vector<MeshInstance> morePrimitives;
    std::map<std::pair<std::string, int>, std::shared_ptr<const GltfModel>> models;
    if (const toml::array* meshes = r.tableArray("mesh")) {
        for (size_t i = 0; i < meshes->size(); ++i) {
            TableReader mr(*meshes->get(i)->as_table(), "mesh." + std::to_string(i),
                           {"shape", "file", "translate", "rotate", "scale", "material",
                            "gltf_scene", "gltf_draw"},
                           label);
            MeshInstance mesh = readMesh(mr, baseDir);
            if (mesh.file.empty() || !isGltfFile(mesh.file)) {
                scene.meshes.push_back(std::move(mesh));
                continue;
            }
            std::vector<MeshInstance> primitives =
                readGltfMesh(mr, mesh, scene.technique, baseDir, models, scene.notes);
            scene.meshes.push_back(std::move(primitives.front()));
            std::move(primitives.begin() + 1, primitives.end(), std::back_inserter(morePrimitives));
        }
    }
    if (const toml::array* decals = r.tableArray("decal")) {
        for (size_t i = 0; i < decals->size(); ++i) {
            TableReader dr(*decals->get(i)->as_table(), "decal." + std::to_string(i),
                           {"kind", "mesh", "uv", "position", "size", "depth", "rotate", "pattern",
                            "color", "opacity", "outline", "outline_threshold",
                            "outline_tolerance"},
                           label);
            scene.decals.push_back(readDecal(dr, scene.meshes.size(), baseDir));
        }
    }
    if (scene.camera.gltf >= 0) {
        // The glTF file's camera replaces the [camera] table's other keys.
        const TableReader cr(*r.table("camera"), "camera",
                             {"position", "target", "up", "fov", "near", "far", "gltf"}, label);
        const auto first = std::find_if(scene.meshes.begin(), scene.meshes.end(),
                                        [](const MeshInstance& m) { return m.model != nullptr; });
        if (first == scene.meshes.end())
            cr.fail("gltf", "needs a [[mesh]] of a glTF file (its cameras); the scene has none");
        try {
            scene.camera = gltfCamera(*first, scene.camera.gltf);
        } catch (const InputError& e) {
            cr.fail("gltf", e.what());
        }
    }
    std::move(morePrimitives.begin(), morePrimitives.end(), std::back_inserter(scene.meshes));
    if (const toml::table* t = r.table("environment")) {
        std::vector<std::string_view> keys;
        for (const EnvironmentKey& k : environmentKeys())
            keys.push_back(k.key);
        scene.environment = readEnvironment(TableReader(*t, "environment", keys, label), baseDir);
    }
    if (const toml::table* t = r.table("output"))
        scene.output = readOutput(
            TableReader(*t, "output", {"width", "height", "background", "exposure"}, label));
    return scene;
}

} // namespace texel
