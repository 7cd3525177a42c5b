#pragma once
// --set KEY=VALUE overrides, applied to the parsed TOML tree before it is converted so that
// overridden values go through exactly the same strict checks as values from the file.
//
// KEY is a dotted path: "camera.fov", "output.width", "technique", "light.0.intensity"
// (array elements by index; index == size appends a new element). "material.KEY" is a
// shorthand that sets KEY on every mesh's material. VALUE is parsed as a TOML value
// ("40", "[0,1,4]", "\"checker\"", "true"); text that is not valid TOML is taken as a string.
#include <toml++/toml.h>

#include <string>
#include <vector>

namespace texel {

// Applies each override in order (later ones win). Nodes it inserts carry the override text
// ("--set camera.fov=abc") as their source, so later errors point at the override.
// Throws InputError for a malformed override or a path that cannot be followed.
void applyOverrides(toml::table& root, const std::vector<std::string>& overrides);

} // namespace texel
