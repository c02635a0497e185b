// libFuzzer target: the URDF loader. An input is a tip link's name on its
// first line, then a URDF file's text; the text is written to a scratch file
// and read as a chain to that tip (branches folded), and a chain that reads
// is built into a plant and evaluated once. Every input must load or be
// refused with a ParameterError: a crash, a sanitizer report, a leak or a
// hang is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "elbench/model/urdf_plant.hpp"

namespace fs = std::filesystem;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const auto newline = input.find('\n');
  if (newline == std::string::npos) return 0;
  static const fs::path file = fs::temp_directory_path() / ("elbench-urdf-fuzz-" + std::to_string(::getpid()) + ".urdf");
  std::ofstream(file, std::ios::binary) << input.substr(newline + 1);
  try {
    elbench::model::UrdfChain chain = elbench::model::read_urdf_chain({file.string(), "", input.substr(0, newline)});
    if (chain.joint_names.size() > static_cast<std::size_t>(elbench::kMaxJoints)) return 0;  // the factory refuses these
    elbench::model::UrdfPlantOptions options;
    options.payload_link = chain.chain.segments.back().getName();
    const elbench::model::UrdfPlant plant(std::move(chain), options);
    const elbench::Vector q = elbench::Vector::Constant(plant.dofs(), 0.3), zero = elbench::Vector::Zero(plant.dofs());
    elbench::Vector qdd(plant.dofs());
    plant.forward_dynamics(q, zero, zero, 1.0, qdd);
  } catch (const elbench::ParameterError&) {
    // Refused with a message: what elbench prints at the plant's key.
  }
  return 0;
}
