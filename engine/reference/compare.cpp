#include "engine/reference/compare.h"

#include "engine/core/error.h"
#include "engine/reference/texel_fetch.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace texel {
namespace {

void checkPair(const ImageData& a, const ImageData& b, const char* what) {
    for (const ImageData* img : {&a, &b})
        if (img->channels < 1 || img->channels > 4 || img->bytes.size() != img->byteSize())
            throw Error(std::string(what) + ": inconsistent image (" + std::to_string(img->width) +
                        "x" + std::to_string(img->height) + "x" + std::to_string(img->channels) +
                        ", " + std::to_string(img->bytes.size()) + " bytes)");
    if (a.width != b.width || a.height != b.height || a.channels != b.channels)
        throw Error(std::string(what) + ": images differ in shape (" + std::to_string(a.width) +
                    "x" + std::to_string(a.height) + "x" + std::to_string(a.channels) + " vs " +
                    std::to_string(b.width) + "x" + std::to_string(b.height) + "x" +
                    std::to_string(b.channels) + ")");
}

// |x - y|, where a NaN on one side only counts as an infinite difference.
double channelDiff(float x, float y) {
    bool nx = std::isnan(x), ny = std::isnan(y);
    if (nx || ny) return nx && ny ? 0.0 : std::numeric_limits<double>::infinity();
    if (x == y) // also equal infinities
        return 0.0;
    return std::abs(static_cast<double>(x) - static_cast<double>(y));
}

} // namespace

ImageDiff compareImages(const ImageData& a, const ImageData& b, double threshold,
                        const ImageData* mask) {
    checkPair(a, b, "compareImages");
    if (mask && (mask->width != a.width || mask->height != a.height || mask->channels < 1 ||
                 mask->bytes.size() != mask->byteSize()))
        throw Error("compareImages: mask is " + std::to_string(mask->width) + "x" +
                    std::to_string(mask->height) + ", images are " + std::to_string(a.width) + "x" +
                    std::to_string(a.height));
    ImageDiff d;
    d.threshold = threshold;
    double sumSq = 0.0;
    uint64_t over = 0;
    bool first = true;
    for (uint32_t y = 0; y < a.height; ++y) {
        for (uint32_t x = 0; x < a.width; ++x) {
            if (mask && !(fetchTexel(*mask, x, y).r > 0.5f)) continue;
            glm::vec4 pa = fetchTexel(a, x, y), pb = fetchTexel(b, x, y);
            double pixelMax = 0.0;
            for (uint32_t c = 0; c < a.channels; ++c) {
                double e = channelDiff(pa[c], pb[c]);
                sumSq += e * e;
                pixelMax = std::max(pixelMax, e);
            }
            if (first || pixelMax > d.maxAbs) {
                d.maxAbs = pixelMax;
                d.worstX = x;
                d.worstY = y;
                first = false;
            }
            if (pixelMax > threshold) ++over;
            ++d.pixelsCompared;
        }
    }
    if (d.pixelsCompared > 0) {
        d.rmse = std::sqrt(sumSq / static_cast<double>(d.pixelsCompared * a.channels));
        d.fractionOver = static_cast<double>(over) / static_cast<double>(d.pixelsCompared);
    }
    d.psnr =
        d.rmse > 0.0 ? 20.0 * std::log10(1.0 / d.rmse) : std::numeric_limits<double>::infinity();
    return d;
}

std::string describe(const ImageDiff& d) {
    char psnr[32];
    if (std::isinf(d.psnr) && d.psnr > 0)
        std::snprintf(psnr, sizeof psnr, "inf (identical)");
    else
        std::snprintf(psnr, sizeof psnr, "%.2f dB", d.psnr);
    char line[256];
    std::snprintf(line, sizeof line,
                  "max |diff| %.6g at (%u, %u), RMSE %.6g, PSNR %s, %.4g%% of %llu pixels over %g",
                  d.maxAbs, d.worstX, d.worstY, d.rmse, psnr, d.fractionOver * 100.0,
                  static_cast<unsigned long long>(d.pixelsCompared), d.threshold);
    return line;
}

ImageData differenceImage(const ImageData& a, const ImageData& b, double gain) {
    checkPair(a, b, "differenceImage");
    ImageData out = ImageData::make(a.width, a.height, 3, PixelType::U8, ColorSpace::Linear);
    uint8_t* px = out.data<uint8_t>();
    bool gray = a.channels <= 2;
    bool alpha = a.channels == 2 || a.channels == 4;
    uint32_t alphaIndex = a.channels - 1;
    for (uint32_t y = 0; y < a.height; ++y) {
        for (uint32_t x = 0; x < a.width; ++x) {
            glm::vec4 pa = fetchTexel(a, x, y), pb = fetchTexel(b, x, y);
            double alphaDiff = alpha ? channelDiff(pa[alphaIndex], pb[alphaIndex]) : 0.0;
            for (uint32_t c = 0; c < 3; ++c) {
                uint32_t src = gray ? 0 : c;
                double e = std::max(channelDiff(pa[src], pb[src]), alphaDiff) * gain;
                double v = std::clamp(e, 0.0, 1.0); // infinite differences saturate
                px[(static_cast<size_t>(y) * a.width + x) * 3 + c] =
                    static_cast<uint8_t>(std::lround(v * 255.0));
            }
        }
    }
    return out;
}

} // namespace texel
