#pragma once
// Reading glTF accessors with every offset checked against its buffer view and buffer (tinygltf
// parses the JSON but does not bound accessors): the loader's one way to the vertex data.
// Internal to engine/mesh's glTF loader.
#include <tiny_gltf.h>

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace texel::gltf {

// Components per element of an accessor type (SCALAR 1 ... MAT4 16), 0 for an unknown type.
int componentsOf(int type);

// The accessor's elements as floats, `components` per element: float as is; normalized integers
// mapped to [0, 1] / [-1, 1] (glTF 2.0 spec 3.11); other integers as their value. InputError
// "FILE: accessor N (WHAT): ..." when it is not `components` wide, has a bad component type,
// reaches past its view or buffer (or its sparse indices/values do), or holds a NaN or infinity.
// Sparse accessors (spec 3.6.2.3) are applied over the base (or zeros without a buffer view).
std::vector<float> readFloats(const tinygltf::Model& model, int accessor, int components,
                              const std::string& file, const std::string& what);

// An index accessor (SCALAR, u8/u16/u32, not normalized, not sparse), each checked < vertexCount.
std::vector<uint32_t> readIndices(const tinygltf::Model& model, int accessor, size_t vertexCount,
                                  const std::string& file, const std::string& what);

// The accessor (range-checked): InputError naming `what` when `index` names none.
const tinygltf::Accessor& accessorAt(const tinygltf::Model& model, int index,
                                     const std::string& file, const std::string& what);

} // namespace texel::gltf
