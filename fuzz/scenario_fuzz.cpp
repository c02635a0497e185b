// libFuzzer target: the scenario loader with --set overrides. An input is a
// scenario file, optionally followed by a line "#--set" and one override per
// line. Every input must load or fail with a ScenarioError (FILE:LINE:COL):
// any other exception, a crash, a sanitizer report or a hang is a finding.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "elbench/scenario/load_scenario.hpp"
#include "elbench/scenario/scenario_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::string separator = "\n#--set\n";
  const auto split = input.find(separator);
  const std::string text = input.substr(0, split);
  std::vector<std::string> sets;
  if (split != std::string::npos) {
    std::string rest = input.substr(split + separator.size());
    for (std::size_t start = 0; start <= rest.size();) {
      const auto end = rest.find('\n', start);
      const std::string line = rest.substr(start, end == std::string::npos ? std::string::npos : end - start);
      if (!line.empty()) sets.push_back(line);
      if (end == std::string::npos) break;
      start = end + 1;
    }
  }
  try {
    (void)elbench::scenario::parse_scenario(text, "fuzz.yaml", sets);
  } catch (const elbench::scenario::ScenarioError&) {
    // The expected answer to bad input.
  }
  return 0;
}
