#include "engine/io/color.h"

#include <Imath/half.h>

#include <cmath>

namespace texel {

float srgbToLinear(float encoded) {
    // Computed in double so that the 256 8-bit values decode to the correctly rounded float.
    double c = encoded;
    double l = c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
    return static_cast<float>(l);
}

float linearToSrgb(float linear) {
    double l = linear;
    double c = l <= 0.0031308 ? l * 12.92 : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
    return static_cast<float>(c);
}

float halfToFloat(uint16_t bits) {
    Imath::half h;
    h.setBits(bits);
    return static_cast<float>(h);
}

uint16_t floatToHalf(float value) {
    return Imath::half(value).bits();
}

} // namespace texel
