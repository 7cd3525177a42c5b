#pragma once
// SpectralFieldSynth's output read back for the Fourier tests (fourier_spectral_test in 2D,
// fourier_spectral3d_test in 3D): the R channel of its RGBA16F image (n^2) or volume (n^3,
// f.dimensions = 3), x fastest, then y, then z.
#include "engine/io/color.h"
#include "engine/render/upload.h"
#include "passes/procedural/spectral_field.h"

#include <glm/glm.hpp>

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

// The volume's CPU twin (synthesizeField's n^3 values, x fastest) sampled as the material module
// samples its level 0: trilinear at s = p / (2 e) + 1/2 in [0, 1]^3, texel centres at
// (i + 1/2) / n, clamped at the faces.
struct VolumeSampler {
    const std::vector<double>& volume;
    int n;
    double texel(int x, int y, int z) const { return volume[(size_t(z) * n + y) * n + x]; }
    double trilinear(glm::dvec3 s) const {
        const glm::dvec3 u = s * double(n) - 0.5, i0 = glm::floor(u), w = u - i0;
        double sum = 0;
        for (int k = 0; k < 8; ++k) {
            const glm::ivec3 o(k & 1, (k >> 1) & 1, k >> 2);
            const glm::ivec3 i = glm::clamp(glm::ivec3(i0) + o, 0, n - 1);
            const glm::dvec3 t = glm::mix(1.0 - w, w, glm::dvec3(o));
            sum += t.x * t.y * t.z * texel(i.x, i.y, i.z);
        }
        return sum;
    }
};

} // namespace texel::test
