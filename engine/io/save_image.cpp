#include "engine/io/save_image.h"

#include "engine/core/error.h"
#include "engine/io/convert.h"
#include "engine/io/output_files.h"
#include "engine/io/quiet_stderr.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <string>
#include <system_error>
#include <vector>

namespace texel {
namespace {

namespace fs = std::filesystem;

std::string oneLine(std::string s) {
    std::replace(s.begin(), s.end(), '\n', ' ');
    return s.empty() ? "unknown error" : s;
}

void write(const fs::path& tmp, const fs::path& target, const char* format, const ImageData& img,
           OIIO::TypeDesc fileType) {
    OIIO::ImageSpec spec(static_cast<int>(img.width), static_cast<int>(img.height),
                         static_cast<int>(img.channels), fileType);
    static const std::vector<std::string> names[4] = {
        {"Y"}, {"Y", "A"}, {"R", "G", "B"}, {"R", "G", "B", "A"}};
    spec.channelnames = names[img.channels - 1];
    spec.alpha_channel = img.channels == 2 ? 1 : img.channels == 4 ? 3 : -1;
    // Our pixels are not premultiplied; without this OIIO would un-premultiply them for PNG.
    spec.attribute("oiio:UnassociatedAlpha", 1);
    if (std::string(format) == "openexr")
        spec.attribute("compression", "zip");
    else
        spec.attribute("oiio:ColorSpace", img.colorSpace == ColorSpace::SRGB ? "sRGB" : "Linear");

    auto out = OIIO::ImageOutput::create(format);
    if (!out)
        throw Error(target.string() + ": cannot create " + format +
                    " writer: " + oneLine(OIIO::geterror()));
    OIIO::TypeDesc memType = img.type == PixelType::U8    ? OIIO::TypeDesc::UINT8
                             : img.type == PixelType::F16 ? OIIO::TypeDesc::HALF
                                                          : OIIO::TypeDesc::FLOAT;
    if (!out->open(tmp.string(), spec) || !out->write_image(memType, img.bytes.data()) ||
        !out->close())
        throw Error(target.string() + ": cannot write image: " + oneLine(out->geterror()));
    // Writers do not always report a short write (a full disk, a file-size limit): decode the
    // file back whole before it may replace the target.
    QuietStderr quiet; // a truncated file's decoder messages; ours names the file
    // The temporary's name ends in a random suffix, not the format's extension: name the reader
    // (found by content, a stray plugin could claim the file and fail now and then).
    auto in = OIIO::ImageInput::create(format);
    // Decoded in bands of rows of the file's own type into one buffer: every row is read, and
    // the check costs a band, not a float copy of the image (4 GiB for a 16384^2 RGBA layout).
    OIIO::ImageSpec readSpec;
    bool whole = in && in->open(tmp.string(), readSpec) && readSpec.width == spec.width &&
                 readSpec.height == spec.height;
    constexpr int kBandRows = 64;
    std::vector<std::byte> band(whole ? size_t(kBandRows) * readSpec.scanline_bytes() : 0);
    for (int y = 0; whole && y < readSpec.height; y += kBandRows)
        whole = in->read_scanlines(0, 0, y, std::min(y + kBandRows, readSpec.height), 0, 0,
                                   readSpec.nchannels, readSpec.format, band.data());
    if (!whole)
        throw Error(target.string() + ": cannot write image: the written file does not read "
                                      "back whole (disk full or file-size limit?)");
}

std::string lowerExtension(const fs::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    return ext;
}

void checkImageOutput(const fs::path& path, const ImageData& image) {
    checkImageOutputPath(path);
    if (image.empty())
        throw InputError(path.string() + ": cannot save an image of zero size (" +
                         std::to_string(image.width) + "x" + std::to_string(image.height) + ")");
    checkImage(image, path.string().c_str());
}

} // namespace

void saveImage(OutputBatch& batch, const fs::path& path, const ImageData& image) {
    checkImageOutput(path, image);
    const fs::path tmp = batch.stage(path);
    const std::string ext = lowerExtension(path);
    if (ext == ".png") {
        if (image.type == PixelType::U8)
            write(tmp, path, "png", image, OIIO::TypeDesc::UINT8);
        else
            write(tmp, path, "png", convert(image, PixelType::U8, image.colorSpace),
                  OIIO::TypeDesc::UINT8);
    } else {
        if (image.type == PixelType::U8)
            write(tmp, path, "openexr", convert(image, PixelType::F16, ColorSpace::Linear),
                  OIIO::TypeDesc::HALF);
        else
            write(tmp, path, "openexr", image,
                  image.type == PixelType::F16 ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT);
    }
}

void saveImage(const fs::path& path, const ImageData& image) {
    OutputBatch batch;
    saveImage(batch, path, image);
    batch.commit();
}

void checkImageOutputPath(const fs::path& path) {
    const std::string ext = lowerExtension(path);
    if (ext != ".png" && ext != ".exr")
        throw InputError(path.string() + ": cannot save images as '" + ext +
                         "' (supported: .png .exr)");
    checkOutputPath(path);
}

} // namespace texel
