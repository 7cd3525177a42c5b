// What the baked-height tests share (procedural_height_test, procedural_height_object_test): a
// one-mesh scene for a height technique, and the draw's baked height image read back.
#pragma once

#include "engine/io/color.h"
#include "engine/render/upload.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "passes/technique.h"
#include "tests/harness/gpu_test.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace texel::test {

// Level 0 of draw `draw`'s height image, RGBA, row-major (RGBA32F or RGBA16F); `size` its side.
inline std::vector<glm::dvec4> readBakedHeight(Context& ctx, Allocator& allocator,
                                               const FrameRenderer& renderer, uint32_t& size,
                                               size_t draw = 0) {
    const Image& image = *renderer.gpuScene().draws()[draw].images.at("height");
    size = image.desc().width;
    EXPECT_EQ(image.desc().height, size);
    EXPECT_GT(image.desc().mipLevels, 1u); // the chain parallax and relief read
    RenderGraph graph;
    const ImageHandle h = graph.importImage("baked height", external(image),
                                            ImageState::after(Access::SampledFragment));
    Readback back(allocator, graph, h, image.desc(), "baked height");
    graph.run(ctx, allocator, {});
    const ImageData data = back.result();
    std::vector<glm::dvec4> out(size_t(size) * size);
    for (size_t i = 0; i < out.size(); ++i)
        for (int k = 0; k < 4; ++k)
            out[i][k] = image.desc().format == VK_FORMAT_R32G32B32A32_SFLOAT
                            ? double(data.data<float>()[4 * i + k])
                            : double(halfToFloat(data.data<uint16_t>()[4 * i + k]));
    return out;
}

// A `shape` at 55 degrees below the camera, lit by a directional light, one tile of s on it
// (uv_scale 1); `material` holds texture, height and their keys.
inline std::string heightSceneText(const std::string& technique, const std::string& material,
                                   const std::string& shape = "plane") {
    return "technique = \"" + technique + R"("
[camera]
position = [0.0, 1.72, 2.46]
target = [0.0, 0.0, 0.0]
fov = 40
[[light]]
type = "directional"
direction = [-0.4, -1.0, -0.5]
[[mesh]]
shape = ")" +
           shape + R"("
[mesh.material]
ambient = 0.2
specular = 0.0
uv_scale = [1.0, 1.0]
height_scale = 0.1
height_bias = -0.5
)" + material +
           R"(
[output]
width = 128
height = 128
background = [0.0, 0.0, 0.0]
)";
}

inline Scene heightScene(const std::string& technique, const std::string& material,
                         const std::string& shape = "plane") {
    Scene scene = loadSceneText(heightSceneText(technique, material, shape), "procedural-height",
                                testOutputDir());
    checkTechniques(scene);
    return scene;
}

} // namespace texel::test
