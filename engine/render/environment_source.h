#pragma once
// The scene's environment (engine/scene/environment.h) decoded on the CPU into what its GPU
// upload needs: a latitude-longitude image, or the six square faces of a cube (six files, or
// cut out of a cross), all RGBA32F linear. Every check that needs the pixels or the header is
// here, each an InputError of one line naming the file: unreadable or corrupt files, faces of
// different sizes, non-square faces, a file that is neither 2:1 nor a 4:3 / 3:4 cross.
#include "engine/core/image_data.h"
#include "engine/scene/environment.h"

#include <array>
#include <cstdint>

namespace texel {

// The GPU cube image's layer of each world face. Texel samples cube maps with the direction
// (x, y, -z) (shaders/common/environment.glsl): Vulkan's cube-face table is laid out for a
// left-handed frame, and flipping z makes each face an upright, unmirrored picture seen from
// inside a right-handed world. So the world's -Z face sits in layer 4, +Z in layer 5.
constexpr std::array<uint32_t, 6> kCubeLayerOfFace = {0, 1, 2, 3, 5, 4}; // by CubeFace

struct EnvironmentSource {
    enum class Kind { LatLong, Cube } kind = Kind::LatLong;
    ImageData latLong; // Kind::LatLong: the file, RGBA32F
    // Kind::Cube: faceSize x (6 faceSize) RGBA32F, layer by layer (kCubeLayerOfFace order), each
    // face as its picture is seen (row 0 at the top).
    ImageData cubeLayers;
    uint32_t faceSize = 0;
};

// How a single environment file is laid out, from its size: 2:1 lat-long, 4:3 a horizontal
// cross (-x, -z, +x, +z in the middle row, +y above and -y below -z), 3:4 a vertical cross
// (+y; -x, -z, +x; -y; +z turned 180 degrees, below -y). InputError naming `file` otherwise.
enum class EnvironmentLayout { LatLong, HorizontalCross, VerticalCross };
EnvironmentLayout environmentLayout(const std::string& file, uint32_t width, uint32_t height);

// `maxDimension`: the device's largest 2D image side (0 = no limit).
EnvironmentSource loadEnvironmentSource(const Environment& env, uint32_t maxDimension = 0);

// A cross image cut into its faces (the cube layers as above); `file` names it in errors.
EnvironmentSource cubeFromCross(const std::string& file, const ImageData& cross);

} // namespace texel
