// Lines for a 120-column terminal: broken at separators, then at spaces,
// every line within the limit unless one word is longer, nothing lost.
#include <catch2/catch.hpp>

#include <algorithm>
#include <sstream>
#include <string>

#include "elbench/base/wrapped_text.hpp"

using namespace elbench;

namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

/// The words of a text, whatever its line breaks and indents.
std::string words(const std::string& text) {
  std::istringstream in(text);
  std::string out, w;
  while (in >> w) out += w + " ";
  return out;
}

}  // namespace

TEST_CASE("wrapped text fits the limit and keeps every word in order", "[base]") {
  CHECK(wrapped("short, enough") == "short, enough");
  CHECK(display_width("τ θ̇1") == 4);  // the combining dot takes no column
  // Separators first: the break comes after "; " or ", ".
  CHECK(wrapped("aaaa, bbbb; cccc", 12, 2) == "aaaa, bbbb;\n  cccc");  // a part counts its trailing space
  // A part with no separator longer than the line (a note's sentence) breaks at its spaces.
  const std::string sentence = "meshes the folder does not hold were stood in for: the dynamics take every body's "
                               "inertial, not its meshes (base_0.obj and nineteen more files that the folder lacks)";
  const auto broken = lines(wrapped(sentence, 40, 2));
  CHECK(broken.size() >= 5);
  for (std::size_t i = 0; i < broken.size(); ++i) {
    CHECK(display_width(broken[i]) <= 40);
    if (i) CHECK(broken[i].rfind("  ", 0) == 0);  // the lines after the first indented
  }
  CHECK(words(wrapped(sentence, 40, 2)) == words(sentence));
  // A word longer than the line stays whole, on its own line.
  const std::string path = "/a/very/long/path/that/no/terminal/line/can/hold/whole.xml";
  const auto kept = lines(wrapped("note: " + path + ": read", 20, 2));
  CHECK(std::count_if(kept.begin(), kept.end(), [&](const std::string& l) { return l.find(path) != std::string::npos; }) == 1);
  CHECK(words(wrapped("note: " + path + ": read", 20, 2)) == words("note: " + path + ": read"));
}
