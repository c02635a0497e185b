#include "elbench/metrics/npy_reader.hpp"

#include <cctype>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace elbench::metrics {
namespace {

[[noreturn]] void refuse(const std::string& file, const std::string& what) {
  throw std::runtime_error(file + ": not an elbench .npy trace (" + what + ")");
}

/// The header dictionary's parts, read by a cursor that refuses what it does not expect.
class HeaderReader {
 public:
  HeaderReader(const std::string& text, const std::string& file) : s_(text), file_(file) {}

  [[noreturn]] void fail(const std::string& what) const { refuse(file_, what); }
  void skip_space() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\n')) ++i_;
  }
  bool accept(char c) {
    skip_space();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  void expect(char c, const char* where) {
    if (!accept(c)) fail(std::string("expected '") + c + "' " + where);
  }
  std::string quoted() {
    skip_space();
    if (i_ >= s_.size() || (s_[i_] != '\'' && s_[i_] != '"')) fail("expected a quoted name");
    const char q = s_[i_++];
    const std::size_t end = s_.find(q, i_);
    if (end == std::string::npos) fail("an unterminated name");
    std::string out = s_.substr(i_, end - i_);
    i_ = end + 1;
    return out;
  }
  std::string word() {
    skip_space();
    const std::size_t start = i_;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_')) ++i_;
    return s_.substr(start, i_ - start);
  }
  bool done() {
    skip_space();
    return i_ == s_.size();
  }

 private:
  const std::string& s_;
  const std::string& file_;
  std::size_t i_ = 0;
};

}  // namespace

NpyColumns read_npy_trace(const std::string& bytes, const std::string& file) {
  const auto fail = [&](const std::string& what) { refuse(file, what); };
  if (bytes.size() < 10 || bytes.compare(0, 6, "\x93NUMPY") != 0) fail("no .npy magic");
  const auto byte = [&](std::size_t k) { return static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[k])); };
  const std::uint32_t major = byte(6), minor = byte(7);
  if ((major != 1 && major != 2) || minor != 0) {
    fail("format version " + std::to_string(major) + "." + std::to_string(minor) + "; 1.0 and 2.0 are read");
  }
  std::size_t header_len = 0, start = 0;
  if (major == 1) {
    header_len = byte(8) | byte(9) << 8;
    start = 10;
  } else {
    if (bytes.size() < 12) fail("a truncated header");
    header_len = byte(8) | byte(9) << 8 | byte(10) << 16 | byte(11) << 24;
    start = 12;
  }
  if (bytes.size() < start + header_len) fail("a header longer than the file");
  const std::string dict = bytes.substr(start, header_len);
  HeaderReader h(dict, file);
  NpyColumns out;
  bool have_descr = false, have_order = false;
  long long rows = -1;
  h.expect('{', "at the header's start");
  while (!h.accept('}')) {
    const std::string key = h.quoted();
    h.expect(':', "after a key");
    if (key == "descr") {
      h.expect('[', "a structured array's field list");
      while (!h.accept(']')) {
        h.expect('(', "a field");
        out.names.push_back(h.quoted());
        h.expect(',', "in a field");
        if (h.quoted() != "<f8") h.fail("field '" + out.names.back() + "' is not little-endian float64 ('<f8')");
        h.expect(')', "after a field");
        h.accept(',');
      }
      have_descr = true;
    } else if (key == "fortran_order") {
      if (h.word() != "False") h.fail("Fortran order");
      have_order = true;
    } else if (key == "shape") {
      h.expect('(', "a shape");
      const std::string n = h.word();
      if (n.empty() || n.find_first_not_of("0123456789") != std::string::npos || n.size() > 15) h.fail("a shape of one length");
      rows = std::stoll(n);
      h.accept(',');
      h.expect(')', "a 1-d shape");
    } else {
      h.fail("unknown header key '" + key + "'");
    }
    h.accept(',');
  }
  if (!have_descr || !have_order || rows < 0 || out.names.empty()) h.fail("a header without descr, fortran_order or shape");
  if (!h.done()) h.fail("text after the header");
  const std::size_t width = out.names.size();
  const std::size_t data = start + header_len;
  const std::size_t size = bytes.size() - data;
  if (size % (8 * width) != 0 || size / (8 * width) != static_cast<std::size_t>(rows)) {
    fail("its data are " + std::to_string(size) + " bytes, its header says " + std::to_string(rows) +
         " rows of " + std::to_string(width) + " float64");
  }
  out.columns.assign(width, std::vector<double>(static_cast<std::size_t>(rows)));
  // x86-64 and aarch64 are little-endian, as '<f8' says: a row is `width` doubles.
  for (std::size_t r = 0; r < static_cast<std::size_t>(rows); ++r) {
    for (std::size_t c = 0; c < width; ++c) {
      std::memcpy(&out.columns[c][r], bytes.data() + data + (r * width + c) * 8, 8);
    }
  }
  return out;
}

}  // namespace elbench::metrics
