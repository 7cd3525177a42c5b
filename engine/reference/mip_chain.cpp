#include "engine/reference/mip_chain.h"

#include "engine/core/error.h"
#include "engine/reference/texel_fetch.h"

#include <algorithm>
#include <cmath>

namespace texel {
namespace {

// Weights of the source texels covered by destination texel d when n texels shrink to m.
struct Tap {
    uint32_t index;
    double weight;
};

std::vector<std::vector<Tap>> boxTaps(uint32_t n, uint32_t m) {
    std::vector<std::vector<Tap>> taps(m);
    double scale = static_cast<double>(n) / m;
    for (uint32_t d = 0; d < m; ++d) {
        double lo = d * scale, hi = (d + 1) * scale;
        for (uint32_t s = static_cast<uint32_t>(std::floor(lo)); s < n && s < hi; ++s) {
            double overlap = std::min(hi, s + 1.0) - std::max(lo, static_cast<double>(s));
            if (overlap > 1e-12)
                taps[d].push_back({s, overlap / scale});
        }
    }
    return taps;
}

ImageData downsample(const ImageData& src) {
    uint32_t w = std::max(1u, src.width / 2), h = std::max(1u, src.height / 2);
    uint32_t c = src.channels;
    ImageData dst = ImageData::make(w, h, c, PixelType::F32, ColorSpace::Linear);
    auto tx = boxTaps(src.width, w), ty = boxTaps(src.height, h);
    const float* in = src.data<float>();
    float* out = dst.data<float>();
    for (uint32_t y = 0; y < h; ++y) {
        for (uint32_t x = 0; x < w; ++x) {
            double sum[4] = {0, 0, 0, 0};
            for (const Tap& ry : ty[y])
                for (const Tap& rx : tx[x]) {
                    double wgt = ry.weight * rx.weight;
                    const float* p = in + (static_cast<size_t>(ry.index) * src.width + rx.index) * c;
                    for (uint32_t k = 0; k < c; ++k)
                        sum[k] += wgt * p[k];
                }
            for (uint32_t k = 0; k < c; ++k)
                out[(static_cast<size_t>(y) * w + x) * c + k] = static_cast<float>(sum[k]);
        }
    }
    return dst;
}

} // namespace

uint32_t mipLevelCount(uint32_t width, uint32_t height) {
    uint32_t size = std::max(width, height), levels = 1;
    while (size > 1) {
        size /= 2;
        ++levels;
    }
    return levels;
}

MipChain buildMipChain(const ImageData& image) {
    requireLinearImage(image, "buildMipChain");
    MipChain chain;
    ImageData base = ImageData::make(image.width, image.height, image.channels, PixelType::F32, ColorSpace::Linear);
    float* out = base.data<float>();
    for (uint32_t y = 0; y < image.height; ++y)
        for (uint32_t x = 0; x < image.width; ++x) {
            glm::vec4 t = fetchTexel(image, x, y);
            for (uint32_t k = 0; k < image.channels; ++k)
                out[(static_cast<size_t>(y) * image.width + x) * image.channels + k] = t[k];
        }
    chain.levels.push_back(std::move(base));
    uint32_t count = mipLevelCount(image.width, image.height);
    while (chain.levels.size() < count)
        chain.levels.push_back(downsample(chain.levels.back()));
    return chain;
}

glm::vec4 sampleTrilinear(const MipChain& chain, glm::vec2 uv, float lod, Wrap wrap) {
    if (chain.levels.empty())
        throw Error("sampleTrilinear: empty mip chain");
    float last = static_cast<float>(chain.levelCount() - 1);
    float l = std::isnan(lod) ? 0.0f : std::clamp(lod, 0.0f, last);
    uint32_t d = static_cast<uint32_t>(std::floor(l));
    float delta = l - static_cast<float>(d);
    glm::vec4 lo = sampleBilinear(chain.levels[d], uv, wrap);
    if (delta == 0.0f || d + 1 >= chain.levelCount())
        return lo;
    glm::vec4 hi = sampleBilinear(chain.levels[d + 1], uv, wrap);
    return (1.0f - delta) * lo + delta * hi;
}

} // namespace texel
