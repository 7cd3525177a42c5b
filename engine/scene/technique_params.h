#pragma once
// Technique-specific material parameters: each technique declares its own once (name, type,
// range, default, one line of doc) and the scene keeps whatever else a mesh's material held
// as raw values until they are checked against that declaration. So adding a technique adds
// its declaration in its own folder; the scene loader, docs/scene.md and the viewer follow it.
//
//   [mesh.material]
//   technique = "normals"     # the surface technique (default: the scene's `technique`)
//   normal_space = "object"   # a parameter that technique declares
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <variant>
#include <vector>

namespace texel {

// Image: a path to an image file (relative paths are resolved against the scene's folder), or
// one of `choices`, the technique's built-in alternatives (e.g. a height function).
enum class ParamType { Bool, Int, Float, Choice, Image };

// What an Image parameter's file holds, which decides how it is loaded and stored
// (engine/render/gpu_scene.cpp): never sRGB-decoded, mip chains averaged as data.
enum class MapKind {
    Height, // gray, one channel, float32: the file's value / max (black 0, white 1)
    Normal, // RGB (A ignored), 8-bit UNORM: a tangent-space normal n * 0.5 + 0.5
    // RGBA, 8-bit sRGB RGB with linear alpha: a surface-detail pattern, alpha its coverage
    // (engine/io/load_pattern.h says how a file without alpha gives one)
    Pattern,
};

using ParamValue = std::variant<bool, double, std::string>;

// What a live change of a parameter costs (FrameRenderer::apply, docs/architecture.md "Live
// changes"): Value = read in record or a uniform/push constant, next frame; Pipeline = a
// specialization constant or build-time variant, so the draw's pipeline is created during the
// change; Image = a file uploaded (and the images derived from it re-derived).
enum class ParamChange { Value, Pipeline, Image };

struct ParamDecl {
    std::string name; // the material key, snake_case
    ParamType type = ParamType::Float;
    ParamValue defaultValue = 0.0;
    double min = -1e30, max = 1e30;    // inclusive, for Int and Float
    std::vector<std::string> choices;  // for Choice; for Image, its built-in alternatives
    std::string doc;                   // one line
    MapKind mapKind = MapKind::Height; // for Image
    // The builders set it from the type (numbers Value; bools and choices Pipeline; images
    // Image); a technique whose number is a specialization constant says so with specialized().
    ParamChange change = ParamChange::Value;
};

// One declaration a call, for the techniques' lists (passes/*/..._technique.cpp).
ParamDecl numberParam(std::string name, double min, double max, double value, std::string doc);
ParamDecl integerParam(std::string name, int min, int max, int value, std::string doc);
ParamDecl boolParam(std::string name, bool value, std::string doc);
// The default is the first choice.
ParamDecl choiceParam(std::string name, std::vector<std::string> choices, std::string doc);
// A file of `kind`, or one of `builtins` (the default is the first).
ParamDecl imageParam(std::string name, MapKind kind, std::vector<std::string> builtins,
                     std::string doc);

// `decl` with change = Pipeline: a number the technique's shaders take as a specialization
// constant (a loop bound, a step count), so changing it live creates a pipeline.
ParamDecl specialized(ParamDecl decl);

// "float in [0, 1], default 0.5" / "one of world, object; default world".
std::string describeParam(const ParamDecl& decl);

// What is wrong with the image file `path` names (missing, not a regular file, not an image
// extension), or empty; whether it decodes is the loader's to report. The [[decal]] reader
// checks its `pattern` files with it too.
std::string imageFileProblem(const std::filesystem::path& path);

// An Image parameter whose value is a file (not a built-in choice), after check().
struct ParamImage {
    std::string param;
    std::filesystem::path path; // absolute
    MapKind kind = MapKind::Height;
};

// A mesh material's technique parameters. Before checkParams they are what the scene file and
// --set gave (with where each came from, for error messages); after it, every declared
// parameter of the mesh's technique is present and valid.
class TechniqueParams {
  public:
    void setRaw(const std::string& name, ParamValue value, std::string where);
    bool empty() const { return values_.empty(); }
    const std::map<std::string, ParamValue>& values() const { return values_; }
    // The names the scene file or --set gave (setRaw), not the defaults check() filled in: what
    // sceneToToml writes back, so a live change re-checks exactly what the user wrote.
    bool given(const std::string& name) const { return given_.count(name) != 0; }

    // Typed access after checkParams; throws texel::Error for a name the technique did not
    // declare (a programming error, not the user's).
    double number(const std::string& name) const;
    int integer(const std::string& name) const { return int(number(name)); }
    bool flag(const std::string& name) const;
    const std::string& choice(const std::string& name) const;
    // The position of choice(name) in `choices` (a technique's list, in its shader's order);
    // texel::Error when it is not there (the declaration and the list disagree).
    int choiceIndex(const std::string& name, const std::vector<std::string>& choices) const;
    // For an Image parameter: true when its value is a file path (then choice() is the path).
    bool isImage(const std::string& name) const;
    // Every Image parameter whose value is a file, for the upload.
    const std::vector<ParamImage>& images() const { return images_; }

    // Checks every raw value against `decls` and fills in the defaults. `prefix` is the
    // material's dotted key ("mesh.2.material"): errors are one InputError line naming
    // "LOCATION: 'mesh.2.material.KEY'" and what is wrong, including a key the technique does
    // not take. Image paths are resolved against `baseDir` and must name an existing regular
    // file with a supported image extension (whether it decodes is the upload's to report).
    void check(const std::vector<ParamDecl>& decls, const std::string& technique,
               const std::string& prefix, const std::filesystem::path& baseDir = {});

  private:
    const ParamValue& at(const std::string& name) const;
    std::map<std::string, ParamValue> values_;
    std::map<std::string, std::string> where_;
    std::set<std::string> given_;
    std::vector<ParamImage> images_;
};

} // namespace texel
