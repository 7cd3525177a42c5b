#pragma once
// What the displacement tests share (displacement_vertices_test, displacement_closure_test,
// displacement_paths_test, displacement_silhouette_test): the suite's fixture, its scenes as
// TOML and the pixel reads they make. The references are in displacement_reference.h.
#include "engine/io/color.h"
#include "passes/frame/frame_renderer.h"
#include "tests/harness/gpu_test.h"
#include "tests/harness/scene_render.h"

#include <glm/glm.hpp>

#include <cstdio>
#include <string>
#include <vector>

namespace texel::test {

// One fixture for the suite across its files (gtest asks every Displacement.* test for the same
// class): render() draws a scene and reads its HDR target back.
class Displacement : public GpuTest {
  protected:
    RenderResult render(const Scene& scene) { return renderFrame(ctx(), allocator(), scene); }
    RenderResult render(const std::string& text, const std::string& name) {
        return render(sceneFromText(text, name));
    }
};

// A displacement mesh: `material` its own keys, `transform` its translate/rotate/scale lines.
inline std::string meshText(const std::string& shape, const std::string& material,
                            const std::string& transform = "") {
    return "[[mesh]]\nshape = \"" + shape + "\"\n" + transform + "[mesh.material]\n" +
           "technique = \"displacement\"\ntexture = \"white\"\n" + material;
}

inline std::string cameraText(glm::vec3 position, glm::vec3 target, float fov) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "[camera]\nposition = [%g, %g, %g]\ntarget = [%g, %g, %g]\nfov = %g\n",
                  position.x, position.y, position.z, target.x, target.y, target.z, fov);
    return buf;
}

// A square frame of `size` on black.
inline std::string sceneText(const std::string& camera, const std::string& body, uint32_t size) {
    return camera + body + blackOutput(size, size);
}

// Linear RGB of an RGBA16F image.
inline glm::vec3 hdrAt(const ImageData& hdr, uint32_t x, uint32_t y) {
    const uint16_t* p = hdr.data<uint16_t>() + 4 * (size_t(y) * hdr.width + x);
    return {halfToFloat(p[0]), halfToFloat(p[1]), halfToFloat(p[2])};
}

// Covered pixels (anything but the black background).
inline std::vector<bool> coverage(const ImageData& hdr) {
    std::vector<bool> m(size_t(hdr.width) * hdr.height);
    for (uint32_t y = 0; y < hdr.height; ++y)
        for (uint32_t x = 0; x < hdr.width; ++x) {
            const glm::vec3 c = hdrAt(hdr, x, y);
            m[size_t(y) * hdr.width + x] = c.r + c.g + c.b > 1e-3f;
        }
    return m;
}

} // namespace texel::test
