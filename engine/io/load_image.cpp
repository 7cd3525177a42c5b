#include "engine/io/load_image.h"
#include "engine/io/quiet_stderr.h"

#include "engine/core/error.h"
#include "engine/core/input_file.h"
#include "engine/io/color.h"
#include "engine/io/convert.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <new>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace texel {
namespace {

namespace fs = std::filesystem;

std::string lowerExtension(const fs::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    return ext;
}

// OIIO error strings can span lines; our messages are one line.
std::string oneLine(std::string s) {
    std::replace(s.begin(), s.end(), '\n', ' ');
    while (!s.empty() && s.back() == ' ')
        s.pop_back();
    return s.empty() ? "unknown error" : s;
}

[[noreturn]] void fail(const fs::path& path, const std::string& problem) {
    throw InputError(path.string() + ": " + problem);
}

// The formats texel reads: OpenImageIO's reader name, a name for messages, the extensions that
// select it and the file signatures that identify it (TIFF: little/big endian, classic/BigTIFF;
// Radiance: "#?RADIANCE" or "#?RGBE", both "#?").
struct FileFormat {
    const char* reader;
    const char* label;
    std::vector<std::string_view> extensions, signatures;
};

const std::vector<FileFormat>& fileFormats() {
    using namespace std::string_view_literals;
    static const std::vector<FileFormat> formats = {
        {"png", "PNG", {".png"}, {"\x89PNG\r\n\x1a\n"sv}},
        {"jpeg", "JPEG", {".jpg", ".jpeg"}, {"\xff\xd8\xff"sv}},
        {"bmp", "BMP", {".bmp"}, {"BM"sv}},
        {"tiff", "TIFF", {".tif", ".tiff"}, {"II*\0"sv, "MM\0*"sv, "II+\0"sv, "MM\0+"sv}},
        {"openexr", "OpenEXR", {".exr"}, {"\x76\x2f\x31\x01"sv}},
        {"hdr", "Radiance HDR", {".hdr"}, {"#?"sv}},
    };
    return formats;
}

const FileFormat* formatOfExtension(const fs::path& path) {
    const std::string ext = lowerExtension(path);
    for (const FileFormat& f : fileFormats())
        for (std::string_view e : f.extensions)
            if (ext == e) return &f;
    return nullptr;
}

// The format whose signature the file starts with, if any: for a clear message when the
// extension's reader refuses a file of another format.
const FileFormat* formatOfContents(const fs::path& path) {
    char head[16] = {};
    std::ifstream in(path, std::ios::binary);
    in.read(head, sizeof head);
    const std::string_view bytes(head, size_t(std::max<std::streamsize>(in.gcount(), 0)));
    for (const FileFormat& f : fileFormats())
        for (std::string_view sig : f.signatures)
            if (bytes.substr(0, sig.size()) == sig) return &f;
    return nullptr;
}

ImageData decode(const fs::path& path, const LoadOptions& options);

} // namespace

bool isSupportedImageExtension(const fs::path& path) {
    return formatOfExtension(path) != nullptr;
}

const char* imageReaderName(const fs::path& path) {
    const FileFormat* f = formatOfExtension(path);
    return f ? f->reader : nullptr;
}

namespace {

// The header by the extension's reader only, without the texels; nothing when unreadable.
std::optional<OIIO::ImageSpec> imageHeader(const fs::path& path) {
    const FileFormat* format = formatOfExtension(path);
    std::error_code ec;
    if (!format || !fs::is_regular_file(path, ec)) return std::nullopt;
    QuietStderr quiet;
    auto in = OIIO::ImageInput::create(format->reader);
    OIIO::ImageSpec spec;
    if (!in || !in->open(path.string(), spec)) return std::nullopt;
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) return std::nullopt;
    return spec;
}

} // namespace

std::optional<std::pair<uint32_t, uint32_t>> imageSize(const fs::path& path) {
    const auto spec = imageHeader(path);
    if (!spec) return std::nullopt;
    return std::pair{uint32_t(spec->width), uint32_t(spec->height)};
}

std::optional<uint32_t> imageChannels(const fs::path& path) {
    const auto spec = imageHeader(path);
    if (!spec) return std::nullopt;
    return uint32_t(std::min(spec->nchannels, 4));
}

ImageData loadImage(const fs::path& path, const LoadOptions& options) {
    checkInputFile(path, "an image file", kMaxImageFileBytes);
    try {
        return decode(path, options);
    } catch (const std::bad_alloc&) {
        throw Error(path.string() + ": out of memory while loading an image file");
    }
}

namespace {

ImageData decode(const fs::path& path, const LoadOptions& options) {
    const FileFormat* format = formatOfExtension(path);
    if (!format)
        fail(path, "unsupported image format '" + path.extension().string() +
                       "' (supported: .png .jpg .jpeg .bmp .tif .tiff .exr .hdr)");
    if (options.channels > 4)
        throw Error("loadImage: " + std::to_string(options.channels) +
                    " channels requested (expected 0-4)");

    // Alpha comes back as stored: OIIO would otherwise premultiply PNG/TIFF color by alpha.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    QuietStderr quiet; // the decoder's own messages; ours below name the file and the cause
    // Only the extension's reader is tried. ImageInput::open(filename) would, once that reader
    // refuses the file, try every other reader OpenImageIO has (LibRaw's among them, which
    // allocates and clears megabytes per attempt) -- slow on every corrupt file, and it would
    // load a file whose contents and extension disagree as whatever it turned out to be.
    // Created by reader name, ImageInput::create opens nothing and tries nothing else.
    auto in = OIIO::ImageInput::create(format->reader);
    if (!in)
        fail(path, std::string("no ") + format->label + " reader: " + oneLine(OIIO::geterror()));
    OIIO::ImageSpec opened;
    if (!in->open(path.string(), opened, config)) {
        const std::string why = oneLine(in->geterror());
        const FileFormat* actual = formatOfContents(path);
        if (actual && actual != format)
            fail(path, std::string("its contents are ") + actual->label + ", but its extension '" +
                           path.extension().string() + "' says " + format->label +
                           ": rename it to " + std::string(actual->extensions[0]));
        fail(path, "unreadable or corrupt image: " + why);
    }

    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        fail(path, "image has zero size (" + std::to_string(spec.width) + "x" +
                       std::to_string(spec.height) + ", " + std::to_string(spec.nchannels) +
                       " channels)");
    if (spec.depth > 1) fail(path, "volume images are not supported");
    if (options.maxDimension && (static_cast<uint32_t>(spec.width) > options.maxDimension ||
                                 static_cast<uint32_t>(spec.height) > options.maxDimension))
        fail(path, std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                       " exceeds the device limit of " + std::to_string(options.maxDimension));
    // Before any pixel memory is allocated: the header's claim is bounded, not trusted.
    if (static_cast<uint32_t>(spec.width) > kMaxImageDimension ||
        static_cast<uint32_t>(spec.height) > kMaxImageDimension)
        fail(path, std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                       " exceeds texel's limit of " + std::to_string(kMaxImageDimension) +
                       " texels per side");
    if (options.checkSize) options.checkSize(uint32_t(spec.width), uint32_t(spec.height));

    // Extra channels beyond RGBA are not read at all.
    uint32_t fileChannels = static_cast<uint32_t>(std::min(spec.nchannels, 4));
    bool isFloatFile = spec.format.basetype == OIIO::TypeDesc::FLOAT ||
                       spec.format.basetype == OIIO::TypeDesc::HALF ||
                       spec.format.basetype == OIIO::TypeDesc::DOUBLE ||
                       format->reader == std::string_view("openexr") ||
                       format->reader == std::string_view("hdr");
    bool srgbFile =
        !isFloatFile && options.fileIsSRGB.value_or(options.colorSpace == ColorSpace::SRGB);
    bool is8bit = spec.format.basetype == OIIO::TypeDesc::UINT8;

    ImageData src;
    if (is8bit) {
        src = ImageData::make(spec.width, spec.height, fileChannels, PixelType::U8,
                              srgbFile ? ColorSpace::SRGB : ColorSpace::Linear);
        if (!in->read_image(0, 0, 0, static_cast<int>(fileChannels), OIIO::TypeDesc::UINT8,
                            src.bytes.data()))
            fail(path, "corrupt or truncated image: " + oneLine(in->geterror()));
    } else {
        // 16-bit integer files come back normalized to [0,1]; float files as they are.
        src = ImageData::make(spec.width, spec.height, fileChannels, PixelType::F32,
                              ColorSpace::Linear);
        if (!in->read_image(0, 0, 0, static_cast<int>(fileChannels), OIIO::TypeDesc::FLOAT,
                            src.bytes.data()))
            fail(path, "corrupt or truncated image: " + oneLine(in->geterror()));
        if (srgbFile) {
            float* v = src.data<float>();
            size_t n = static_cast<size_t>(src.width) * src.height;
            for (size_t p = 0; p < n; ++p)
                for (uint32_t c = 0; c < fileChannels; ++c)
                    if (!isAlphaChannel(fileChannels, c))
                        v[p * fileChannels + c] = srgbToLinear(v[p * fileChannels + c]);
        }
    }
    // libjpeg warns about a truncated or damaged file ("Premature end of JPEG file"), fills the
    // rest with grey and read_image succeeds; OpenImageIO keeps the warning as the reader's
    // error text. A decoder that had something to say, or printed it, read no whole image.
    const std::string warned = in->geterror();
    const std::string printed = quiet.captured();
    in->close();
    if (!warned.empty() || !printed.empty())
        fail(path, "corrupt or truncated image: " + oneLine(warned.empty() ? printed : warned));
    return finishDecodedImage(path, std::move(src), options);
}

} // namespace

ImageData finishDecodedImage(const fs::path& path, ImageData src, const LoadOptions& options) {
    const bool u8 = src.type == PixelType::U8, f32 = src.type == PixelType::F32;
    if (!(u8 || (f32 && src.colorSpace == ColorSpace::Linear)) || src.empty() || src.channels < 1 ||
        src.channels > 4 || src.bytes.size() != src.byteSize())
        throw Error("finishDecodedImage: " + path.string() +
                    ": not a decoded image (U8, or linear F32, with 1-4 channels)");
    if (options.channels > 4)
        throw Error("loadImage: " + std::to_string(options.channels) +
                    " channels requested (expected 0-4)");
    if (f32) {
        const float* v = src.data<float>();
        const size_t n = size_t(src.width) * src.height * src.channels;
        for (size_t i = 0; i < n; ++i)
            if (!std::isfinite(v[i])) {
                const size_t texel = i / src.channels;
                fail(path, "texel (" + std::to_string(texel % src.width) + ", " +
                               std::to_string(texel / src.width) + ") is " +
                               (std::isnan(v[i]) ? "NaN" : "infinite") +
                               ": non-finite texels are not accepted");
            }
    }

    ColorSpace outSpace = options.type == PixelType::U8 ? options.colorSpace : ColorSpace::Linear;
    if (src.type == options.type && src.colorSpace == outSpace &&
        (options.channels == 0 || options.channels == src.channels))
        return src;
    return convert(src, options.type, outSpace, options.channels);
}

} // namespace texel
