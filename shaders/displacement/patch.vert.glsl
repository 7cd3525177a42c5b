#version 460
// The tessellation path's vertex shader: one control point per patch, whose only attribute is
// the patch's index in the grid. That is gl_VertexIndex (it counts from the draw's
// firstVertex), not the control stage's gl_PrimitiveID (which restarts at 0 in every draw): a
// large grid is drawn in several draws (passes/displacement/patch_batches.h).
layout(location = 0) out int patchIndex;

void main() { patchIndex = gl_VertexIndex; }
