#pragma once
// Exact sRGB transfer functions and half-float conversion: the one place texel encodes and
// decodes sRGB on the CPU (the loader, the converters and the PNG writer all use these).
#include <cstdint>

namespace texel {

// sRGB EOTF (IEC 61966-2-1): encoded value in [0,1] -> linear light. Piecewise, not a 2.2 gamma.
float srgbToLinear(float encoded);
// Inverse of srgbToLinear: linear light -> encoded value. Values outside [0,1] are extended
// along the same curve; callers quantizing to 8 bits clamp afterwards.
float linearToSrgb(float linear);

// IEEE 754 binary16 <-> float, round-to-nearest-even (through Imath's half).
float halfToFloat(uint16_t bits);
uint16_t floatToHalf(float value);

} // namespace texel
