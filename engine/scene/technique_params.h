#pragma once
// Technique-specific material parameters: each technique declares its own once (name, type,
// range, default, one line of doc) and the scene keeps whatever else a mesh's material held
// as raw values until they are checked against that declaration. So adding a technique adds
// its declaration in its own folder; the scene loader, docs/scene.md and the viewer follow it.
//
//   [mesh.material]
//   technique = "normals"     # the surface technique (default: the scene's `technique`)
//   normal_space = "object"   # a parameter that technique declares
#include <map>
#include <string>
#include <variant>
#include <vector>

namespace texel {

enum class ParamType { Bool, Int, Float, Choice };

using ParamValue = std::variant<bool, double, std::string>;

struct ParamDecl {
    std::string name; // the material key, snake_case
    ParamType type = ParamType::Float;
    ParamValue defaultValue = 0.0;
    double min = -1e30, max = 1e30;   // inclusive, for Int and Float
    std::vector<std::string> choices; // for Choice
    std::string doc;                  // one line
};

// "float in [0, 1], default 0.5" / "one of world, object; default world".
std::string describeParam(const ParamDecl& decl);

// A mesh material's technique parameters. Before checkParams they are what the scene file and
// --set gave (with where each came from, for error messages); after it, every declared
// parameter of the mesh's technique is present and valid.
class TechniqueParams {
  public:
    void setRaw(const std::string& name, ParamValue value, std::string where);
    bool empty() const { return values_.empty(); }
    const std::map<std::string, ParamValue>& values() const { return values_; }

    // Typed access after checkParams; throws texel::Error for a name the technique did not
    // declare (a programming error, not the user's).
    double number(const std::string& name) const;
    int integer(const std::string& name) const { return int(number(name)); }
    bool flag(const std::string& name) const;
    const std::string& choice(const std::string& name) const;

    // Checks every raw value against `decls` and fills in the defaults. `prefix` is the
    // material's dotted key ("mesh.2.material"): errors are one InputError line naming
    // "LOCATION: 'mesh.2.material.KEY'" and what is wrong, including a key the technique does
    // not take.
    void check(const std::vector<ParamDecl>& decls, const std::string& technique,
               const std::string& prefix);

  private:
    const ParamValue& at(const std::string& name) const;
    std::map<std::string, ParamValue> values_;
    std::map<std::string, std::string> where_;
};

} // namespace texel
