// A robot description's text (URDF or MJCF), read only when it is safe to
// hand to a parser: a regular file (a FIFO or /dev/zero would never end),
// bounded in size, UTF-8 (names end up in JSON) and nested shallowly enough
// for the parsers' recursion.
#pragma once

#include <string>

#include "elbench/model/xml_shape.hpp"

namespace elbench::model {

struct XmlFile {
  std::string text;
  XmlShape shape;
};

/// Throws ParameterError("file") naming the file and the rule it breaks;
/// `kind` ("URDF", "MJCF") names what was expected.
XmlFile read_xml_file(const std::string& file, const std::string& kind);

}  // namespace elbench::model
