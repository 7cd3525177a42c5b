#include "engine/reference/mip_chain.h"

#include "engine/core/error.h"
#include "engine/reference/texel_fetch.h"

#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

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
            if (overlap > 1e-12) taps[d].push_back({s, overlap / scale});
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
                    const float* p =
                        in + (static_cast<size_t>(ry.index) * src.width + rx.index) * c;
                    for (uint32_t k = 0; k < c; ++k)
                        sum[k] += wgt * p[k];
                }
            for (uint32_t k = 0; k < c; ++k)
                out[(static_cast<size_t>(y) * w + x) * c + k] = static_cast<float>(sum[k]);
        }
    }
    return dst;
}

// Lanczos a = 2 stretched by s = n / m: source texel j (centre j + 0.5) gets L((j + 0.5 - c) / s)
// for destination centre c = (d + 0.5) s; indices outside [0, n) clamp to the edge texel.
double lanczos2(double x) {
    x = std::abs(x);
    if (x < 1e-9) return 1.0;
    if (x >= 2.0) return 0.0;
    const double px = std::numbers::pi * x;
    return 2.0 * std::sin(px) * std::sin(px / 2.0) / (px * px);
}

std::vector<std::vector<Tap>> lanczosTaps(uint32_t n, uint32_t m) {
    std::vector<std::vector<Tap>> taps(m);
    const double s = static_cast<double>(n) / m;
    for (uint32_t d = 0; d < m; ++d) {
        const double c = (d + 0.5) * s;
        double sum = 0;
        std::vector<Tap> raw;
        for (int64_t j = static_cast<int64_t>(std::floor(c - 2 * s)) - 1;
             j <= static_cast<int64_t>(c + 2 * s) + 1; ++j) {
            const double w = lanczos2((j + 0.5 - c) / s);
            if (w == 0.0) continue;
            raw.push_back({static_cast<uint32_t>(std::clamp<int64_t>(j, 0, n - 1)), w});
            sum += w;
        }
        for (Tap& t : raw)
            t.weight /= sum;
        taps[d] = std::move(raw);
    }
    return taps;
}

double srgbDecode(double c) {
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
double srgbEncode(double l) {
    return l <= 0.0031308 ? l * 12.92 : 1.055 * std::pow(l, 1 / 2.4) - 0.055;
}

// Stored texel component -> the linear value a filter works on.
double decodeStored(const ImageData& img, size_t i, uint32_t channel) {
    switch (img.type) {
    case PixelType::U8: {
        const double v = img.data<uint8_t>()[i] / 255.0;
        return img.colorSpace == ColorSpace::SRGB && channel < 3 ? srgbDecode(v) : v;
    }
    case PixelType::F16:
        return glm::unpackHalf1x16(img.data<uint16_t>()[i]);
    case PixelType::F32:
        return img.data<float>()[i];
    }
    return 0;
}

void encodeStored(ImageData& img, size_t i, uint32_t channel, double v) {
    switch (img.type) {
    case PixelType::U8: {
        v = std::clamp(v, 0.0, 1.0);
        if (img.colorSpace == ColorSpace::SRGB && channel < 3) v = srgbEncode(v);
        img.data<uint8_t>()[i] = static_cast<uint8_t>(std::lround(v * 255.0));
        break;
    }
    case PixelType::F16:
        img.data<uint16_t>()[i] = glm::packHalf1x16(static_cast<float>(v));
        break;
    case PixelType::F32:
        img.data<float>()[i] = static_cast<float>(v);
        break;
    }
}

ImageData reduceStored(const ImageData& src, MipReduce reduce) {
    const uint32_t w = std::max(1u, src.width / 2), h = std::max(1u, src.height / 2),
                   c = src.channels;
    ImageData dst = ImageData::make(w, h, c, src.type, src.colorSpace);
    const bool lanczos = reduce == MipReduce::Lanczos2;
    auto tx = lanczos ? lanczosTaps(src.width, w) : boxTaps(src.width, w);
    auto ty = lanczos ? lanczosTaps(src.height, h) : boxTaps(src.height, h);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x)
            for (uint32_t k = 0; k < c; ++k) {
                double acc = reduce == MipReduce::Min   ? INFINITY
                             : reduce == MipReduce::Max ? -INFINITY
                                                        : 0.0;
                for (const Tap& ry : ty[y])
                    for (const Tap& rx : tx[x]) {
                        const double v = decodeStored(
                            src, (static_cast<size_t>(ry.index) * src.width + rx.index) * c + k, k);
                        if (reduce == MipReduce::Min)
                            acc = std::min(acc, v);
                        else if (reduce == MipReduce::Max)
                            acc = std::max(acc, v);
                        else
                            acc += ry.weight * rx.weight * v;
                    }
                encodeStored(dst, (static_cast<size_t>(y) * w + x) * c + k, k, acc);
            }
    return dst;
}

} // namespace

std::vector<ImageData> buildStoredMipChain(const ImageData& level0, MipReduce reduce) {
    if (level0.empty() || level0.channels < 1 || level0.channels > 4 ||
        level0.bytes.size() != level0.byteSize())
        throw Error("buildStoredMipChain: empty or inconsistent image");
    std::vector<ImageData> levels{level0};
    const uint32_t count = mipLevelCount(level0.width, level0.height);
    while (levels.size() < count)
        levels.push_back(reduceStored(levels.back(), reduce));
    return levels;
}

ImageData reduceStoredLevel(const ImageData& level, MipReduce reduce) {
    if (level.empty() || level.channels < 1 || level.channels > 4 ||
        level.bytes.size() != level.byteSize())
        throw Error("reduceStoredLevel: empty or inconsistent image");
    return reduceStored(level, reduce);
}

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
    ImageData base = ImageData::make(image.width, image.height, image.channels, PixelType::F32,
                                     ColorSpace::Linear);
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
    if (chain.levels.empty()) throw Error("sampleTrilinear: empty mip chain");
    float last = static_cast<float>(chain.levelCount() - 1);
    float l = std::isnan(lod) ? 0.0f : std::clamp(lod, 0.0f, last);
    uint32_t d = static_cast<uint32_t>(std::floor(l));
    float delta = l - static_cast<float>(d);
    glm::vec4 lo = sampleBilinear(chain.levels[d], uv, wrap);
    if (delta == 0.0f || d + 1 >= chain.levelCount()) return lo;
    glm::vec4 hi = sampleBilinear(chain.levels[d + 1], uv, wrap);
    return (1.0f - delta) * lo + delta * hi;
}

} // namespace texel
