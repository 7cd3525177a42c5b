#pragma once
// The types of a glTF file's JSON, checked against the glTF 2.0 schema before tinygltf reads it:
// tinygltf 2.7 skips a property of the wrong type (a string "scale", an array where an object
// belongs, a negative index) and loads the rest with defaults, which would draw something other
// than the file says. Checked: every property texel reads or that names another object, and
// that every `extensions` value is an object. Internal to engine/mesh's glTF loader.
#include <string>

namespace texel::gltf {

// The JSON text of a .gltf, or of a .glb's JSON chunk (the chunk lengths checked against the
// file); InputError "FILE: ..." for a .glb whose header or chunks lie.
std::string jsonOf(const std::string& bytes, const std::string& file);

// InputError "FILE: 'materials[0].normalTexture.scale' must be a number, got string".
void checkSchema(const std::string& json, const std::string& file);

} // namespace texel::gltf
