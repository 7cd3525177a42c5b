#pragma once
// The function textures texel needs no file for: the lecture's checkerboard carpet ("函数纹理:
// 方格地毯") and a few patterns that make orientation and filtering visible. The forward pass
// evaluates them per fragment, filtered over the pixel footprint
// (shaders/common/function_textures.glsl, CPU mirror engine/reference/mapping_textures.h);
// makeBuiltinTexture bakes the same patterns into an image for tools that want one.
#include "engine/core/image_data.h"

#include <string>

namespace texel {

// Throws InputError for an unknown name (the list is builtinTextureNames() in scene.h).
ImageData makeBuiltinTexture(const std::string& name, uint32_t size = 512);

// Which shader function a material's texture is; Image for anything that is not built in.
// The values are the shader's TEXEL_FN_* constants (function_textures.glsl).
enum class FunctionTexture : int {
    Image = 0,
    Checker = 1,
    Stripes = 2,
    Grid = 3,
    UvGrid = 4,
    White = 5
};
FunctionTexture functionTextureOf(const std::string& texture);

} // namespace texel
