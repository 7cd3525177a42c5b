#pragma once
// The square both glTF wrap-mode tests draw (gltf_sampler_test: the base colour, unlit;
// gltf_normal_wrap_test: a normal map) and its CPU reference. The square (gltf_quads.h: half side
// 1 at z = 0) has uv from -1 to 2 on both axes and a 2 x 2 image, and is seen head-on from z = 3
// (fov 45) at 96 x 96 on black. A pixel's ray is cast to the square's plane and the uv there
// wrapped as the Vulkan spec defines each mode ("Wrapping Operation", on the normalized
// coordinate), which names the texel the pixel must show.
#include "engine/scene/scene.h"
#include "tests/conformance/camera_rays.h"
#include "tests/conformance/gltf_quads.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

namespace texel::test {

constexpr uint32_t kWrapSquareSize = 96;
// glTF sampler wrapS / wrapT values (the OpenGL enums).
constexpr int kRepeat = 10497, kMirror = 33648, kClamp = 33071;

// The square, its material the glTF JSON object `material` (textures by index).
inline QuadSpec wrapSquare(const std::string& material) {
    QuadSpec quad{1, 0, glm::vec3(1), material};
    quad.uv0 = {-1, -1};
    quad.uv1 = {2, 2};
    return quad;
}

// The scene of the square's glTF `file`; `material` holds the lines of its [mesh.material].
inline std::string wrapSquareScene(const std::filesystem::path& file, const std::string& material) {
    return R"([camera]
position = [0.0, 0.0, 3.0]
target = [0.0, 0.0, 0.0]
fov = 45
[[mesh]]
file = ")" +
           file.string() + R"("
[mesh.material]
)" + material +
           R"([output]
width = 96
height = 96
background = [0.0, 0.0, 0.0]
)";
}

// The wrapped coordinate in [0, 1] (NEAREST then takes texel floor(2 s), the last one at s = 1).
inline double wrapCoordinate(int mode, double s) {
    if (mode == kRepeat) return s - std::floor(s);
    if (mode == kClamp) return std::clamp(s, 0.0, 1.0);
    const double m = s - 2.0 * std::floor(s / 2.0); // mirrored: period 2
    return m <= 1.0 ? m : 2.0 - m;
}

// Calls texel(x, y, ix, iy) for each pixel on the square (up to 0.05 from its edges) with the
// texel (ix, iy) the wrap modes give there. Pixels near a texel boundary are left out: near the
// uv's integers and halves (where a wrap mode turns; a pixel is 0.04 of a uv unit here) and
// within `margin` of the texels' border at 0.5 in the wrapped coordinate.
template <class Fn>
void forEachWrappedTexel(const Camera& camera, int wrapS, int wrapT, double margin, Fn&& texel) {
    const uint32_t n = kWrapSquareSize;
    for (uint32_t y = 0; y < n; ++y)
        for (uint32_t x = 0; x < n; ++x) {
            const Ray r = pixelRay(camera, n, n, x, y);
            const glm::dvec3 p =
                glm::dvec3(r.origin) - double(r.origin.z / r.direction.z) * glm::dvec3(r.direction);
            if (std::abs(p.x) > 0.95 || std::abs(p.y) > 0.95) continue;
            const glm::dvec2 uv(-1.0 + 1.5 * (p.x + 1.0), -1.0 + 1.5 * (1.0 - p.y));
            const glm::dvec2 w(wrapCoordinate(wrapS, uv.x), wrapCoordinate(wrapT, uv.y));
            auto nearHalf = [](double c) { return std::abs(c * 2.0 - std::round(c * 2.0)) < 0.12; };
            if (nearHalf(uv.x) || nearHalf(uv.y) || std::abs(w.x - 0.5) < margin ||
                std::abs(w.y - 0.5) < margin)
                continue;
            texel(x, y, std::min(int(w.x * 2.0), 1), std::min(int(w.y * 2.0), 1));
        }
}

} // namespace texel::test
