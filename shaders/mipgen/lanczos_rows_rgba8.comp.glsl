#version 460
// See lanczos_rows.inc.
#extension GL_GOOGLE_include_directive : require
#define FMT rgba8
#include "lanczos_rows.inc"
