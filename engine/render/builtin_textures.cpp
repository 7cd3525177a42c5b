#include "engine/render/builtin_textures.h"

#include "engine/core/error.h"

#include <array>
#include <cmath>
#include <functional>

namespace texel {
namespace {

using Rgb = std::array<uint8_t, 3>;

ImageData fill(uint32_t size,
               const std::function<Rgb(float u, float v, uint32_t x, uint32_t y)>& f) {
    ImageData img = ImageData::make(size, size, 4, PixelType::U8, ColorSpace::SRGB);
    uint8_t* p = img.data<uint8_t>();
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x, p += 4) {
            // Texel centres: u = (x + 0.5) / size, v grows with the row index (Vulkan's t).
            Rgb c = f((x + 0.5f) / size, (y + 0.5f) / size, x, y);
            p[0] = c[0], p[1] = c[1], p[2] = c[2], p[3] = 255;
        }
    return img;
}

} // namespace

ImageData makeBuiltinTexture(const std::string& name, uint32_t size) {
    if (name == "white")
        return fill(size, [](float, float, uint32_t, uint32_t) { return Rgb{255, 255, 255}; });
    if (name == "checker") {
        // 8x8 squares: the lecture's "方格地毯".
        const uint32_t cell = size / 8;
        return fill(size, [cell](float, float, uint32_t x, uint32_t y) {
            return ((x / cell + y / cell) % 2) ? Rgb{40, 40, 40} : Rgb{230, 230, 230};
        });
    }
    if (name == "stripes") {
        const uint32_t cell = size / 16;
        return fill(size, [cell](float, float, uint32_t x, uint32_t) {
            return (x / cell) % 2 ? Rgb{200, 60, 40} : Rgb{240, 210, 120};
        });
    }
    if (name == "uv-grid") {
        // Red grows with u, green with v, blue marks the u < 0.5 half; white grid lines every
        // 1/8 and a dark cross in the first cell make mirroring and seams obvious.
        const uint32_t cell = size / 8;
        return fill(size, [cell, size](float u, float v, uint32_t x, uint32_t y) {
            if (x % cell < 3 || y % cell < 3) return Rgb{255, 255, 255};
            if (x < cell && y < cell && (x > y ? x - y : y - x) < 4) return Rgb{0, 0, 0};
            (void)size;
            return Rgb{uint8_t(40 + 200 * u), uint8_t(40 + 200 * v), uint8_t(u < 0.5f ? 200 : 60)};
        });
    }
    if (name == "grid") {
        // Thin dark lines every 1/8 on a light ground.
        const uint32_t cell = size / 8;
        return fill(size, [cell](float, float, uint32_t x, uint32_t y) {
            return (x % cell < 2 || y % cell < 2) ? Rgb{30, 30, 30} : Rgb{220, 220, 220};
        });
    }
    throw InputError("unknown built-in texture '" + name +
                     "' (built-in: checker, uv-grid, stripes, white, grid)");
}

FunctionTexture functionTextureOf(const std::string& texture) {
    if (texture == "checker") return FunctionTexture::Checker;
    if (texture == "stripes") return FunctionTexture::Stripes;
    if (texture == "grid") return FunctionTexture::Grid;
    if (texture == "uv-grid") return FunctionTexture::UvGrid;
    if (texture == "white") return FunctionTexture::White;
    return FunctionTexture::Image;
}

} // namespace texel
