// Bad scenario input: where it is, which key, and the rule it breaks.
#pragma once

#include <stdexcept>
#include <string>

namespace elbench::scenario {

/// what() reads `LOCATION: key.path: message`, LOCATION being FILE:LINE:COL
/// (1-based) or `--set PATH=VALUE` for a value from the command line.
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(const std::string& location, const std::string& path, const std::string& message)
      : std::runtime_error(location + ": " + (path.empty() ? "" : path + ": ") + message) {}
};

}  // namespace elbench::scenario
