#include "tools/texel-render/mip_layout_plan.h"

#include "engine/core/error.h"
#include "engine/core/input_file.h"
#include "engine/io/load_image.h"
#include "engine/io/output_files.h"
#include "engine/io/save_image.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <system_error>

namespace texel {
namespace {

namespace fs = std::filesystem;

std::string lowerExtension(const fs::path& p) {
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    return ext;
}

bool isFloatFile(const fs::path& p) {
    const std::string ext = lowerExtension(p);
    return ext == ".exr" || ext == ".hdr";
}

// Williams' layout in texels of type T (uint8_t or float): opaque black, then each level's R,
// G and B in their quadrants. Typed loops over rows: a 16384^2 layout is 268 M texels.
template <class T>
void assembleWilliams(const std::vector<ImageData>& levels, ImageData& out, T opaque) {
    T* o = out.data<T>();
    const size_t texels = size_t(out.width) * out.height;
    for (size_t p = 0; p < texels; ++p)
        o[4 * p + 0] = o[4 * p + 1] = o[4 * p + 2] = T(0), o[4 * p + 3] = opaque;
    uint32_t ox = 0, oy = 0;
    for (const ImageData& level : levels) {
        const uint32_t w = level.width, h = level.height;
        const uint32_t at[3][2] = {{ox, oy}, {ox + w, oy}, {ox, oy + h}}; // R, G, B
        const T* src = level.data<T>();
        for (uint32_t c = 0; c < 3; ++c)
            for (uint32_t y = 0; y < h; ++y) {
                const T* row = src + size_t(y) * w * 4 + c;
                T* dst = o + (size_t(at[c][1] + y) * out.width + at[c][0]) * 4 + c;
                for (uint32_t x = 0; x < w; ++x)
                    dst[4 * x] = row[4 * x];
            }
        ox += w;
        oy += h;
    }
}

} // namespace

uint32_t mipLevelCount(uint32_t width, uint32_t height) {
    uint32_t count = 0;
    for (uint32_t size = std::max(width, height); size; size /= 2)
        ++count;
    return count;
}

MipLayoutPlan planMipLayout(const MipLayoutCommand& cmd) {
    const std::string outExt = lowerExtension(cmd.output);
    if (outExt != ".png" && outExt != ".exr")
        throw InputError("output '" + cmd.output + "': use .png or .exr");
    // The command line checks these too; a caller that skips it gets the same contract.
    if (cmd.style != "williams" && cmd.style != "pyramid")
        throw InputError("--style " + cmd.style + ": use williams or pyramid");
    if (cmd.filter != "box" && cmd.filter != "lanczos")
        throw InputError("--filter " + cmd.filter + ": use box or lanczos");
    MipLayoutPlan plan;
    plan.floatInput = isFloatFile(cmd.input);
    auto levelPath = [&](size_t m) {
        char file[32];
        std::snprintf(file, sizeof file, "level_%02zu.%s", m, plan.floatInput ? "exr" : "png");
        return fs::path(cmd.levelsDir) / file;
    };
    // Every destination is checked before the input is read; the files are written all or none.
    checkImageOutputPath(cmd.output);
    if (!cmd.levelsDir.empty()) {
        std::error_code ec;
        if (fs::exists(cmd.levelsDir, ec) && !fs::is_directory(cmd.levelsDir, ec))
            throw InputError("--levels " + cmd.levelsDir + ": is not a folder");
        checkOutputPath(levelPath(0));
    }
    // An output never replaces the input (by identity: a link or another spelling too).
    const std::vector<RunInput> input{{"the input image", cmd.input}};
    checkOutputsAreNotInputs({{"-o", cmd.output}}, input);
    LoadOptions load;
    load.type = plan.floatInput ? PixelType::F32 : PixelType::U8;
    load.colorSpace = plan.floatInput ? ColorSpace::Linear : ColorSpace::SRGB;
    load.channels = 4;
    // The layout is refused from the header, before the input's texels are read: its size is
    // known from the input's (2w x 2h for Williams', about 2w x h for the pyramid), and it is an
    // image texel writes, within the same 16384 per side as every image.
    load.checkSize = [&](uint32_t w, uint32_t h) {
        const bool williams = cmd.style == "williams";
        const uint64_t lw = 2 * uint64_t(w), lh = williams ? 2 * uint64_t(h) : h;
        if (lw > kMaxImageDimension || lh > kMaxImageDimension)
            throw InputError(cmd.input + ": " + std::to_string(w) + "x" + std::to_string(h) +
                             " would make a " + cmd.style + " layout of about " +
                             std::to_string(lw) + "x" + std::to_string(lh) +
                             ", over texel's limit of " + std::to_string(kMaxImageDimension) +
                             " texels per side (inputs up to " +
                             std::to_string(kMaxImageDimension / 2) + " per side fit)");
    };
    plan.level0 = loadImage(cmd.input, load);
    if (!cmd.levelsDir.empty())
        for (uint32_t m = 0; m < mipLevelCount(plan.level0.width, plan.level0.height); ++m) {
            plan.levelPaths.push_back(levelPath(m));
            checkOutputPath(plan.levelPaths.back());
            checkOutputsAreNotInputs({{"--levels", plan.levelPaths.back()}}, input);
            // Caught here, not when the files are staged after the GPU has done its work.
            std::error_code ec;
            if (fs::weakly_canonical(plan.levelPaths.back(), ec) ==
                fs::weakly_canonical(cmd.output, ec))
                throw InputError("-o " + cmd.output + ": is also a --levels file (" +
                                 plan.levelPaths.back().string() + ")");
        }
    return plan;
}

ImageData williamsLayout(const std::vector<ImageData>& levels) {
    if (levels.empty()) throw Error("williamsLayout: no levels");
    // 2w x 2h for square images; a non-square chain keeps 1 texel on its short axis for its last
    // levels, so the recursion can overhang by a few texels: take the bounding box.
    uint32_t width = 0, height = 0;
    for (uint32_t m = 0, ox = 0, oy = 0; m < levels.size(); ++m) {
        width = std::max(width, ox + 2 * levels[m].width);
        height = std::max(height, oy + 2 * levels[m].height);
        ox += levels[m].width;
        oy += levels[m].height;
    }
    const ImageData& l0 = levels[0];
    for (const ImageData& level : levels)
        if (level.type != l0.type || level.channels != 4)
            throw Error("williamsLayout: levels of one type with 4 channels expected");
    ImageData out = ImageData::make(width, height, 4, l0.type, l0.colorSpace);
    if (l0.type == PixelType::U8)
        assembleWilliams<uint8_t>(levels, out, 255);
    else if (l0.type == PixelType::F32)
        assembleWilliams<float>(levels, out, 1.0f);
    else
        throw Error("mip-layout: half-float levels are not supported");
    return out;
}

ImageData pyramidLayout(const std::vector<ImageData>& levels) {
    if (levels.empty()) throw Error("pyramidLayout: no levels");
    uint32_t width = 0;
    for (const ImageData& l : levels)
        width += l.width;
    const ImageData& l0 = levels[0];
    ImageData out = ImageData::make(width, l0.height, 4, l0.type, l0.colorSpace);
    uint32_t ox = 0;
    for (const ImageData& level : levels) {
        for (uint32_t y = 0; y < level.height; ++y)
            std::memcpy(out.bytes.data() + (size_t(y) * out.width + ox) * out.pixelSize(),
                        level.bytes.data() + size_t(y) * level.rowSize(), level.rowSize());
        ox += level.width;
    }
    return out;
}

} // namespace texel
