// Names from files, shown safely: a URDF link or a summary's law name may
// hold terminal escape codes (ESC [ 2 J clears the screen), which a message
// or a table must show, not obey.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace elbench {

/// `text` with its control characters written as escapes: C0 and DEL as
/// \xNN (\n, \r and \t by name), C1 (U+0080–U+009F) as \u00NN, a backslash
/// doubled; everything else, UTF-8 included, as it is.
inline std::string printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  char code[8];
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\\') {
      out += "\\\\";
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c == 0x7f) {
      std::snprintf(code, sizeof code, "\\x%02x", c);
      out += code;
    } else if (c == 0xC2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) <= 0x9F &&
               static_cast<unsigned char>(text[i + 1]) >= 0x80) {
      std::snprintf(code, sizeof code, "\\u%04x", static_cast<unsigned char>(text[++i]));
      out += code;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

}  // namespace elbench
