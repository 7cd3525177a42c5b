#version 460
#extension GL_GOOGLE_include_directive : require
// The forward pass's fragment shader for material.filter = reference (exact quadrilateral integral, slow).
#define TEXEL_FORWARD_VARIANT 2
#include "forward_mesh_frag.glsl"
