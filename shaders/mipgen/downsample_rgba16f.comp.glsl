#version 460
// See downsample_box.inc.
#extension GL_GOOGLE_include_directive : require
#define FMT rgba16f
#define SRGB 0
#define EVEN 0
#include "downsample_box.inc"
