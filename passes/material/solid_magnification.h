#pragma once
// Whether a baked solid texture's volume is magnified at every pixel of a draw in a view: its
// level of detail is then <= 0 everywhere, and level 0 alone (MaterialSamplers::solidLevelZero,
// maxLod 0) draws the same picture as the trilinear mip chain. llvmpipe samples such a sampler
// without a level of detail per fragment or per-quad level addressing: 4-11 % of the frame of the
// peer's texture3d quad (BENCHMARKS.md, "The texture3d frame").
#include "engine/mesh/mesh.h"
#include "engine/render/view_camera.h"

#include <glm/mat4x4.hpp>
#include <vulkan/vulkan.h>

namespace texel {

// A bound, not a measurement, so it may say false where the volume is magnified, never true
// where it is not. It holds for a flat mesh (object-space bounds of zero thickness along an axis,
// as the plane shape) in a perspective view: on the mesh's plane a pixel's footprint at a point p
// is at most |p - eye|^2 / h times the pixel's angle (h the eye's distance to the plane; a ray
// meets it at cos theta = h / |p - eye|, and an angle d at distance r covers r d / cos theta
// there), largest at a corner of the bounds; a pixel's angle is at most the projection's at the
// view's centre (off-axis pixels subtend less). The object-space footprint is at most the world
// one over the smallest singular value of A's two in-plane columns (A the model's linear part:
// the plane's own scale), and in level-0 texels times `texelsPerUnit`
// (solid_resolution / (2 solid_bake_extent)). Magnified when that is at most half a texel (level
// of detail <= -1: a margin for llvmpipe's differences across a 2x2 quad, whose helper pixels lie
// just past the mesh). False for curved meshes (their silhouettes are grazing, so minified), for
// orthographic views and for an eye on the plane.
bool solidVolumeMagnified(const ViewCamera& view, VkExtent2D extent, const glm::mat4& model,
                          const Bounds& objectBounds, float texelsPerUnit);

} // namespace texel
