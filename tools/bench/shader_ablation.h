#pragma once
// Shared by the shader ablations (texel-bench-peer's, texel-bench-solid's, texel-bench-envmap's):
// a frame renderer whose pipelines use bench shaders in place of built-in ones, and a
// renderer's frame timed as one case of a benchmark.
#include "engine/render/shader_substitute.h"
#include "engine/scene/scene_loader.h"
#include "frame_cases.h"

#include <algorithm>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace texel::bench {

// One built-in shader and the bench shader used in its place (empty: none).
struct ShaderSwap {
    std::span<const uint32_t> builtIn, replacement;
};

// A renderer of `sceneText` (named `name` in its errors, with `sets` applied as texel-render's
// --set) made with `options` (the ablations vary directDisplay, colorTextureStorage, background,
// environmentCubeMipmapMode, solidLevelZeroWhenMagnified), whose pipelines use each swap's
// replacement wherever its built-in shader would be; an empty replacement changes nothing. The
// substitute is in force only while the renderer makes its pipelines.
inline std::unique_ptr<FrameRenderer>
rendererSwapping(const std::string& sceneText, const char* name, std::vector<ShaderSwap> swaps,
                 VkFormat display, const FrameRendererOptions& options,
                 const std::vector<std::string>& sets = {}) {
    std::erase_if(swaps, [](const ShaderSwap& s) { return s.replacement.empty(); });
    if (!swaps.empty())
        setShaderSubstitute([swaps](std::span<const uint32_t> shader) {
            for (const ShaderSwap& s : swaps)
                if (std::equal(shader.begin(), shader.end(), s.builtIn.begin(), s.builtIn.end()))
                    return std::vector<uint32_t>(s.replacement.begin(), s.replacement.end());
            return std::vector<uint32_t>();
        });
    auto renderer = std::make_unique<FrameRenderer>(device().ctx, device().allocator,
                                                    loadSceneText(sceneText, name, ".", sets),
                                                    display, options);
    setShaderSubstitute({});
    return renderer;
}

// `renderer`'s frame as a case: the sum of its GPU timestamps, ms.
inline Case gpuFrameCase(const std::string& label, FrameRenderer& renderer) {
    return {label, [&renderer] {
                RenderRequest request;
                request.timings = true;
                return totalMs(renderer.render(request).timings);
            }};
}

} // namespace texel::bench
