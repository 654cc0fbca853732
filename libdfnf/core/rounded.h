#pragma once
/// \file
/// Rounding to significant digits, for figures written to JSON: a JSON writer prints the
/// shortest text that reads back as the double, so 0.11200000000000001 is written unless the
/// figure is rounded first.
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace dfnf {

/// `value` rounded to `digits` significant digits; NaN and infinities are returned unchanged.
inline double rounded(double value, int digits) {
  if (!std::isfinite(value)) return value;
  char text[40];
  std::snprintf(text, sizeof text, "%.*g", digits, value);
  return std::strtod(text, nullptr);
}

}  // namespace dfnf
