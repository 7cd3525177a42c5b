#version 460
// Integer SAT strips pass (R8, width % 512), 32-bit accesses: see strips_wide.inc.
#extension GL_GOOGLE_include_directive : require
#include "strips_wide.inc"
