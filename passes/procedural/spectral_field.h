#pragma once
// texture = "spectral" (engine/scene/solid_texture.h): a 1/f^beta random field made by spectral
// synthesis on the GPU, once per material in GpuScene's upload (a DerivedImageRecorder that
// FrameRenderer supplies): a spectrum of amplitude |f|^(-beta/2) with deterministic random
// phases from solid_seed, an inverse 2D FFT (log2 n radix-2 Stockham stages over the rows,
// then over the columns, one compute dispatch each, ping-ponging two storage buffers), and its
// real part written as an n x n grey RGBA16F image centred on 1/2. The material module samples
// it as the base texture (mapped and filtered like an image; the FFT makes it periodic, so it
// tiles without seams). Shaders: shaders/procedural/spectral_spectrum, fft_stage,
// spectral_field.comp.glsl.
//
// Why a compute FFT of texel's own and not VkFFT: Debian 12's libvkfft-dev (1.2.26) does not
// compile against Debian 12's glslang 12 (its built-in glslang_resource_t initializer predates
// the struct's newer fields; as C it fails on empty scalar initializers), and VkFFT generates
// and compiles its shaders with glslang at run time, where texel compiles every shader at build
// time. The FFT here is ~40 lines of GLSL.
#include "engine/render/gpu_scene.h"
#include "engine/render/pipeline.h"

#include <memory>
#include <optional>

namespace texel {

struct SpectralField {
    uint32_t size = 256; // n, a power of two
    double beta = 2.0;   // power spectrum 1/f^beta
    uint32_t seed = 0;
    // 2: an n^2 image; 3: an n^3 volume (texture = "spectral3d"), the same synthesis with a
    // third axis: the 3D spectrum, then the inverse FFT's stages along x, y and z (three passes
    // of 1D FFTs of every line, the stage shader's slice index the third coordinate), then the
    // real part into the 3D image (one grey channel for spectral3d). Separable passes rather than a
    // 2D FFT per slice plus a 1D pass because that is what the 2D one already is: one stage shader,
    // lines along any axis by strides, each stage one dispatch over the whole volume (no per-slice
    // dispatches).
    uint32_t dimensions = 2;
};
// After checkTechniques: texture "spectral" (spectral_size^2) or "spectral3d"
// (solid_resolution^3).
SpectralField spectralFieldOf(const Material& material);

// The real part's standard deviation before scaling, sqrt(sum |F(k)|^2 / 2) over the
// spectrum spectral_spectrum.comp.glsl writes (its amplitudes, without the phases).
double spectralFieldSigma(const SpectralField& field);

class SpectralFieldSynth {
  public:
    explicit SpectralFieldSynth(Context& ctx);
    // Records the synthesis into level 0 of `target` (RGBA16F, field.size^2, or a 3D image of
    // field.size^3 for a volume, RGBA16F, R16F or R8; storage usage); returns its final handle (a
    // height's or a volume's mip chain follows: procedural_height.h, solid_volume.h). Passes are
    // named "spectral NAME: ...".
    ImageHandle record(RenderGraph& graph, const SpectralField& field, ImageHandle target);

    // The DerivedImageRecorder interface (texture = "spectral").
    std::optional<DerivedImage> plan(const Material& material, const Image* height) const;
    ImageHandle record(RenderGraph& graph, const Material& material, ImageHandle height,
                       ImageHandle target, const ImageDesc& desc);
    DerivedImageRecorder recorder(); // `this` must outlive the upload

  private:
    struct Pipelines {
        Pipeline spectrum, stage, field, volume, volumeR16f, volumeR8;
    };
    const Pipelines& pipelines();

    Context& ctx_;
    std::unique_ptr<Pipelines> pipelines_;
};

} // namespace texel
