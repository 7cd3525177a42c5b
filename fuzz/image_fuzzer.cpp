// libFuzzer target: the image loader on its decoded-image path (finishDecodedImage: what
// loadImage does with the decoder's pixels -- the non-finite check and the conversion to the
// caller's type, colour space and channel count).
// Input: 5 header bytes -- width - 1, height - 1 (1..64 each), decoded channels (1..4),
// decoded kind (U8 sRGB, U8 linear, F32 linear), requested options (type, colour space,
// channels 0..4) -- then the pixel bytes, repeated to fill the image (zeros if none).
// Contract: InputError (only for a non-finite F32 texel), or an image of the decoded size with
// the requested type, colour space and channels, every value finite, and the decoded bytes
// unchanged when nothing was asked to change.
#include "engine/io/convert.h"
#include "engine/io/load_image.h"
#include "fuzz/fuzz_contract.h"

#include <cstring>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace texel;
    using namespace texel::fuzz;
    if (size < 5) return 0;
    const uint32_t width = 1 + data[0] % 64, height = 1 + data[1] % 64;
    const uint32_t channels = 1 + data[2] % 4;
    const int kind = data[3] % 3;
    ImageData decoded =
        ImageData::make(width, height, channels, kind == 2 ? PixelType::F32 : PixelType::U8,
                        kind == 0 ? ColorSpace::SRGB : ColorSpace::Linear);
    const uint8_t* pixels = data + 5;
    const size_t pixelBytes = size - 5;
    if (pixelBytes)
        for (size_t i = 0; i < decoded.bytes.size(); ++i)
            decoded.bytes[i] = std::byte(pixels[i % pixelBytes]);

    LoadOptions options;
    options.type = PixelType(data[4] % 3);
    options.colorSpace = (data[4] / 3) % 2 ? ColorSpace::SRGB : ColorSpace::Linear;
    options.channels = (data[4] / 6) % 5;

    bool nonFinite = false;
    if (decoded.type == PixelType::F32)
        for (size_t i = 0; i < size_t(width) * height * channels; ++i)
            nonFinite |= !std::isfinite(decoded.data<float>()[i]);

    const ImageData original = decoded;
    bool threwInputError = true;
    inputErrorOrValid([&] {
        const ImageData out = finishDecodedImage("fuzz.img", decoded, options);
        threwInputError = false;
        require(out.width == width && out.height == height, "size changed");
        require(out.channels == (options.channels ? options.channels : channels),
                "channel count is not the requested one");
        require(out.type == options.type, "pixel type is not the requested one");
        require(out.colorSpace ==
                    (options.type == PixelType::U8 ? options.colorSpace : ColorSpace::Linear),
                "colour space is not the documented one");
        require(out.bytes.size() == out.byteSize(), "byte count disagrees with the size");
        for (uint32_t y = 0; y < height; ++y)
            for (uint32_t x = 0; x < width; ++x)
                for (uint32_t c = 0; c < out.channels; ++c)
                    requireFinite(readLinear(out, x, y, c), "texel value", 1e300);
        if (out.type == original.type && out.colorSpace == original.colorSpace &&
            out.channels == original.channels)
            require(out.bytes == original.bytes, "an image asked for as it is came back changed");
    });
    require(threwInputError == nonFinite,
            nonFinite ? "a non-finite texel was accepted" : "a finite image was refused");
    return 0;
}
