#pragma once
// The sRGB transfer functions (IEC 61966-2-1), for any floating-point type:
// the renderer's readback works in float, motion-blur averaging in double,
// and each keeps its precision so frames stay byte-identical.

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace papilio {

// Encoded value in [0, 1] to linear light.
template <typename Real>
Real srgb_to_linear(Real encoded) {
  return encoded <= Real(0.04045) ? encoded / Real(12.92)
                                  : std::pow((encoded + Real(0.055)) / Real(1.055), Real(2.4));
}

// Linear light (clamped to [0, 1]) to the nearest 8-bit encoded value.
template <typename Real>
std::uint8_t linear_to_srgb_byte(Real linear) {
  const Real l = std::clamp(linear, Real(0), Real(1));
  const Real encoded = l <= Real(0.0031308)
                           ? l * Real(12.92)
                           : Real(1.055) * std::pow(l, Real(1) / Real(2.4)) - Real(0.055);
  return static_cast<std::uint8_t>(std::lround(encoded * Real(255)));
}

}  // namespace papilio
