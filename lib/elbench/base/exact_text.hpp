// A double as the shortest text that reads back to the same double: how a
// --set value, a sweep's drawn value and a tuned gain are written.
#pragma once

#include <charconv>
#include <string>

namespace elbench {

inline std::string exact_text(double v) {
  char buf[64];
  const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
  return std::string(buf, end);
}

}  // namespace elbench
