#include "engine/render/environment_source.h"

#include "engine/core/error.h"
#include "engine/io/load_image.h"

#include <cstring>

namespace texel {
namespace {

// Linear RGBA32F whatever the file holds: 8-bit files are sRGB-encoded photographs, float files
// (EXR, HDR) linear radiance.
ImageData loadLinear(const std::filesystem::path& path, uint32_t maxDimension) {
    LoadOptions options;
    options.type = PixelType::F32;
    options.colorSpace = ColorSpace::Linear;
    options.fileIsSRGB = true;
    options.channels = 4;
    options.maxDimension = maxDimension;
    return loadImage(path, options);
}

std::string sizeText(uint32_t w, uint32_t h) {
    return std::to_string(w) + "x" + std::to_string(h);
}

// Copies the s x s square at (x0, y0) of `src` into layer `layer` of `dst`, turned 180 degrees
// when `turn`.
void copyFace(const ImageData& src, uint32_t x0, uint32_t y0, uint32_t s, bool turn, ImageData& dst,
              uint32_t layer) {
    const size_t px = src.pixelSize();
    for (uint32_t y = 0; y < s; ++y)
        for (uint32_t x = 0; x < s; ++x) {
            const uint32_t sx = turn ? s - 1 - x : x, sy = turn ? s - 1 - y : y;
            std::memcpy(dst.bytes.data() + ((size_t(layer) * s + y) * s + x) * px,
                        src.bytes.data() + (size_t(y0 + sy) * src.width + x0 + sx) * px, px);
        }
}

// `image` (square) turned `quarters` quarter turns clockwise.
ImageData turned(ImageData image, uint32_t quarters) {
    const uint32_t n = image.width;
    const size_t px = image.pixelSize();
    for (uint32_t q = 0; q < quarters % 4; ++q) {
        ImageData out = image;
        // Clockwise: the new (x, y) is the old (y, n - 1 - x).
        for (uint32_t y = 0; y < n; ++y)
            for (uint32_t x = 0; x < n; ++x)
                std::memcpy(out.bytes.data() + (size_t(y) * n + x) * px,
                            image.bytes.data() + (size_t(n - 1 - x) * n + y) * px, px);
        image = std::move(out);
    }
    return image;
}

} // namespace

EnvironmentLayout environmentLayout(const std::string& file, uint32_t w, uint32_t h) {
    if (w == 2 * h) return EnvironmentLayout::LatLong;
    if (w % 4 == 0 && 3 * (w / 4) == h) return EnvironmentLayout::HorizontalCross;
    if (h % 4 == 0 && 3 * (h / 4) == w) return EnvironmentLayout::VerticalCross;
    throw InputError(file + ": an environment image must be a 2:1 latitude-longitude map or a " +
                     "4:3 / 3:4 cross of square faces; this one is " + sizeText(w, h));
}

EnvironmentSource cubeFromCross(const std::string& file, const ImageData& cross) {
    const EnvironmentLayout layout = environmentLayout(file, cross.width, cross.height);
    const bool horizontal = layout == EnvironmentLayout::HorizontalCross;
    EnvironmentSource out;
    out.kind = EnvironmentSource::Kind::Cube;
    const uint32_t s = out.faceSize = horizontal ? cross.width / 4 : cross.width / 3;
    out.cubeLayers = ImageData::make(s, 6 * s, 4, PixelType::F32, ColorSpace::Linear);
    struct Cell {
        CubeFace face;
        uint32_t col, row;
        bool turn;
    };
    const std::array<Cell, 6> cells = horizontal
                                          ? std::array<Cell, 6>{{{CubeFace::PosY, 1, 0, false},
                                                                 {CubeFace::NegX, 0, 1, false},
                                                                 {CubeFace::NegZ, 1, 1, false},
                                                                 {CubeFace::PosX, 2, 1, false},
                                                                 {CubeFace::PosZ, 3, 1, false},
                                                                 {CubeFace::NegY, 1, 2, false}}}
                                          : std::array<Cell, 6>{{{CubeFace::PosY, 1, 0, false},
                                                                 {CubeFace::NegX, 0, 1, false},
                                                                 {CubeFace::NegZ, 1, 1, false},
                                                                 {CubeFace::PosX, 2, 1, false},
                                                                 {CubeFace::NegY, 1, 2, false},
                                                                 {CubeFace::PosZ, 1, 3, true}}};
    for (const Cell& c : cells)
        copyFace(cross, c.col * s, c.row * s, s, c.turn, out.cubeLayers,
                 kCubeLayerOfFace[size_t(c.face)]);
    return out;
}

EnvironmentSource loadEnvironmentSource(const Environment& env, uint32_t maxDimension) {
    if (env.source == Environment::Source::None) throw Error("the scene has no environment");
    if (env.source == Environment::Source::File) {
        const std::string file = env.file.string();
        if (const auto size = imageSize(env.file))
            environmentLayout(file, size->first, size->second); // before decoding the texels
        ImageData image = loadLinear(env.file, maxDimension);
        if (environmentLayout(file, image.width, image.height) != EnvironmentLayout::LatLong)
            return cubeFromCross(file, image);
        EnvironmentSource out;
        out.latLong = std::move(image);
        out.faceSize = out.latLong.width / 4; // a cube face's texels match the equator's
        return out;
    }
    EnvironmentSource out;
    out.kind = EnvironmentSource::Kind::Cube;
    for (size_t f = 0; f < 6; ++f) {
        const std::string file = env.faces[f].string();
        ImageData face = loadLinear(env.faces[f], maxDimension);
        if (face.width != face.height)
            throw InputError(file + ": a cube face must be square; this one is " +
                             sizeText(face.width, face.height));
        if (f == 0) {
            out.faceSize = face.width;
            out.cubeLayers =
                ImageData::make(face.width, 6 * face.width, 4, PixelType::F32, ColorSpace::Linear);
        } else if (face.width != out.faceSize) {
            throw InputError(file + ": a cube face must have the size of the others (" +
                             sizeText(out.faceSize, out.faceSize) + ", " +
                             env.faces[0].filename().string() + "); this one is " +
                             sizeText(face.width, face.height));
        }
        copyFace(turned(std::move(face), env.faceTurns[f]), 0, 0, out.faceSize, false,
                 out.cubeLayers, kCubeLayerOfFace[f]);
    }
    return out;
}

} // namespace texel
