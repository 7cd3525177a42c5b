#version 460
// See downsample_box.inc.
#extension GL_GOOGLE_include_directive : require
#define FMT rgba8
#define SRGB 1
#define EVEN 1
#include "downsample_box.inc"
