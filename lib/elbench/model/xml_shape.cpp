#include "elbench/model/xml_shape.hpp"

namespace elbench::model {
namespace {

bool starts_at(const std::string& text, std::size_t i, const char* prefix) {
  return text.compare(i, std::char_traits<char>::length(prefix), prefix) == 0;
}

/// The index just past `end` from `from`, or the text's size when it never comes.
std::size_t past(const std::string& text, std::size_t from, const char* end) {
  const std::size_t at = text.find(end, from);
  return at == std::string::npos ? text.size() : at + std::char_traits<char>::length(end);
}

bool ends_name(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '/' || c == '>'; }

}  // namespace

XmlShape xml_shape(const std::string& text) {
  XmlShape shape;
  std::size_t depth = 0;
  for (std::size_t i = text.find('<'); i < text.size(); i = text.find('<', i)) {
    if (starts_at(text, i, "<!--")) {
      i = past(text, i + 4, "-->");
    } else if (starts_at(text, i, "<![CDATA[")) {
      i = past(text, i + 9, "]]>");
    } else if (starts_at(text, i, "<?")) {
      i = past(text, i + 2, "?>");
    } else if (starts_at(text, i, "<!")) {
      i = past(text, i + 2, ">");
    } else if (starts_at(text, i, "</")) {
      if (depth > 0) --depth;
      i = past(text, i + 2, ">");
    } else {  // a start tag: its name, then attributes up to '>' (a quoted value may hold '>')
      std::size_t k = i + 1;
      while (k < text.size() && !ends_name(text[k])) ++k;
      const std::string name = text.substr(i + 1, k - i - 1);
      char quote = 0;
      for (; k < text.size() && (quote || text[k] != '>'); ++k) {
        if (quote && text[k] == quote) {
          quote = 0;
        } else if (!quote && (text[k] == '"' || text[k] == '\'')) {
          quote = text[k];
        }
      }
      const bool empty_element = k < text.size() && text[k - 1] == '/';
      if (depth == 0 && shape.root.empty()) shape.root = name;
      if (depth == 1) ++shape.root_children[name];
      if (!empty_element && ++depth > shape.depth) shape.depth = depth;
      if (empty_element && depth + 1 > shape.depth) shape.depth = depth + 1;
      i = k + 1;
    }
  }
  return shape;
}

}  // namespace elbench::model
