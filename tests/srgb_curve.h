// The sRGB transfer curve the tests compute their expectations with (IEC 61966-2-1), linear to encoded,
// unclamped: the bumped paper is brighter than white where it faces the light, and float outputs keep it
// so. Callers clamp where the file they compare with does (8- and 16-bit images).
#pragma once

#include <cmath>

namespace charcoal::testing {

inline double srgbFromLinear(double v) {
    return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

} // namespace charcoal::testing
