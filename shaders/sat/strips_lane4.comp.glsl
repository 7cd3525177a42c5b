#version 460
// Integer SAT strips pass (RGBA8, width % 32), 32-bit accesses: see strips_lane4.inc.
#extension GL_GOOGLE_include_directive : require
#include "strips_lane4.inc"
