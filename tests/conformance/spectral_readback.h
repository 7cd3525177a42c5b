#pragma once
// SpectralFieldSynth's output read back for the Fourier tests (fourier_spectral_test in 2D,
// fourier_spectral3d_test in 3D): the R channel of its RGBA16F image (n^2) or volume (n^3,
// f.dimensions = 3), x fastest, then y, then z.
#include "engine/io/color.h"
#include "engine/render/upload.h"
#include "passes/procedural/spectral_field.h"

#include <vector>

namespace texel::test {

inline std::vector<double> synthesizeField(Context& ctx, Allocator& allocator,
                                           const SpectralField& f) {
    const bool volume = f.dimensions == 3;
    const char* name = volume ? "spectral test volume" : "spectral test field";
    RenderGraph graph;
    ImageDesc desc;
    if (volume) {
        desc.kind = ImageKind::Image3D;
        desc.depth = f.size;
    }
    desc.format = VK_FORMAT_R16G16B16A16_SFLOAT;
    desc.width = desc.height = f.size;
    desc.usage = VK_IMAGE_USAGE_STORAGE_BIT;
    SpectralFieldSynth synth(ctx);
    const ImageHandle image = synth.record(graph, f, graph.createImage(name, desc));
    Readback back(allocator, graph, image, desc, name);
    graph.run(ctx, allocator);
    const ImageData data = back.result();
    std::vector<double> field(size_t(f.size) * f.size * desc.depth);
    const uint16_t* p = data.data<uint16_t>();
    for (size_t i = 0; i < field.size(); ++i)
        field[i] = halfToFloat(p[4 * i]);
    return field;
}

} // namespace texel::test
