#pragma once
// Numbers in messages, plots and reports, as people read them: %g's
// shortest form ("4.38", "1e+308", never 309 digits). Files that must read
// back bit for bit use io/file/number_text.h.

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

namespace papilio {

inline std::string number_text(double v, int significant_digits = 6) {
  char text[40];
  std::snprintf(text, sizeof text, "%.*g", significant_digits, v);
  return text;
}

// %g's form ("100000", "0.025", "1e+308"; never 309 digits), with more than its
// six significant digits where the double needs them to read back: a bound is
// then never shown as the value it refuses (180.0000001, not 180).
inline std::string message_number(double v) {
  char buffer[32];
  for (int digits = 6;; ++digits) {
    const auto r =
        std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, digits);
    double back = 0;
    std::from_chars(buffer, r.ptr, back);
    if (back == v || digits >= 17 || !std::isfinite(v)) return std::string(buffer, r.ptr);
  }
}

}  // namespace papilio
