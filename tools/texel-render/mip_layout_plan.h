#pragma once
// mip-layout's host side: its options, every check of its input and output paths, the input
// image, and the two layouts. Nothing here needs a Vulkan device, so the checks run before one
// is made (and the fuzz target in fuzz/ drives them directly).
#include "engine/core/image_data.h"

#include <filesystem>
#include <string>
#include <vector>

namespace texel {

struct MipLayoutCommand {
    std::string input, output, style = "williams", levelsDir, filter = "box", device;
    bool validate = false;
};

// What the GPU part needs, once every input check has passed.
struct MipLayoutPlan {
    ImageData level0; // RGBA; U8 sRGB, or F32 linear for float input (.exr/.hdr)
    bool floatInput = false;
    // --levels: DIR/level_00.png ... one per level of the full chain of level0 (empty if none).
    std::vector<std::filesystem::path> levelPaths;
};

// Checks the output names (.png/.exr), style, filter and every destination (writable, not a
// folder/FIFO/device; --levels names a folder or nothing), then loads the input. InputError (one
// line naming the file or option) for anything wrong; nothing is written.
MipLayoutPlan planMipLayout(const MipLayoutCommand& cmd);

// The number of levels of a full chain of a width x height image: floor(log2(max)) + 1.
uint32_t mipLevelCount(uint32_t width, uint32_t height);

// The layouts, on the host, from the levels (all the same PixelType, 4 channels).
ImageData williamsLayout(const std::vector<ImageData>& levels);
ImageData pyramidLayout(const std::vector<ImageData>& levels);

} // namespace texel
