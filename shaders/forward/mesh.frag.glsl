#version 460
#extension GL_GOOGLE_include_directive : require
// The forward pass's fragment shader for material.filter = nearest, bilinear, trilinear, anisotropic (samplers).
#define TEXEL_FORWARD_VARIANT 0
#include "forward_mesh_frag.glsl"
