#include "tools/texel-render/mip_layout_command.h"

#include "engine/core/error.h"
#include "engine/io/load_image.h"
#include "engine/io/save_image.h"
#include "engine/memory/allocator.h"
#include "engine/render/upload.h"
#include "passes/mipgen/mip_generator.h"
#include "passes/mipgen/mip_io.h"
#include "tools/common/run_tool.h"
#include "tools/common/scene_options.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <deque>
#include <filesystem>
#include <memory>

namespace texel {
namespace {

namespace fs = std::filesystem;

bool isFloatFile(const fs::path& p) {
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    return ext == ".exr" || ext == ".hdr";
}

std::string lowerExtension(const fs::path& p) {
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    return ext;
}

// Component k of texel (x, y) copied from `src` to `dst` (same PixelType).
void copyComponent(const ImageData& src, uint32_t sx, uint32_t sy, uint32_t sk, ImageData& dst,
                   uint32_t dx, uint32_t dy, uint32_t dk) {
    const size_t bytes = ImageData::typeSize(src.type);
    std::memcpy(dst.bytes.data() + (size_t(dy) * dst.width + dx) * dst.pixelSize() + dk * bytes,
                src.bytes.data() + (size_t(sy) * src.width + sx) * src.pixelSize() + sk * bytes,
                bytes);
}

void setComponent(ImageData& img, uint32_t x, uint32_t y, uint32_t k, float value) {
    const size_t i = (size_t(y) * img.width + x) * img.channels + k;
    if (img.type == PixelType::U8)
        img.data<uint8_t>()[i] = uint8_t(std::clamp(value, 0.0f, 1.0f) * 255.0f + 0.5f);
    else if (img.type == PixelType::F32)
        img.data<float>()[i] = value;
    else
        throw Error("mip-layout: half-float levels are not supported");
}

std::vector<ImageData> generateLevels(const MipLayoutCommand& cmd, const ImageData& level0,
                                      bool floatInput) {
    ContextOptions options;
    options.validation = cmd.validate;
    options.deviceName = cmd.device;
    Context ctx(options);
    Allocator allocator(ctx);
    MipGenerator mips(ctx);

    ImageDesc desc;
    desc.format = floatInput ? VK_FORMAT_R32G32B32A32_SFLOAT : VK_FORMAT_R8G8B8A8_SRGB;
    desc.width = level0.width;
    desc.height = level0.height;
    desc.mipLevels = 0;
    desc.mutableFormat = !floatInput;
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                 VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    const std::string name = fs::path(cmd.input).filename().string();
    mips.requireSupported(desc, name); // size and device limit, before any allocation
    Image image(allocator, desc, name);
    desc = image.desc();

    RenderGraph graph;
    std::deque<Buffer> staging;
    ImageHandle h = graph.importImage(name, external(image));
    h = uploadLevel0(graph, allocator, staging, h, desc, level0);
    h = mips.record(graph, h, desc, parseMipFilter(cmd.filter), name);
    std::vector<std::unique_ptr<Readback>> reads;
    for (uint32_t m = 0; m < desc.mipLevels; ++m)
        reads.push_back(std::make_unique<Readback>(allocator, graph, h, desc,
                                                   name + " level " + std::to_string(m), m));
    graph.run(ctx, allocator);
    std::vector<ImageData> levels;
    for (auto& r : reads) {
        levels.push_back(r->result());
        levels.back().colorSpace = level0.colorSpace;
    }
    if (cmd.validate && ctx.validationLog().anyProblems())
        throw Error("the validation layer reported " +
                    std::to_string(ctx.validationLog().count(ValidationLog::Warning)) +
                    " warning(s) and " +
                    std::to_string(ctx.validationLog().count(ValidationLog::Error)) + " error(s)");
    return levels;
}

int run(const MipLayoutCommand& cmd) {
    const std::string outExt = lowerExtension(cmd.output);
    if (outExt != ".png" && outExt != ".exr")
        throw InputError("output '" + cmd.output + "': use .png or .exr");
    const bool floatInput = isFloatFile(cmd.input);
    auto levelPath = [&](size_t m) {
        char file[32];
        std::snprintf(file, sizeof file, "level_%02zu.%s", m, floatInput ? "exr" : "png");
        return fs::path(cmd.levelsDir) / file;
    };
    // Every destination is checked before any work; the files are written all or none.
    checkImageOutputPath(cmd.output);
    if (!cmd.levelsDir.empty()) {
        std::error_code ec;
        if (fs::exists(cmd.levelsDir, ec) && !fs::is_directory(cmd.levelsDir, ec))
            throw InputError("--levels " + cmd.levelsDir + ": is not a folder");
        checkOutputPath(levelPath(0));
    }
    LoadOptions load;
    load.type = floatInput ? PixelType::F32 : PixelType::U8;
    load.colorSpace = floatInput ? ColorSpace::Linear : ColorSpace::SRGB;
    load.channels = 4;
    const ImageData level0 = loadImage(cmd.input, load);
    if (!cmd.levelsDir.empty())
        for (uint32_t m = 0, size = std::max(level0.width, level0.height); size; ++m, size /= 2)
            checkOutputPath(levelPath(m));

    const std::vector<ImageData> levels = generateLevels(cmd, level0, floatInput);
    ImageData layout = cmd.style == "pyramid" ? pyramidLayout(levels) : williamsLayout(levels);
    if (floatInput && outExt == ".png") layout.colorSpace = ColorSpace::SRGB; // display encode
    OutputBatch outputs;
    if (!cmd.levelsDir.empty())
        for (size_t m = 0; m < levels.size(); ++m)
            saveImage(outputs, levelPath(m), levels[m]);
    saveImage(outputs, cmd.output, layout);
    outputs.commit();
    std::printf("mip-layout: %u levels of %ux%u (%s, %s) -> %s\n", unsigned(levels.size()),
                level0.width, level0.height, cmd.filter.c_str(), cmd.style.c_str(),
                cmd.output.c_str());
    return 0;
}

} // namespace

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
    ImageData out = ImageData::make(width, height, 4, l0.type, l0.colorSpace);
    for (uint32_t y = 0; y < out.height; ++y)
        for (uint32_t x = 0; x < out.width; ++x)
            setComponent(out, x, y, 3, 1.0f); // opaque black
    uint32_t ox = 0, oy = 0;
    for (const ImageData& level : levels) {
        const uint32_t w = level.width, h = level.height;
        const uint32_t at[3][2] = {{ox, oy}, {ox + w, oy}, {ox, oy + h}}; // R, G, B
        for (uint32_t c = 0; c < 3; ++c)
            for (uint32_t y = 0; y < h; ++y)
                for (uint32_t x = 0; x < w; ++x)
                    copyComponent(level, x, y, c, out, at[c][0] + x, at[c][1] + y, c);
        ox += w;
        oy += h;
    }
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

int mipLayoutMain(int argc, char** argv) {
    MipLayoutCommand cmd;
    CLI::App app{"texel-render mip-layout: a mip chain generated on the GPU, in Williams' layout "
                 "or as a side-by-side pyramid"};
    app.add_option("input", cmd.input,
                   "input image (PNG/JPEG/...: sRGB colour; EXR/HDR: linear float)")
        ->required();
    app.add_option("-o,--output", cmd.output, "output image (.png or .exr)")->required();
    app.add_option("--style", cmd.style, "williams (R, G, B quadrants + next level) or pyramid")
        ->check(CLI::IsMember({"williams", "pyramid"}))
        ->capture_default_str();
    app.add_option(
        "--levels", cmd.levelsDir,
        "also write each level to DIR/level_00.png, level_01.png, ... (EXR for float input)");
    app.add_option("--filter", cmd.filter, "box (the lecture's) or lanczos")
        ->check(CLI::IsMember({"box", "lanczos"}))
        ->capture_default_str();
    app.add_option("--device", cmd.device, "use the Vulkan device whose name contains NAME");
    app.add_flag(
        "--validate", cmd.validate,
        "enable validation (with synchronization validation); exit 1 if it reports anything");
    // argv[1] is "mip-layout": parse the rest.
    std::vector<char*> args{argv[0]};
    for (int i = 2; i < argc; ++i)
        args.push_back(argv[i]);
    if (int code = parseCommandLine(app, int(args.size()), args.data(), "texel-render mip-layout");
        code >= 0)
        return code;
    return runTool("texel-render mip-layout", [&] { return run(cmd); });
}

} // namespace texel
