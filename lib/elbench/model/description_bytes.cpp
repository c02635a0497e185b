#include "elbench/model/description_bytes.hpp"

#include <filesystem>

#include "elbench/base/read_file.hpp"
#include "elbench/model/mjcf_assets.hpp"
#include "elbench/model/xml_shape.hpp"

namespace elbench::model {

std::string description_bytes(const std::string& file) {
  std::string bytes = read_regular_file(file);
  if (xml_shape(bytes).root != "mujoco") return bytes;  // a URDF's: its bytes alone, as cell keys always were
  const std::filesystem::path folder = std::filesystem::path(file).parent_path();
  for (const std::string& included : scan_mjcf_assets(file).included) {
    bytes += std::string("\0included\0", 10) + included + std::string(1, '\0') + read_regular_file((folder / included).string());
  }
  return bytes;
}

}  // namespace elbench::model
