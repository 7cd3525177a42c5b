#version 460
// See downsample_levels3.inc.
#extension GL_GOOGLE_include_directive : require
#define FMT rgba32f
#define SRGB 0
#define UNORM8 0
#define HALF 0
#include "downsample_levels3.inc"
