#version 460
#extension GL_GOOGLE_include_directive : require
// The forward pass's fragment shader for material.filter = sat (summed-area table).
#define TEXEL_FORWARD_VARIANT 1
#include "forward_mesh_frag.glsl"
