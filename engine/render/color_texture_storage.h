#pragma once
// How GpuScene stores a material's colour texture (engine/render/gpu_scene.cpp, storageOf).
// Auto, texel's choice: filter = anisotropic reads it as linear RGBA16F (decoded from sRGB on
// the CPU), every other filter as R8G8B8A8_SRGB (the sampler decodes before filtering). Why:
// llvmpipe's anisotropic sampler is an elliptical filter of 16-25 point reads a pixel even on a
// round footprint, each decoding an sRGB texel; from half floats the peer's quad frame took
// 0.80-0.89 of the sRGB8 one (BENCHMARKS.md, "The quad's anisotropy"). Trilinear keeps 8 bits
// (half the memory) until a quiet measurement says its similar gain is worth it.
// The others force one storage for every image colour texture of one renderer, for
// measurement and tests only (FrameRendererOptions::colorTextureStorage, GpuScene's last
// argument; texel-bench-peer's BM_PeerQuadAblation): Srgb8, LinearF16, LinearF32 (RGBA32F), or
// Unorm8Raw, the file's bytes as R8G8B8A8_UNORM, read without the decode (not texel's picture:
// only to time the decode).
namespace texel {

enum class ColorTextureStorage { Auto, Srgb8, Unorm8Raw, LinearF16, LinearF32 };

} // namespace texel
