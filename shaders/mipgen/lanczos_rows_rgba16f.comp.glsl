#version 460
// See lanczos_rows.inc.
#extension GL_GOOGLE_include_directive : require
#define FMT rgba16f
#include "lanczos_rows.inc"
