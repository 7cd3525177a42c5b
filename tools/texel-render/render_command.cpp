#include "tools/texel-render/render_command.h"

#include "engine/core/error.h"
#include "engine/core/out_of_memory.h"
#include "engine/io/save_image.h"
#include "engine/render/device_budget.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tools/common/print_timings.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

namespace texel {
namespace {

bool hasExtension(const std::string& path, const char* ext) {
    std::string e = std::filesystem::path(path).extension().string();
    for (char& c : e)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return e == ext;
}

void printRenderTimings(const std::vector<PassTiming>& timings, const std::string& device) {
    printTimings(timings, "on " + device + " (steady state, after a warm-up frame)",
                 "on " + device + " (no timestamp support)",
                 "; --exact-timings submits each pass alone");
}

// --turntable / --sweep: every frame of the plan to its numbered file, each written whole as it
// is done (saveImage: a temporary renamed over the target). Everything the frames ask is
// checked before the device exists: the first and the last frame's scene (a sweep's ends; the
// loader's ranges are intervals), every output path.
int runSequence(const RenderCommand& cmd, bool exr) {
    if (!cmd.graphvizFile.empty())
        throw InputError("--graphviz: one graph, one file; not with a sequence");
    Scene base = duringStage("loading the scene " + cmd.scene,
                             [&] { return loadScene(cmd.scene, cmd.overrides); });
    const std::vector<SequenceFrame> frames = planSequence(cmd.sequence, base);
    const auto sceneOf = [&](const SequenceFrame& frame) {
        std::vector<std::string> overrides = cmd.overrides;
        overrides.insert(overrides.end(), frame.changes.begin(), frame.changes.end());
        try {
            Scene scene = loadScene(cmd.scene, overrides);
            checkTechniques(scene);
            return scene;
        } catch (const InputError& e) { // name the sequence's frame, not only the --set
            throw InputError("frame " + std::to_string(frame.index) + " of the sequence: " +
                             e.what());
        }
    };
    Scene scene = sceneOf(frames.front());
    if (frames.size() > 1) sceneOf(frames.back());
    std::vector<RunOutput> outputs;
    for (const SequenceFrame& f : frames) {
        const std::filesystem::path path = sequenceFramePath(cmd.output, f.index);
        checkImageOutputPath(path);
        outputs.push_back({"-o", path.string()});
    }
    checkOutputsAreNotInputs(outputs, sceneInputFiles(scene));

    ContextOptions options;
    options.validation = cmd.validate;
    options.deviceName = cmd.device;
    std::shared_ptr<ValidationLog> validation;
    std::vector<PassTiming> timings;
    std::string deviceName, graphDump;
    // Progress only for a person watching (stderr a terminal); a log or a pipe stays quiet.
    const bool progress = ::isatty(STDERR_FILENO) == 1;
    {
        const std::unique_ptr<Context> context = duringStage(
            "creating the Vulkan device", [&] { return std::make_unique<Context>(options); });
        validation = context->sharedValidationLog();
        deviceName = context->deviceName();
        checkSceneFitsDevice(scene, deviceLimits(*context));
        Allocator allocator(*context);
        FrameRendererOptions frameOptions;
        frameOptions.directDisplay = !exr;
        FrameRenderer renderer(*context, allocator, scene, kDisplayFormat, frameOptions);
        const auto start = std::chrono::steady_clock::now();
        for (size_t n = 0; n < frames.size(); ++n) {
            const SequenceFrame& f = frames[n];
            const std::filesystem::path path = sequenceFramePath(cmd.output, f.index);
            duringStage("rendering frame " + std::to_string(f.index), [&] {
                // The frame's values, absolute (not a step from the frame before): the same
                // frame whatever ran before it.
                renderer.apply(f.changes);
                RenderRequest request;
                request.readHdr = exr;
                request.timings = (cmd.timings || cmd.exactTimings) && n + 1 == frames.size();
                request.submitPerPass = cmd.exactTimings;
                RenderResult result = renderer.render(request);
                saveImage(path, exr ? result.hdr : result.display);
                timings = std::move(result.timings);
                graphDump = std::move(result.graphDump);
            });
            if (progress) {
                const double spent =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                const double left = spent / double(n + 1) * double(frames.size() - n - 1);
                std::fprintf(stderr, "\rtexel-render: frame %u done (%zu of %zu), %.0f s left   ",
                             f.index, n + 1, frames.size(), left);
                if (n + 1 == frames.size()) std::fprintf(stderr, "\n");
                std::fflush(stderr);
            }
        }
    }
    for (const std::string& note : scene.notes)
        std::fprintf(stderr, "texel-render: note: %s\n", printable(note).c_str());
    if (cmd.dumpGraph) std::printf("%s\n", graphDump.c_str());
    if (cmd.timings || cmd.exactTimings) printRenderTimings(timings, deviceName);
    if (cmd.validate && validation->anyProblems()) {
        std::fprintf(stderr, "texel-render: %s\n", validation->summary().c_str());
        return 1;
    }
    return 0;
}

} // namespace

int runRender(const RenderCommand& cmd) {
    const bool exr = hasExtension(cmd.output, ".exr");
    if (!exr && !hasExtension(cmd.output, ".png"))
        throw InputError("-o " + cmd.output + ": output must end in .png or .exr");
    if (cmd.sequence.any()) return runSequence(cmd, exr);
    // Every destination is checked before any work, and the files are written all or none.
    checkImageOutputPath(cmd.output);
    if (!cmd.graphvizFile.empty()) {
        checkOutputPath(cmd.graphvizFile);
        if (std::filesystem::path(cmd.graphvizFile).lexically_normal() ==
            std::filesystem::path(cmd.output).lexically_normal())
            throw InputError("--graphviz " + cmd.graphvizFile + ": the same file as -o");
    }

    // All user input is checked before the (slow) device is created.
    Scene scene = duringStage("loading the scene " + cmd.scene,
                              [&] { return loadScene(cmd.scene, cmd.overrides); });
    checkTechniques(scene);
    // An output never replaces an input: compared by identity with every file the scene reads.
    std::vector<RunOutput> outputs{{"-o", cmd.output}};
    if (!cmd.graphvizFile.empty()) outputs.push_back({"--graphviz", cmd.graphvizFile});
    checkOutputsAreNotInputs(outputs, sceneInputFiles(scene));

    ContextOptions options;
    options.validation = cmd.validate;
    options.deviceName = cmd.device;
    RenderResult result;
    std::string deviceName;
    std::shared_ptr<ValidationLog> validation;
    {
        // Running out of memory names the stage; FrameRenderer names its own finer ones.
        const std::unique_ptr<Context> context = duringStage(
            "creating the Vulkan device", [&] { return std::make_unique<Context>(options); });
        validation = context->sharedValidationLog();
        deviceName = context->deviceName();
        // What the scene asks of one allocation, before the device works (exit 2 naming the key).
        checkSceneFitsDevice(scene, deviceLimits(*context));
        Allocator allocator(*context);
        duringStage("rendering the scene", [&] {
            // A PNG needs no HDR radiance: the frame may draw straight into the display format.
            FrameRendererOptions frameOptions;
            frameOptions.directDisplay = !exr;
            FrameRenderer renderer(*context, allocator, scene, kDisplayFormat, frameOptions);
            RenderRequest request;
            request.readHdr = exr;
            request.timings = cmd.timings || cmd.exactTimings;
            request.submitPerPass = cmd.exactTimings;
            // The first frame pays for llvmpipe's shader compilation and transient creation;
            // timings are of a second, steady-state frame.
            if (request.timings) renderer.render();
            result = renderer.render(request);
        });
    } // the device is destroyed here: the layer reports any Vulkan object left alive
    duringStage("writing the output files", [&] {
        OutputBatch outputs;
        saveImage(outputs, cmd.output, exr ? result.hdr : result.display);
        if (!cmd.graphvizFile.empty()) stageTextFile(outputs, cmd.graphvizFile, result.graphDot);
        outputs.commit();
    });

    // What a model file's loading generated or ignored (docs/scene.md, "glTF models"); only
    // now, so a run that fails prints its one error line and nothing else.
    for (const std::string& note : scene.notes)
        std::fprintf(stderr, "texel-render: note: %s\n", printable(note).c_str());
    if (cmd.dumpGraph) std::printf("%s\n", result.graphDump.c_str());
    if (cmd.timings || cmd.exactTimings) printRenderTimings(result.timings, deviceName);
    if (cmd.validate && validation->anyProblems()) {
        std::fprintf(stderr, "texel-render: %s\n", validation->summary().c_str());
        return 1;
    }
    return 0;
}

} // namespace texel
