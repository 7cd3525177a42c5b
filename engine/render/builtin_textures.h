#pragma once
// The function textures texel can bake without any file: the lecture's checkerboard carpet
// and a few patterns that make orientation and filtering visible. Each is generated as an
// 8-bit sRGB RGBA image (512x512) to be sampled like an image texture.
#include "engine/core/image_data.h"

#include <string>

namespace texel {

// Throws InputError for an unknown name (the list is builtinTextureNames() in scene.h).
ImageData makeBuiltinTexture(const std::string& name, uint32_t size = 512);

} // namespace texel
