// Terminal table cells: text padded to a display width (UTF-8 aware,
// base/wrapped_text.hpp), figures in one format.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "elbench/base/wrapped_text.hpp"

namespace elbench::io {

using elbench::kTerminalWidth;
using elbench::wrapped;
inline int width(const std::string& s) { return display_width(s); }

/// `s` padded with spaces to `w` columns, on the left (right-aligned) or the right.
inline std::string pad(const std::string& s, int w, bool right = true) {
  const std::string fill(static_cast<std::size_t>(std::max(0, w - width(s))), ' ');
  return right ? fill + s : s + fill;
}

/// A figure with `decimals` digits after the point (the paper's Table 1
/// prints three), or, where those would show fewer than two significant
/// digits (an error of 1e-4° as "0.000"), with three significant ones.
inline std::string figure(double v, int decimals = 3) {
  char buf[64];
  if (v != 0.0 && std::isfinite(v) && std::abs(v) < std::pow(10.0, 1 - decimals)) {
    std::snprintf(buf, sizeof buf, "%.3g", v);
  } else {
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  }
  return buf;
}

}  // namespace elbench::io
