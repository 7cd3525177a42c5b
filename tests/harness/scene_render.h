#pragma once
// A GPU test's scene from its TOML text to one frame read back: the text loaded as texel-render
// loads a file (--set overrides, relative paths from the test-output folder), one FrameRenderer,
// its linear HDR target (RGBA16F) and, when asked, its depth. Header-only: it needs texel_passes
// (FrameRenderer), which the conformance suite links and the harness library does not.
#include "engine/io/color.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "passes/technique.h"
#include "tests/harness/gpu_test.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace texel::test {

// The [output] table of a width x height frame on black (the background that coverage and
// silhouette tests count as empty).
inline std::string blackOutput(uint32_t width, uint32_t height) {
    return "[output]\nwidth = " + std::to_string(width) + "\nheight = " + std::to_string(height) +
           "\nbackground = [0.0, 0.0, 0.0]\n";
}

// A scene from TOML text (`label` names it in messages), with `overrides` in --set's syntax.
inline Scene sceneFromText(const std::string& text, const std::string& label,
                           const std::vector<std::string>& overrides = {}) {
    return loadSceneText(text, label, testOutputDir(), overrides);
}

// The same, checked: each technique's declared defaults filled in, as a CPU reference that
// reads a material's parameters needs them.
inline Scene checkedSceneFromText(const std::string& text, const std::string& label,
                                  const std::vector<std::string>& overrides = {}) {
    Scene scene = sceneFromText(text, label, overrides);
    checkTechniques(scene);
    return scene;
}

// The frame (its display image) with its linear HDR target read back, and whatever else
// `request` asks for (readDepth, timings: the passes it recorded, by name).
inline RenderResult renderFrame(Context& ctx, Allocator& allocator, const Scene& scene,
                                RenderRequest request = {}) {
    FrameRenderer renderer(ctx, allocator, scene);
    request.readHdr = true;
    return renderer.render(request);
}

// The frame's linear HDR target.
inline ImageData renderHdr(Context& ctx, Allocator& allocator, const Scene& scene) {
    return renderFrame(ctx, allocator, scene).hdr;
}

// The same for a scene's text.
inline ImageData renderHdr(Context& ctx, Allocator& allocator, const std::string& text,
                           const std::string& label,
                           const std::vector<std::string>& overrides = {}) {
    return renderHdr(ctx, allocator, sceneFromText(text, label, overrides));
}

// The frame with its HDR image and depth buffer read back.
inline RenderResult renderWithDepth(Context& ctx, Allocator& allocator, const Scene& scene) {
    return renderFrame(ctx, allocator, scene, {.readDepth = true});
}

// Pixel (x, y) of an RGBA16F read-back, y = 0 the top row.
inline glm::dvec4 hdrTexel(const ImageData& hdr, uint32_t x, uint32_t y) {
    const uint16_t* p = hdr.data<uint16_t>() + (size_t(y) * hdr.width + x) * 4;
    return {halfToFloat(p[0]), halfToFloat(p[1]), halfToFloat(p[2]), halfToFloat(p[3])};
}

} // namespace texel::test
