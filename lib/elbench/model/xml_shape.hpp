// The shape of an XML text found without a parser: how deep its elements
// nest and how many children its root has of each name. urdfdom's TinyXML
// recurses once per level with no limit (100 000 nested elements overflow
// the stack), and urdfdom and kdl_parser once per link of a chain: both are
// bounded before either sees the file.
#pragma once

#include <cstddef>
#include <map>
#include <string>

namespace elbench::model {

struct XmlShape {
  std::string root;                               ///< the root element's name ("" for no element)
  std::size_t depth = 0;                          ///< the deepest element's level (the root's is 1)
  std::map<std::string, std::size_t> root_children;  ///< the root's child elements, counted by name
};

/// Scans `text` once, skipping comments, CDATA, processing instructions,
/// declarations and quoted attribute values. A text that is not XML gets
/// some shape; the parser refuses it afterwards.
XmlShape xml_shape(const std::string& text);

}  // namespace elbench::model
