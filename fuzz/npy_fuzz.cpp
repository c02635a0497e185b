// libFuzzer target: the .npy trace reader the report uses on a run's --npy
// folder. Every input must be read or refused with std::runtime_error: a
// crash, a sanitizer report, a hang or a runaway allocation is a finding.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "elbench/metrics/npy_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)elbench::metrics::read_npy_trace(std::string(reinterpret_cast<const char*>(data), size), "fuzz.npy");
  } catch (const std::runtime_error&) {
  }
  return 0;
}
