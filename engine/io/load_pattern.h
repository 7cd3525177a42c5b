#pragma once
// Loading an image file as a surface-detail pattern (a [[decal]] `pattern` or the pattern
// technique's, docs/scene.md): one RGBA image whose alpha is the pattern's coverage and whose
// RGB tints it. The rule:
//  - a file with an alpha channel (gray + alpha, RGBA): alpha is that channel, as stored (never
//    sRGB-decoded); RGB is the file's colour (sRGB-decoded for integer files, gray replicated);
//  - a file without one (gray, RGB): alpha is its first channel read as data, value / max
//    (black 0, white 1; not sRGB-decoded, the same reading as a height map, so one gray image is
//    the same field for a pattern and for bump's height); RGB is white.
// The result is RGBA8 as the GPU stores it, R8G8B8A8_SRGB (alpha straight, not premultiplied),
// whose sampling decodes RGB and leaves alpha linear -- exactly the two readings above; the CPU
// traces a decal's outline from the same alpha bytes (byte / 255), so it outlines what is drawn.
// The file is decoded once, straight to 8 bits (an 8-bit file's bytes as stored), so a 16384^2
// pattern costs what a texture of that size does: 1 GiB, not the 5 GiB of a float copy.
#include "engine/core/image_data.h"

#include <filesystem>

namespace texel {

// InputError (one line naming the file) as loadImage; maxDimension as LoadOptions'.
ImageData loadPatternImage(const std::filesystem::path& path, uint32_t maxDimension = 0);

} // namespace texel
