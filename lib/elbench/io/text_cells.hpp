// Terminal table cells: text padded to a display width (UTF-8 aware).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace elbench::io {

/// Display width of UTF-8 text: code points, combining marks (U+0300–U+036F) counted as 0.
inline int width(const std::string& s) {
  int w = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if ((c & 0xC0) == 0x80) continue;
    const bool combining = c == 0xCC || (c == 0xCD && i + 1 < s.size() && static_cast<unsigned char>(s[i + 1]) < 0xB0);
    if (!combining) ++w;
  }
  return w;
}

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

/// The widest a line of the terminal tables and notes is: 120 columns.
inline constexpr int kTerminalWidth = 120;

/// `text` broken at its "; " and ", " separators into lines of at most
/// `limit` columns (a single part longer than that stays whole), the lines
/// after the first indented by `indent` spaces.
inline std::string wrapped(const std::string& text, int limit = kTerminalWidth, int indent = 2) {
  std::string out, line;
  std::size_t at = 0;
  while (at < text.size()) {
    // The next part runs to just after its separator ("a; " or "b, ").
    std::size_t next = text.size();
    for (const char* sep : {"; ", ", "}) {
      const std::size_t k = text.find(sep, at);
      if (k != std::string::npos) next = std::min(next, k + 2);
    }
    const std::string part = text.substr(at, next - at);
    if (!line.empty() && width(line) + width(part) > limit) {
      while (!line.empty() && line.back() == ' ') line.pop_back();
      out += line + "\n";
      line = std::string(static_cast<std::size_t>(indent), ' ');
    }
    line += part;
    at = next;
  }
  return out + line;
}

}  // namespace elbench::io
