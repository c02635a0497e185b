// A message about a file said once per command: a sweep builds a plant per
// draw and a tune reads its scenario several times, but the user needs to
// read a URDF's warning once (issue 25: the PUMA's two appeared ten times).
#pragma once

#include <iostream>
#include <mutex>
#include <set>
#include <string>

#include "elbench/base/wrapped_text.hpp"

namespace elbench {

/// Writes `line`, wrapped to the terminal's 120 columns, and a newline to
/// stderr the first time this process is given it; later calls with the
/// same line write nothing. Thread-safe.
inline void say_once(const std::string& line) {
  static std::mutex mutex;
  static std::set<std::string> said;
  const std::lock_guard<std::mutex> lock(mutex);
  if (said.insert(line).second) std::cerr << wrapped(line, kTerminalWidth, 2, false) << "\n";
}

}  // namespace elbench
