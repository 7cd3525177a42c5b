#pragma once
// The largest anisotropy of a planar draw's texture footprints in one view, so that a material
// filtered by the anisotropic sampler may bind the trilinear one instead where its footprints
// are all but round (MaterialSamplers::bindings): on llvmpipe the anisotropic sampler is an
// elliptical weighted average over 16-36 point reads a pixel even then, at 1.2-1.7x the
// trilinear frame (BENCHMARKS.md, "The quad's anisotropy"), and trilinear is the closer picture
// to the exact footprint up to kIsotropicRatio ("When anisotropic binds trilinear").
#include "engine/mesh/planar_uv.h"
#include "engine/render/view_camera.h"

#include <glm/mat4x4.hpp>
#include <vulkan/vulkan.h>

namespace texel {

// Footprints at most this anisotropic (major / minor axis in texture space) are drawn by the
// trilinear sampler: on planes whose footprints were 1.0-1.22 (views aimed at 1.0-1.1) it was
// closer to the exact footprint than llvmpipe's anisotropic sampler on rockwall, uv-grid and a
// checker image (0.32-0.86x its RMSE), even over 1.1-1.47 (aimed at 1.25: 0.47-1.01x), and
// further from it from ~1.5 on (FilterIsotropic.TrilinearAgainstAnisotropicByFootprintRatio;
// BENCHMARKS.md, "When anisotropic binds trilinear"). The peer's quad reaches 1.18.
inline constexpr double kIsotropicRatio = 1.2;

// The supremum over the draw's screen region, dilated by two pixels for the 2x2 quads' helper
// lanes and clipped to the viewport dilated as much, of sigma_max / sigma_min of d(texel) /
// d(pixel): the Jacobian of the plane's perspective map composed with its affine uv map.
// Exact, not sampled: at screen point n (NDC) that Jacobian is, up to a positive scalar, the
// inverse of G(n) = D (Q - n w^T) T^-1 (D pixels per NDC unit, Q and w the clip-space x, y and w
// of the plane's two axes, T texels per plane unit), affine in n. The ratio k of a 2x2 matrix
// has k + 1/k = |G|_F^2 / |det G|; |G|_F^2 is convex in n and det G affine, so {n : k <= R} is
// convex wherever det G keeps its sign: the supremum over a convex polygon is at a vertex.
// Infinite when the region reaches the plane's horizon (det G changes sign or vanishes) or the
// view sees nothing of it. GPU derivatives are differences across a quad, not the Jacobian at
// a point; the tests measure how far they stray (FootprintAnisotropy).
double footprintAnisotropyBound(const ViewCamera& view, VkExtent2D extent,
                                const glm::mat4& model, const PlanarUv& plane,
                                const glm::dmat2& texelsPerUv);

} // namespace texel
