// Text for a 120-column terminal: its display width (UTF-8 aware) and
// lines broken to fit, for the tables (io/) and the notes said on stderr
// (base/say_once.hpp) alike.
#pragma once

#include <algorithm>
#include <string>

namespace elbench {

/// The widest a line of the terminal tables and notes is: 120 columns.
inline constexpr int kTerminalWidth = 120;

/// Display width of UTF-8 text: code points, combining marks (U+0300–U+036F) counted as 0.
inline int display_width(const std::string& s) {
  int w = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if ((c & 0xC0) == 0x80) continue;
    const bool combining = c == 0xCC || (c == 0xCD && i + 1 < s.size() && static_cast<unsigned char>(s[i + 1]) < 0xB0);
    if (!combining) ++w;
  }
  return w;
}

/// `text` broken at its "; " and (`at_commas`) ", " separators into lines
/// of at most `limit` columns, the lines after the first indented by
/// `indent` spaces; a part longer than a line is broken at its spaces (a
/// word longer than that, a long path, stays whole). Prose reads better
/// without `at_commas`; lists of items, with. Line breaks in `text` stay.
inline std::string wrapped(const std::string& text, int limit = kTerminalWidth, int indent = 2, bool at_commas = true) {
  // A line break the text has is kept, and each of its lines wrapped on its own.
  if (const std::size_t nl = text.find('\n'); nl != std::string::npos) {
    return wrapped(text.substr(0, nl), limit, indent, at_commas) + "\n" +
           wrapped(text.substr(nl + 1), limit, indent, at_commas);
  }
  std::string out, line;
  const auto flush = [&] {
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
    line = std::string(static_cast<std::size_t>(indent), ' ');
  };
  const auto add = [&](const std::string& part) {
    const bool fresh = line.find_first_not_of(' ') == std::string::npos;
    if (!fresh && display_width(line) + display_width(part) > limit) flush();
    line += part;
  };
  std::size_t at = 0;
  while (at < text.size()) {
    // The next part runs to just after its separator ("a; " or "b, ").
    std::size_t next = text.size();
    for (const char* sep : {"; ", ", "}) {
      if (!at_commas && sep[0] == ',') continue;
      const std::size_t k = text.find(sep, at);
      if (k != std::string::npos) next = std::min(next, k + 2);
    }
    const std::string part = text.substr(at, next - at);
    if (display_width(part) + indent <= limit) {
      add(part);
    } else {
      for (std::size_t w = 0; w < part.size();) {  // word by word, each with its following space
        const std::size_t space = part.find(' ', w);
        const std::size_t end = space == std::string::npos ? part.size() : space + 1;
        add(part.substr(w, end - w));
        w = end;
      }
    }
    at = next;
  }
  return out + line;
}

}  // namespace elbench
