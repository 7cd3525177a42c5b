#pragma once
// A measurement choice of the environment background pass (FrameRendererOptions::background),
// in its own header so the renderer's options need not include the pass.

namespace texel {

// For measurement only (texel-bench-envmap's background ablation; BENCHMARKS.md): `rays`
// draws, where the view magnifies every face, one triangle over the viewport whose corners
// carry the view rays, each pixel selecting its face by the ray's major axis
// (shaders/envmap/background_ray.*.glsl: the same texels and weights, no triangle edges across
// the screen, a face selection a pixel; not faster in loaded runs, so not texel's choice);
// `clear` clears the colour first, as the pass did before. The default is texel's pass.
struct BackgroundMeasurement {
    bool rays = false, clear = false;
};

} // namespace texel
