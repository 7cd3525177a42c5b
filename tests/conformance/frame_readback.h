#pragma once
// Kept for the conformance tests that include it: rendering a scene and reading the frame back
// is tests/harness/scene_render.h's (renderHdr, renderWithDepth, hdrTexel, scenes from text).
#include "tests/harness/scene_render.h"
