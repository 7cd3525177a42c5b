#pragma once
// Loading image files (PNG, JPEG, BMP, TIFF, OpenEXR incl. DWAB, Radiance HDR) into ImageData.
//
// How values are interpreted (see also engine/io/convert.h):
//  - Integer files (8/16-bit PNG, JPEG, BMP, TIFF) hold encoded values. Whether they are
//    sRGB-encoded is LoadOptions::fileIsSRGB, which defaults to (colorSpace == SRGB):
//    a color map is sRGB, a height/normal map is raw data.
//  - Float files (EXR, HDR, float TIFF) always hold linear values.
//  - Result for type U8: colorSpace as requested. When the file is 8-bit and its encoding matches
//    colorSpace (the usual case) the bytes are the file's bytes, unchanged. Otherwise values are
//    decoded to linear and re-encoded (float files: clamped to [0,1], sRGB-encoded for SRGB).
//  - Result for F16/F32: always linear light, colorSpace = Linear. sRGB-encoded integer files are
//    linearized with the exact sRGB EOTF; linear integer files give value / max (e.g. / 255).
// Alpha is never sRGB-decoded, nor premultiplied. Pixels come as stored: EXIF orientation is
// not applied, and float values are not clamped (lossy DWAB EXRs hold slightly negative ones).
#include "engine/core/image_data.h"

#include <filesystem>
#include <functional>
#include <optional>
#include <utility>

namespace texel {

struct LoadOptions {
    PixelType type = PixelType::U8;
    // What the map is: SRGB = a color map, Linear = data (height, normal, mask, HDR).
    ColorSpace colorSpace = ColorSpace::SRGB;
    // Overrides whether the file's integer values are sRGB-encoded; unset = (colorSpace == SRGB).
    std::optional<bool> fileIsSRGB;
    // 0 keeps the file's channel count; 1-4 converts (gray -> RGB, alpha = 1, extra dropped).
    uint32_t channels = 0;
    // 0 = no limit; otherwise width or height above it is an InputError (e.g. the device limit).
    uint32_t maxDimension = 0;
    // Called with the header's size before any pixel memory is allocated, to refuse (throw) a
    // size the caller cannot use, e.g. mip-layout's layout that would pass the limit per side.
    std::function<void(uint32_t width, uint32_t height)> checkSize;
};

// The width and height an image file's header states, read without its texels (by the reader
// of its extension only); nothing when the file is missing or the header unreadable -- loadImage
// says why when the file is loaded. For planning what its upload will need.
std::optional<std::pair<uint32_t, uint32_t>> imageSize(const std::filesystem::path& path);
// The channel count the header states (what loadImage with channels 0 returns, at most 4), as
// imageSize; for choosing how to read a file before its texels are decoded.
std::optional<uint32_t> imageChannels(const std::filesystem::path& path);

// Throws InputError (one line naming the file) for a missing, unreadable, corrupt, empty,
// unsupported or too large file, or one whose contents are not of its extension's format.
ImageData loadImage(const std::filesystem::path& path, const LoadOptions& options = {});

// The part of loadImage after the decoder, for an image already in memory: `decoded` holds what
// a file held -- U8 in the file's encoding (colorSpace says which), or F32 linear, 1-4
// channels. Non-finite float texels are an InputError naming `path` and the texel; the result
// is converted as `options` asks (maxDimension is the header check's, not applied here).
// loadImage ends with it; the image fuzz target (fuzz/) and tests drive it without a file.
ImageData finishDecodedImage(const std::filesystem::path& path, ImageData decoded,
                             const LoadOptions& options);

// Shorthands for the common cases.
inline ImageData loadColorMap(const std::filesystem::path& path, PixelType type = PixelType::U8) {
    return loadImage(path, LoadOptions{type, ColorSpace::SRGB});
}
inline ImageData loadDataMap(const std::filesystem::path& path, PixelType type = PixelType::U8) {
    return loadImage(path, LoadOptions{type, ColorSpace::Linear});
}

// True for the extensions loadImage accepts (.png .jpg .jpeg .bmp .tif .tiff .exr .hdr).
bool isSupportedImageExtension(const std::filesystem::path& path);

// The one OpenImageIO reader loadImage opens `path` with, chosen by its extension ("png",
// "jpeg", "bmp", "tiff", "openexr", "hdr"), or nullptr for an unsupported one. No other reader
// is tried: a file whose contents are of another format is an InputError saying which.
const char* imageReaderName(const std::filesystem::path& path);

} // namespace texel
