#pragma once
// Reads an X Window Dump (xwd -root) of a 24-bit TrueColor or DirectColor screen into 8-bit
// RGBA, so a test can see the pixels that reached the X server, taken from outside the program.
// The layout is X11's XWDFile.h: a header of 25 big-endian CARD32 fields (header_size first,
// file_version 7), the window name up to header_size, ncolors 12-byte colour entries (CARD32
// pixel, CARD16 red, green, blue, 2 flag bytes), then height rows of bytes_per_line each; each
// pixel 4 bytes in byte_order (xwd writes bits_per_pixel 24 for them), channels by the masks.
// DirectColor (Xvfb's default visual at depth 24) maps each channel's index through the colour
// entries; TrueColor channels are the values themselves.
#include "engine/core/error.h"
#include "engine/core/image_data.h"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

namespace texel::test {

inline ImageData readXwd(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    const std::vector<unsigned char> b((std::istreambuf_iterator<char>(in)), {});
    auto card32 = [&](size_t at) {
        if (at + 4 > b.size()) throw Error(file.string() + ": truncated XWD");
        return uint32_t(b[at]) << 24 | uint32_t(b[at + 1]) << 16 | uint32_t(b[at + 2]) << 8 |
               uint32_t(b[at + 3]);
    };
    const uint32_t headerSize = card32(0), version = card32(4), width = card32(16),
                   height = card32(20), byteOrder = card32(28), bitsPerPixel = card32(44),
                   bytesPerLine = card32(48), visualClass = card32(52), masks[3] = {card32(56),
                                                                                    card32(60),
                                                                                    card32(64)},
                   ncolors = card32(76);
    const bool direct = visualClass == 5;
    const uint32_t bytesPerPixel = bitsPerPixel / 8;
    if (version != 7 || (bitsPerPixel != 24 && bitsPerPixel != 32) ||
        bytesPerLine < width * bytesPerPixel || (visualClass != 4 && !direct))
        throw Error(file.string() + ": not a 24-bit TrueColor or DirectColor XWD (version 7)");
    const size_t pixels = size_t(headerSize) + size_t(ncolors) * 12;
    auto card16 = [&](size_t at) { return uint32_t(b[at]) << 8 | uint32_t(b[at + 1]); };
    if (direct && ncolors < 256) throw Error(file.string() + ": DirectColor without a colour map");
    if (pixels + size_t(bytesPerLine) * height > b.size())
        throw Error(file.string() + ": truncated XWD pixels");
    ImageData out = ImageData::make(width, height, 4, PixelType::U8, ColorSpace::SRGB);
    uint8_t* o = out.data<uint8_t>();
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            const unsigned char* p =
                &b[pixels + size_t(y) * bytesPerLine + size_t(x) * bytesPerPixel];
            uint32_t v = 0;
            for (uint32_t i = 0; i < bytesPerPixel; ++i) // LSBFirst (0) or MSBFirst
                v |= uint32_t(p[byteOrder == 0 ? i : bytesPerPixel - 1 - i]) << (8 * i);
            for (int c = 0; c < 3; ++c) {
                uint32_t m = masks[c], shift = 0;
                while (m && !(m & 1))
                    m >>= 1, ++shift;
                const uint32_t index = (v >> shift) & m;
                o[(size_t(y) * width + x) * 4 + c] =
                    direct ? uint8_t(card16(size_t(headerSize) + index * 12 + 4 + 2 * c) >> 8)
                           : uint8_t(index * 255 / (m ? m : 1));
            }
            o[(size_t(y) * width + x) * 4 + 3] = 255;
        }
    return out;
}

} // namespace texel::test
