// Terminal table cells: text padded to a display width (UTF-8 aware,
// base/wrapped_text.hpp), figures in one format.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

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

/// One number format for a column of figures, so its numbers line up and
/// read alike: fixed-point with `decimals` digits, up to three more where
/// the column's smallest nonzero value would show fewer than two
/// significant digits (not for a count, given 0 decimals), and fewer where
/// its widest value would take more than `width` columns. A value still
/// below the last digit shows as "<0.0001", never as a zero.
class ColumnFormat {
 public:
  ColumnFormat(const std::vector<double>& values, int decimals, int width) {
    double smallest = HUGE_VAL, largest = 0.0;
    bool negative = false;
    for (const double v : values) {
      if (!std::isfinite(v)) continue;
      if (v != 0.0) smallest = std::min(smallest, std::abs(v));
      largest = std::max(largest, std::abs(v));
      negative = negative || v < 0.0;
    }
    decimals_ = decimals;
    // A whole-number figure (a count: no decimals) stays whole.
    while (decimals > 0 && decimals_ < decimals + 3 && smallest < std::pow(10.0, 1 - decimals_)) ++decimals_;
    const auto digits = [&](int d) { return static_cast<int>(fixed(negative ? -largest : largest, d).size()); };
    while (decimals_ > 0 && digits(decimals_) > width) --decimals_;
  }

  std::string operator()(double v) const {
    if (v != 0.0 && std::isfinite(v) && std::abs(v) < 0.5 * std::pow(10.0, -decimals_)) {
      return (v < 0 ? ">-" : "<") + fixed(std::pow(10.0, -decimals_), decimals_);
    }
    return fixed(v, decimals_);
  }

  int decimals() const { return decimals_; }

 private:
  static std::string fixed(double v, int d) {
    char buf[400];  // any double at up to 17 decimals
    std::snprintf(buf, sizeof buf, "%.*f", std::clamp(d, 0, 17), v);
    return buf;
  }
  int decimals_;
};

}  // namespace elbench::io
