#pragma once
// Loading an image file as a surface-detail pattern (a [[decal]] `pattern` or the pattern
// technique's, docs/scene.md): one RGBA image whose alpha is the pattern's coverage and whose
// RGB tints it. The rule:
//  - a file with an alpha channel (gray + alpha, RGBA): alpha is that channel, as stored (never
//    sRGB-decoded); RGB is the file's colour (sRGB-decoded for integer files, gray replicated);
//  - a file without one (gray, RGB): alpha is its first channel read as data, value / max
//    (black 0, white 1; not sRGB-decoded, the same reading as a height map, so one gray image is
//    the same field for a pattern and for bump's height); RGB is white.
// The result is linear RGBA float32 (alpha straight, not premultiplied): the CPU traces the
// outline from it, and the GPU stores it as R8G8B8A8_SRGB, whose sampling decodes RGB and
// leaves alpha linear -- exactly the two readings above.
#include "engine/core/image_data.h"

#include <filesystem>

namespace texel {

// InputError (one line naming the file) as loadImage; maxDimension as LoadOptions'.
ImageData loadPatternImage(const std::filesystem::path& path, uint32_t maxDimension = 0);

// The pattern image as stored on the GPU: RGBA8, sRGB-encoded RGB, linear alpha.
ImageData patternTexture(const ImageData& pattern);

} // namespace texel
