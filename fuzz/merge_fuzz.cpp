// libFuzzer target: the shard merge reader. An input is a shard marker
// (JSON), a line "#--csv", and the shard's runs CSV; both are written as
// shard 0 of 1 into a scratch folder and merged. When the marker is a JSON
// object its checksum is set to the CSV's, so the row checks are reached
// (a forged marker is the hard case). Every input must merge or fail with an
// exception the command reports: a crash, a sanitizer report or a hang is a
// finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "elbench/io/json_summary.hpp"
#include "elbench/sweep/run_sweep.hpp"

namespace fs = std::filesystem;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::string separator = "\n#--csv\n";
  const auto split = input.find(separator);
  std::string marker = input.substr(0, split);
  const std::string csv = split == std::string::npos ? "" : input.substr(split + separator.size());
  const auto json = nlohmann::ordered_json::parse(marker, nullptr, false);
  if (json.is_object()) {
    auto fixed = json;
    fixed["sha256"] = elbench::io::sha256_hex(csv);
    marker = fixed.dump();
  }
  static const fs::path dir = fs::temp_directory_path() / ("elbench-merge-fuzz-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "shard-0-of-1.json", std::ios::binary) << marker;
  std::ofstream(dir / "shard-0-of-1.csv", std::ios::binary) << csv;
  try {
    (void)elbench::sweep::merge_sweep({dir.string()}, (dir / "out").string());
  } catch (const std::exception&) {
    // Refused with a message: what elbench merge prints.
  }
  return 0;
}
