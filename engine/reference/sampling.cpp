#include "engine/reference/sampling.h"

#include "engine/reference/texel_fetch.h"

#include <algorithm>
#include <cmath>

namespace texel {
namespace {

int positiveMod(int a, int b) {
    int m = a % b;
    return m < 0 ? m + b : m;
}

glm::vec4 fetchWrapped(const ImageData& image, int i, int j, Wrap wrap) {
    int x = wrapCoordinate(i, static_cast<int>(image.width), wrap);
    int y = wrapCoordinate(j, static_cast<int>(image.height), wrap);
    return fetchTexel(image, static_cast<uint32_t>(x), static_cast<uint32_t>(y));
}

// floor() of a huge or non-finite coordinate does not fit an int; clamp it well outside any
// image so every wrap mode still yields a valid texel.
int floorToInt(float x) {
    if (!std::isfinite(x)) return 0;
    return static_cast<int>(std::clamp(std::floor(x), -1.0e9f, 1.0e9f));
}

} // namespace

int wrapCoordinate(int i, int size, Wrap wrap) {
    switch (wrap) {
    case Wrap::Repeat:
        return positiveMod(i, size);
    case Wrap::ClampToEdge:
        return std::clamp(i, 0, size - 1);
    case Wrap::MirroredRepeat: {
        int n = positiveMod(i, 2 * size) - size;
        int mirrored = n >= 0 ? n : -(1 + n);
        return (size - 1) - mirrored;
    }
    }
    return 0;
}

glm::vec4 sampleNearest(const ImageData& image, glm::vec2 uv, Wrap wrap) {
    requireLinearImage(image, "sampleNearest");
    float u = uv.x * static_cast<float>(image.width), v = uv.y * static_cast<float>(image.height);
    return fetchWrapped(image, floorToInt(u), floorToInt(v), wrap);
}

glm::vec4 sampleBilinear(const ImageData& image, glm::vec2 uv, Wrap wrap) {
    requireLinearImage(image, "sampleBilinear");
    float u = uv.x * static_cast<float>(image.width) - 0.5f;
    float v = uv.y * static_cast<float>(image.height) - 0.5f;
    int i0 = floorToInt(u), j0 = floorToInt(v);
    float alpha = std::isfinite(u) ? u - std::floor(u) : 0.0f;
    float beta = std::isfinite(v) ? v - std::floor(v) : 0.0f;
    glm::vec4 t00 = fetchWrapped(image, i0, j0, wrap), t10 = fetchWrapped(image, i0 + 1, j0, wrap);
    glm::vec4 t01 = fetchWrapped(image, i0, j0 + 1, wrap),
              t11 = fetchWrapped(image, i0 + 1, j0 + 1, wrap);
    // Written as weighted sums (not nested mix) so that texel centres return texels exactly.
    return (1.0f - alpha) * (1.0f - beta) * t00 + alpha * (1.0f - beta) * t10 +
           (1.0f - alpha) * beta * t01 + alpha * beta * t11;
}

} // namespace texel
