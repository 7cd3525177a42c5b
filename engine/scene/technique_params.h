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
// NumberList: a TOML array of 1 to ParamDecl::maxItems numbers, or of that many 3-vectors
// (ParamDecl::width 3: `[[4, 0, 0], [0, 6, 0]]`), each component in [min, max].
enum class ParamType { Bool, Int, Float, Choice, Image, NumberList };

// What an Image parameter's file holds, which decides how it is loaded and stored
// (engine/render/gpu_scene.cpp): never sRGB-decoded, mip chains averaged as data.
enum class MapKind {
    Height, // gray, one channel, float32: the file's value / max (black 0, white 1)
    Normal, // RGB (A ignored), 8-bit UNORM: a tangent-space normal n * 0.5 + 0.5
    // RGBA, 8-bit sRGB RGB with linear alpha: a surface-detail pattern, alpha its coverage
    // (engine/io/load_pattern.h says how a file without alpha gives one)
    Pattern,
};

// A NumberList's value: its items' components in order, `width` components an item (1 for a
// list of numbers, 3 for a list of 3-vectors, as the scene wrote it).
struct NumberList {
    std::vector<double> values;
    int width = 1;
    size_t items() const { return width > 0 ? values.size() / size_t(width) : 0; }
    bool operator==(const NumberList&) const = default;
};

using ParamValue = std::variant<bool, double, std::string, NumberList>;

// What a live change of a parameter costs (FrameRenderer::apply, docs/architecture.md "Live
// changes"): Value = read in record or a uniform/push constant, next frame; Pipeline = a
// specialization constant or build-time variant, so the draw's pipeline is created during the
// change; Image = a file uploaded (and the images derived from it re-derived).
enum class ParamChange { Value, Pipeline, Image };
// When a mode-dependent parameter is read: another parameter of the same technique has one of
// `values` (as the scene writes them: a choice's name, a number such
// as "0"), or, with `imageFile`, is an image file rather than a built-in alternative.
struct ParamCondition {
    std::string param;
    std::vector<std::string> values;
    bool imageFile = false;
};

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
    // A mode-dependent parameter is read only while every one of these holds; a scene that sets
    // it in another mode is an input error naming the key and the mode that would read it
    // (it would do nothing). Empty: always read.
    std::vector<ParamCondition> readOnlyWhen;
    // For NumberList: components an item (1 or 3) and the most items. Last, so the aggregate
    // initializers of the fields above keep their order.
    int width = 1, maxItems = 1;

    // Declaration helpers: `decl.readWhen("displacement_path", {"tessellation"})`.
    ParamDecl& readWhen(std::string param, std::vector<std::string> values) {
        readOnlyWhen.push_back({std::move(param), std::move(values), false});
        return *this;
    }
    ParamDecl& readWhenImageFile(std::string param) {
        readOnlyWhen.push_back({std::move(param), {}, true});
        return *this;
    }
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

// A list of 1..maxItems items of `width` (1 or 3) numbers, each in [min, max] (a Value change).
ParamDecl numberListParam(std::string name, int width, int maxItems, double min, double max,
                          NumberList value, std::string doc);

// `decl` with change = Pipeline: a number the technique's shaders take as a specialization
// constant (a loop bound, a step count), so changing it live creates a pipeline.
ParamDecl specialized(ParamDecl decl);

// "float in [0, 1], default 0.5" / "one of world, object; default world", followed by
// "; read only when X is a, b" for a mode-dependent parameter.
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
    const NumberList& numbers(const std::string& name) const;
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
    // not take, and a mode-dependent key set in a mode that does not read it
    // (ParamDecl::readOnlyWhen). Image paths are resolved against `baseDir` and must name an
    // existing regular file with a supported image extension (whether it decodes is the upload's to
    // report).
    void check(const std::vector<ParamDecl>& decls, const std::string& technique,
               const std::string& prefix, const std::filesystem::path& baseDir = {});

  private:
    const ParamValue& at(const std::string& name) const;
    std::map<std::string, ParamValue> values_;
    std::map<std::string, std::string> where_;
    // The names setRaw set (not defaults) with where, kept after check: a second check (the
    // frame renderer's) judges their modes as the first did.
    std::map<std::string, std::string> given_;
    std::vector<ParamImage> images_;
};

} // namespace texel
