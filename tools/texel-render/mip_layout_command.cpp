#include "tools/texel-render/mip_layout_command.h"

#include "engine/core/error.h"
#include "engine/core/out_of_memory.h"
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

std::string lowerExtension(const fs::path& p) {
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    return ext;
}

std::vector<ImageData> generateOnDevice(Context& ctx, const MipLayoutCommand& cmd,
                                        const ImageData& level0, bool floatInput) {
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
        r.reset(); // its host buffer, once copied: the chain is not held twice
    }
    return levels;
}

std::vector<ImageData> generateLevels(const MipLayoutCommand& cmd, const ImageData& level0,
                                      bool floatInput) {
    ContextOptions options;
    options.validation = cmd.validate;
    options.deviceName = cmd.device;
    std::vector<ImageData> levels;
    std::shared_ptr<ValidationLog> validation;
    {
        Context ctx(options);
        validation = ctx.sharedValidationLog();
        levels = generateOnDevice(ctx, cmd, level0, floatInput);
    } // the device is destroyed here: the layer reports any Vulkan object left alive
    if (cmd.validate && validation->anyProblems()) throw Error(validation->summary());
    return levels;
}

int run(const MipLayoutCommand& cmd) {
    // Every input and destination is checked before the device is made.
    MipLayoutPlan plan = planMipLayout(cmd);
    const bool floatInput = plan.floatInput;
    const std::string outExt = lowerExtension(cmd.output);
    const uint32_t width = plan.level0.width, height = plan.level0.height;

    // Running out of memory names the stage (the input's loading names the file itself).
    const std::vector<ImageData> levels =
        duringStage("generating the mip chain of " + cmd.input + " on the device",
                    [&] { return generateLevels(cmd, plan.level0, floatInput); });
    plan.level0 = ImageData{}; // levels[0] is its copy: the host holds the chain and the layout

    ImageData layout = duringStage("assembling the layout", [&] {
        return cmd.style == "pyramid" ? pyramidLayout(levels) : williamsLayout(levels);
    });
    if (floatInput && outExt == ".png") layout.colorSpace = ColorSpace::SRGB; // display encode
    if (plan.levelPaths.size() != (cmd.levelsDir.empty() ? 0 : levels.size()))
        throw Error("mip-layout: the device made " + std::to_string(levels.size()) +
                    " levels, the plan has " + std::to_string(plan.levelPaths.size()));
    duringStage("writing the output files", [&] {
        OutputBatch outputs;
        for (size_t m = 0; m < plan.levelPaths.size(); ++m)
            saveImage(outputs, plan.levelPaths.at(m), levels[m]);
        saveImage(outputs, cmd.output, layout);
        outputs.commit();
    });
    std::printf("mip-layout: %u levels of %ux%u (%s, %s) -> %s\n", unsigned(levels.size()), width,
                height, cmd.filter.c_str(), cmd.style.c_str(), cmd.output.c_str());
    return 0;
}

} // namespace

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
