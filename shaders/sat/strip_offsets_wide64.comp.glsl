#version 460
// strip_offsets_wide.inc with 16-byte source elements as u64vec2 (two 64-bit loads, not four
// 32-bit ones): for devices with shaderInt64.
#extension GL_GOOGLE_include_directive : require
#define ACCESS_64
#include "strip_offsets_wide.inc"
