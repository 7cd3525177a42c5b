#pragma once
// glTF images (PNG or JPEG, glTF 2.0 spec 3.8.2) decoded from the bytes tinygltf hands over --
// a file it read, a buffer view of a .glb, a data: URI -- through OpenImageIO reading from
// memory, never through tinygltf's bundled decoder. Internal to engine/mesh's glTF loader.
#include "engine/core/image_data.h"

#include <string>
#include <vector>

namespace texel::gltf {

// RGBA, 8 bits per channel, the file's bytes (labelled sRGB: for a base colour they are; a
// normal map's user relabels them as data). 16-bit files are reduced to 8 bits. InputError
// "LABEL: ..." for an empty, unknown-format, corrupt or oversized image.
ImageData decodeImage(const std::vector<unsigned char>& bytes, const std::string& label);

} // namespace texel::gltf
