#include "elbench/model/xml_file.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "elbench/base/utf8.hpp"
#include "elbench/model/parameter_error.hpp"

namespace elbench::model {
namespace {

/// Published arm descriptions are kilobytes (a Panda's URDF is ~40 kB).
constexpr std::uintmax_t kMaxXmlBytes = std::uintmax_t{64} << 20;
/// A URDF nests four or five levels (robot, link, inertial, origin; a
/// Gazebo plugin a few more), an MJCF one per body of a chain; TinyXML2
/// stops at 100 too.
constexpr std::size_t kMaxXmlDepth = 100;

}  // namespace

XmlFile read_xml_file(const std::string& file, const std::string& kind) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw ParameterError("file", "no " + kind + " file '" + file + "'");
  if (std::filesystem::file_size(file, ec) > kMaxXmlBytes) {
    throw ParameterError("file", "'" + file + "' is larger than " + std::to_string(kMaxXmlBytes >> 20) +
                                     " MiB: not a robot description");
  }
  std::ifstream in(file, std::ios::binary);
  XmlFile out;
  out.text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) throw ParameterError("file", "cannot read '" + file + "'");
  if (const auto bad = first_invalid_utf8(out.text)) {
    const auto line = 1 + std::count(out.text.begin(), out.text.begin() + static_cast<std::ptrdiff_t>(*bad), '\n');
    throw ParameterError("file", "'" + file + "' line " + std::to_string(line) +
                                     ": a byte that is not UTF-8 (names end up in JSON, which needs UTF-8)");
  }
  out.shape = xml_shape(out.text);
  if (out.shape.depth > kMaxXmlDepth) {
    throw ParameterError("file", "'" + file + "' nests elements " + std::to_string(out.shape.depth) +
                                     " deep; a robot description needs a few levels, elbench reads at most " +
                                     std::to_string(kMaxXmlDepth));
  }
  return out;
}

}  // namespace elbench::model
