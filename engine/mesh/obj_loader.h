#pragma once
// Wavefront OBJ loading (through tinyobjloader) into a texel Mesh.
//  - Polygons are triangulated; all groups/objects are merged into one mesh; materials ignored.
//  - UVs: `vt` coordinates are flipped to Vulkan's convention, uv = (s, 1 - t), because OBJ puts
//    t = 0 at the bottom of the image and Vulkan puts v = 0 at the top row. hasUVs is true only
//    if every face corner has a vt.
//  - Normals: the file's `vn` where given; corners without one get area-weighted smooth normals.
//  - Tangents: computed from the UVs when the mesh has UVs (see computeTangents).
//  - Vertices are shared between corners with the same position/normal/uv indices.
#include "engine/mesh/mesh.h"

#include <filesystem>
#include <string>

namespace texel {

// Throws InputError (one line naming the file) for a missing, unreadable or corrupt file,
// out-of-range indices, or a file without triangles.
Mesh loadObj(const std::filesystem::path& path);

// The same from OBJ text already in memory (loadObj reads the file and calls it); `path` names
// it in messages and is not opened. Materials are ignored, so no other file is read either.
Mesh loadObjText(const std::filesystem::path& path, const std::string& text);

} // namespace texel
