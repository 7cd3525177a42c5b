#version 460
// strips_lane4.inc with 16-byte buffer elements as u64vec2 (two 64-bit accesses, not four 32-bit
// ones): for devices with shaderInt64. Same table layout as strips_lane4.comp.glsl.
#extension GL_GOOGLE_include_directive : require
#define ACCESS_64
#include "strips_lane4.inc"
