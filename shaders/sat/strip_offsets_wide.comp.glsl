#version 460
// Integer SAT strip offsets, rows of whole uvec4s, 32-bit loads: see strip_offsets_wide.inc.
#extension GL_GOOGLE_include_directive : require
#include "strip_offsets_wide.inc"
