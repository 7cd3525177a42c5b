#pragma once
// The planar mirror's reference (mirror_techniques_test): what a mirror floor at y = 0 shows is
// the scene above it rendered by the virtual camera (eye, target and up reflected about the
// floor: a proper camera), flipped left to right, the reflection's handedness. The mirror's
// pixels are those a second frame with a dimmer mirror_tint changes.
#include "engine/core/image_data.h"
#include "tests/harness/scene_render.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cstring>

namespace texel::test {

// Horizontal mirror image of an image.
inline ImageData flippedX(const ImageData& in) {
    ImageData out = in;
    const size_t px = in.pixelSize();
    for (uint32_t y = 0; y < in.height; ++y)
        for (uint32_t x = 0; x < in.width; ++x)
            std::memcpy(out.bytes.data() + (size_t(y) * in.width + x) * px,
                        in.bytes.data() + (size_t(y) * in.width + (in.width - 1 - x)) * px, px);
    return out;
}

// The largest difference of the colour channels.
inline double maxDiff(glm::dvec4 a, glm::dvec4 b) {
    const glm::dvec3 d = glm::abs(glm::dvec3(a) - glm::dvec3(b));
    return std::max(std::max(d.x, d.y), d.z);
}

// `above` (the scene without its floor) rendered by its camera reflected about y = 0, flipped
// left to right: the picture the mirror floor should show.
inline ImageData virtualCameraRender(Context& ctx, Allocator& allocator, Scene above) {
    Camera& c = above.camera;
    c.position.y = -c.position.y;
    c.target.y = -c.target.y;
    c.up.y = -c.up.y;
    return flippedX(renderHdr(ctx, allocator, above));
}

struct MirrorComparison {
    uint32_t pixels = 0; // the mirror's: those `dim` differs from `full` by 1e-3 or more
    double worst = 0;    // the largest maxDiff against the reference there
    double sum = 0;      // and their sum
    uint32_t over = 0;   // the pixels over 0.02
};

// `full` (the frame) against `reference` (virtualCameraRender) on the mirror's pixels.
inline MirrorComparison compareOnTheMirror(const ImageData& full, const ImageData& dim,
                                           const ImageData& reference) {
    MirrorComparison m;
    for (uint32_t y = 0; y < full.height; ++y)
        for (uint32_t x = 0; x < full.width; ++x) {
            const glm::dvec4 a = hdrTexel(full, x, y);
            if (maxDiff(a, hdrTexel(dim, x, y)) < 1e-3) continue; // not the mirror
            ++m.pixels;
            const double d = maxDiff(a, hdrTexel(reference, x, y));
            m.worst = std::max(m.worst, d);
            m.sum += d;
            m.over += d > 0.02;
        }
    return m;
}

} // namespace texel::test
