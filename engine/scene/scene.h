#pragma once
// Plain description of what to render: camera, lights, meshes with materials, output settings.
// Produced by loadScene() (scene_loader.h) from TOML; every field here is already validated
// and every path is absolute, so consumers never re-check the user's input.
#include "engine/io/output_files.h"
#include "engine/scene/environment.h"
#include "engine/scene/technique_params.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace texel {

struct GltfModel; // engine/mesh/gltf_loader.h

// Pinhole camera looking from position at target.
struct Camera {
    glm::vec3 position{0, 1, 4}, target{0, 0, 0}, up{0, 1, 0};
    float fov = 45; // vertical field of view, degrees, in (0, 180)
    float near = 0.1f, far = 100.f;
    // `gltf = N`: the camera N of the scene's first glTF mesh (docs/scene.md, "glTF models"),
    // which then sets every field above; -1 = none.
    int gltf = -1;
};

// A directional light uses `direction`, a point light uses `position`; the other is ignored.
struct Light {
    enum class Type { Directional, Point } type = Type::Directional;
    glm::vec3 direction{-1, -1, -1}; // the direction the light travels (not towards the light)
    glm::vec3 position{0, 4, 0};
    glm::vec3 color{1, 1, 1};
    float intensity = 1;
    // Shadow map (docs/scene.md): depth rendered from the light and fitted to the scene's
    // bounds (directional: one orthographic layer; point: six cube faces), read with PCF by
    // every opaque technique.
    bool shadow = false;
    uint32_t shadowMapSize = 2048;   // texels per side
    uint32_t shadowPcf = 3;          // PCF kernel width in texels (odd)
    float shadowSlopeBias = 1.5f;    // depth bias: slope factor (vkCmdSetDepthBias)
    float shadowConstantBias = 2.0f; // depth bias: constant factor, in units of the depth format
};

// How a surface point gets its texture coordinate (docs/mapping.md has every formula).
//   UV: the mesh's per-vertex coordinates (the surface parameters of the built-in shapes).
//   Planar, Cylindrical, Spherical, Cube: computed per fragment from the object-space position
//   in the projection frame (axis, centre, scale); Triplanar blends three planar projections
//   by the normal.
enum class Mapping { UV, Planar, Cylindrical, Spherical, Cube, Triplanar };
// Exact: the true inverse of the lecture's forward parametrization (atan2 / polar angle).
// Lecture: the slide's rational "反求参数" formulas exactly as written (cylindrical, spherical).
enum class MappingInverse { Exact, Lecture };
// Fixed: seam-free derivatives (analytic gradients through the atan2 jump and the cube's face
// edges, passed to textureGrad). Naive: implicit derivatives, so the seam artefact shows.
enum class SeamHandling { Fixed, Naive };

// Surface appearance: a texture modulated by a colour, lit with a Blinn-Phong style model.
// What every technique shares is here; a technique's own parameters are in `params`.
struct Material {
    // The surface technique drawing this mesh; empty = the scene's `technique`.
    std::string technique;
    // Set by checkTechniques when `technique` was empty and it filled in the scene's: a scene
    // written back (sceneToToml) leaves the key out, so a later `technique = ...` still reaches it.
    bool techniqueFromScene = false;
    // Declared by the technique (passes/technique.cpp), checked by checkTechniques().
    TechniqueParams params;

    // A built-in function texture name (see builtinTextureNames()) OR an absolute image path.
    std::string texture = "checker";
    glm::vec3 color{1, 1, 1}; // multiplies the texture
    float ambient = 0.1f, specular = 0.25f, shininess = 32;
    glm::vec2 uvScale{1, 1};
    // Degrees, counter-clockwise in (u, v): the scaled coordinate uv_scale * uv is rotated about
    // (0, 0), so the texture turns on the surface without shear (docs/mapping.md).
    float uvRotate = 0;
    // One of textureFilterNames(): nearest, bilinear, trilinear, anisotropic (samplers), sat
    // (summed-area table over the footprint's bounding box), reference (the lecture's exact
    // quadrilateral average, slow). docs/filtering.md.
    std::string filter = "trilinear";

    Mapping mapping = Mapping::UV;
    MappingInverse inverse = MappingInverse::Exact;
    SeamHandling seam = SeamHandling::Fixed;
    // Object space: q = frame * (p - projectionCenter) / projectionScale, frame's z = axis.
    glm::vec3 projectionAxis{0, 1, 0}; // not zero; normalized when the frame is built
    glm::vec3 projectionCenter{0, 0, 0};
    float projectionScale = 1;    // > 0
    float triplanarSharpness = 4; // blend weights |n_i|^k, k > 0
    // A solid texture's frame in object space (engine/scene/solid_texture.h), placed like a
    // mesh: texture -> object = translate * rotateZ * rotateY * rotateX * scale (Euler degrees,
    // X first); the texture is evaluated at q = that inverse applied to the object point.
    glm::vec3 solidTranslate{0, 0, 0}, solidRotate{0, 0, 0}, solidScale{1, 1, 1};
};

// One object in the scene: a procedural shape, an OBJ file or one primitive of a glTF file,
// placed by a transform.
struct MeshInstance {
    std::string shape;          // plane|cube|sphere|cylinder|torus|teapot; empty when file is set
    std::filesystem::path file; // OBJ/glTF, absolute (resolved relative to the scene file's folder)
    glm::vec3 translate{0}, rotate{0} /* Euler degrees, applied X then Y then Z */, scale{1, 1, 1};
    Material material;
    // A glTF file's [[mesh]] becomes one MeshInstance per drawn primitive (docs/scene.md,
    // "glTF models"): the loaded model, shared by all of them, and which of its draws
    // (GltfModel::draws) this one is. Null / -1 for shapes and OBJ files.
    std::shared_ptr<const GltfModel> model;
    int modelDraw = -1;
    int gltfScene = -1; // the entry's gltf_scene (-1: the file's default scene)

    // Object-to-world matrix: translate * rotateZ * rotateY * rotateX * scale, times the glTF
    // node hierarchy's transform of the draw for a glTF primitive.
    glm::mat4 transform() const;
};

// Surface detail drawn over a mesh after the opaque techniques (passes/decal, docs/scene.md
// "[[decal]]"): a pattern in the decal's own square coordinates (s, t) in [0, 1]^2, placed on
// the target mesh at a centre with a size and a rotation about the surface normal there.
//   Polygon: the lecture's detail polygons ("表面细节多边形"): polygons built from the pattern's
//            alpha (its quad, the convex hull of its alpha or the outline traced from it), cut
//            out of the target's triangles by projection along the normal, drawn with
//            slope-scaled depth bias.
//   Projected: a box projected onto the depth buffer (a screen-space decal).
struct Decal {
    enum class Kind { Polygon, Projected } kind = Kind::Polygon;
    enum class Outline { Quad, Hull, Traced } outline = Outline::Hull; // Polygon only
    float outlineThreshold = 1.0f / 512; // Traced: the outline of alpha > this, in [0, 1)
    float outlineTolerance = 0.5f;       // Traced: simplified within this many texels, >= 0
    uint32_t mesh = 0;                   // index into Scene::meshes
    // The centre: a uv of the target mesh, or (hasPosition) the mesh point closest to a world
    // position.
    glm::vec2 uv{0.5f, 0.5f};
    bool hasPosition = false;
    glm::vec3 position{0.0f};
    glm::vec2 size{0.5f, 0.5f};   // world units along s and t, > 0
    float depth = 0;              // world units along the normal, > 0; 0 = max(size) / 2
    float rotate = 0;             // degrees, counter-clockwise about the normal from the mesh's u
    std::string pattern = "dome"; // decalPatternNames(), or an image file (then patternImage)
    std::filesystem::path patternImage; // absolute; empty for a built-in pattern
    glm::vec3 color{0.8f, 0.2f, 0.1f};
    float opacity = 1; // in [0, 1], multiplies the pattern's alpha
};

// Image produced by a render.
struct Output {
    uint32_t width = 1280, height = 720;
    glm::vec3 background{0.05f, 0.05f, 0.08f};
    float exposure = 1;
};

struct Scene {
    std::string name;
    std::string technique = "forward";
    Camera camera;
    std::vector<Light> lights;
    std::vector<MeshInstance> meshes;
    std::vector<Decal> decals;
    Environment environment; // `[environment]`; source None when the scene has none
    // What loading generated or ignored in the scene's model files, one line each (e.g. a glTF
    // file's "ignored (not supported yet): animations"); the tools print them as warnings.
    std::vector<std::string> notes;
    Output output;
    std::filesystem::path baseDir; // absolute folder relative paths were resolved against
    std::filesystem::path file;    // the scene file, absolute; empty for a built-in scene
};

// Every file the scene reads, each named by its key ("mesh.0.material.texture"): the scene file,
// mesh files, image textures, image parameters (after checkTechniques), decal patterns. The tools
// compare their outputs with these before any work (engine/io/output_files.h); a new kind of scene
// input adds its paths here.
std::vector<RunInput> sceneInputFiles(const Scene& scene);

// Names of the procedural textures the renderer generates itself ("checker", "uv-grid", ...),
// evaluated per fragment as function textures.
const std::vector<std::string>& builtinTextureNames();
bool isFunctionTexture(const std::string& name);
// "baked:NAME" (NAME a function texture): the same pattern baked into a 256x256 sRGB image and
// sampled like an image file (mipmaps, samplers, SAT) -- an image texture that needs no file.
inline constexpr std::string_view kBakedTexturePrefix = "baked:";
bool isBakedTexture(const std::string& name);
// Solid (3D) textures, evaluated per fragment at the object-space point (noise, fbm,
// turbulence, wood, marble; engine/scene/solid_texture.h): no uv, no seams.
const std::vector<std::string>& solidTextureNames();
bool isSolidTexture(const std::string& name);
// A function texture, a baked one or a solid one; any other Material::texture value is an image
// path.
bool isBuiltinTexture(const std::string& name);

// Names of the enums above as scene files spell them ("uv", "planar", ...), in enum order.
const std::vector<std::string>& mappingNames();
const std::vector<std::string>& mappingInverseNames();
const std::vector<std::string>& seamHandlingNames();
const std::string& nameOf(Mapping m);

// Decal::pattern values ("solid", "dome", "box"), Decal::Kind and Decal::Outline names.
const std::vector<std::string>& decalPatternNames();
const std::vector<std::string>& decalKindNames();
const std::vector<std::string>& decalOutlineNames();

// Names accepted for MeshInstance::shape and Material::filter.
const std::vector<std::string>& shapeNames();
const std::vector<std::string>& textureFilterNames();

} // namespace texel
