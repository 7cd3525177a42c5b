#pragma once
// One frame of a scene rendered and read back, for the conformance tests that compare the
// linear HDR target (RGBA16F) with a CPU reference.
#include "engine/io/color.h"
#include "passes/frame/frame_renderer.h"

#include <glm/glm.hpp>

namespace texel::test {

// The frame's linear HDR target.
inline ImageData renderHdr(Context& ctx, Allocator& allocator, const Scene& scene) {
    FrameRenderer renderer(ctx, allocator, scene);
    RenderRequest request;
    request.readHdr = true;
    return renderer.render(request).hdr;
}

// The frame with its HDR image and depth buffer read back.
inline RenderResult renderWithDepth(Context& ctx, Allocator& allocator, const Scene& scene) {
    FrameRenderer renderer(ctx, allocator, scene);
    RenderRequest request;
    request.readHdr = true;
    request.readDepth = true;
    return renderer.render(request);
}

// Pixel (x, y) of an RGBA16F read-back, y = 0 the top row.
inline glm::dvec4 hdrTexel(const ImageData& hdr, uint32_t x, uint32_t y) {
    const uint16_t* p = hdr.data<uint16_t>() + (size_t(y) * hdr.width + x) * 4;
    return {halfToFloat(p[0]), halfToFloat(p[1]), halfToFloat(p[2]), halfToFloat(p[3])};
}

} // namespace texel::test
