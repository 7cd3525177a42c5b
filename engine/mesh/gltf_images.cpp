#include "engine/mesh/gltf_images.h"

#include "engine/core/error.h"
#include "engine/core/input_file.h"
#include "engine/io/load_image.h"
#include "engine/io/quiet_stderr.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <string_view>

namespace texel::gltf {
namespace {

std::string oneLine(std::string s) {
    std::replace(s.begin(), s.end(), '\n', ' ');
    while (!s.empty() && s.back() == ' ')
        s.pop_back();
    return s.empty() ? "unknown error" : s;
}

// The reader for the signature the bytes start with: glTF core allows PNG and JPEG only.
const char* readerOf(const std::vector<unsigned char>& bytes) {
    const std::string_view head(reinterpret_cast<const char*>(bytes.data()),
                                std::min<size_t>(bytes.size(), 8));
    if (head.starts_with("\x89PNG\r\n\x1a\n")) return "png";
    if (head.starts_with("\xff\xd8\xff")) return "jpeg";
    return nullptr;
}

} // namespace

ImageData decodeImage(const std::vector<unsigned char>& bytes, const std::string& label) {
    auto fail = [&](const std::string& why) { throw InputError(label + ": " + why); };
    if (bytes.empty()) fail("the image is empty");
    if (bytes.size() > kMaxImageFileBytes) fail("the image is larger than 1 GiB");
    const char* reader = readerOf(bytes);
    if (!reader) fail("not a PNG or JPEG image (the formats glTF 2.0 allows)");

    OIIO::Filesystem::IOMemReader memory(bytes.data(), bytes.size());
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1); // alpha as stored, never premultiplied
    QuietStderr quiet;                             // libpng/libjpeg print their own lines
    auto in = OIIO::ImageInput::create(reader);
    if (!in || !in->set_ioproxy(&memory)) fail(std::string("no ") + reader + " reader from memory");
    OIIO::ImageSpec opened;
    if (!in->open(std::string("memory.") + reader, opened, config))
        fail("unreadable or corrupt image: " + oneLine(in->geterror()));
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 || spec.depth > 1)
        fail("the image has no pixels");
    if (uint32_t(spec.width) > kMaxImageDimension || uint32_t(spec.height) > kMaxImageDimension)
        fail(std::to_string(spec.width) + "x" + std::to_string(spec.height) +
             " exceeds texel's limit of " + std::to_string(kMaxImageDimension) +
             " texels per side");
    const uint32_t channels = uint32_t(std::min(spec.nchannels, 4));
    ImageData src = ImageData::make(uint32_t(spec.width), uint32_t(spec.height), channels,
                                    PixelType::U8, ColorSpace::SRGB);
    if (!in->read_image(0, 0, 0, int(channels), OIIO::TypeDesc::UINT8, src.bytes.data()))
        fail("corrupt or truncated image: " + oneLine(in->geterror()));
    const std::string warned = in->geterror(), printed = quiet.captured();
    in->close();
    if (!warned.empty() || !printed.empty())
        fail("corrupt or truncated image: " + oneLine(warned.empty() ? printed : warned));
    LoadOptions options;
    options.channels = 4;
    return finishDecodedImage(label, std::move(src), options);
}

} // namespace texel::gltf
