// The pieces of elbench's HTML report: the one writer every part of the page
// goes through, tables, and the page around them (inline CSS and one small
// inline script that sorts tables, allowed by its hash; nothing is fetched,
// so the file opens offline, e.g. from a mail).
#pragma once

#include <cstddef>
#include <string>
#include <type_traits>
#include <vector>

namespace elbench::report {

/// The page's bounds: what a report shows grows with its inputs, so a
/// hostile input could ask for gigabytes (a suite of 3000 laws has a win
/// matrix of 9 million cells). Past these an input is refused, naming them.
inline constexpr std::size_t kMaxPageBytes = std::size_t{64} << 20;  ///< 64 MiB of HTML
inline constexpr std::size_t kMaxTableCells = 1'000'000;             ///< cells of one table (about 50 MB of HTML)

/// Text made safe inside HTML elements and attribute values.
std::string escape(const std::string& text);

/// HTML that an Html writer made: copied into another as it is.
struct Markup {
  std::string html;
};

/// The one writer of the report's HTML. What it is given decides how it is
/// written: a string literal is markup (this program's own text); any other
/// string is text from somewhere and is escaped; a number is written as a
/// number; Markup (what another writer made) is copied. So no value read
/// from an input can become markup, whatever the code around it does.
/// Throws InputError when the HTML would pass kMaxPageBytes.
class Html {
 public:
  template <std::size_t N>
  Html& operator<<(const char (&literal)[N]) {
    return append(literal, N - 1);
  }
  /// A char array that is not const is a buffer something filled (a host
  /// name), not a literal: text.
  template <std::size_t N>
  Html& operator<<(char (&buffer)[N]) {
    return *this << std::string(buffer);
  }
  Html& operator<<(const std::string& text);
  Html& operator<<(char c) { return *this << std::string(1, c); }
  Html& operator<<(const Markup& markup) { return append(markup.html.data(), markup.html.size()); }
  template <class T, std::enable_if_t<std::is_arithmetic_v<T> && !std::is_same_v<T, char> && !std::is_same_v<T, bool>, int> = 0>
  Html& operator<<(T value) {
    return number(static_cast<double>(value), std::is_integral_v<T>);
  }
  Markup done() && { return {std::move(out_)}; }

 private:
  Html& append(const char* text, std::size_t size);
  Html& number(double value, bool integral);
  std::string out_;
};

/// A table cell: its text, and for a number the value it sorts by.
struct Cell {
  std::string text;
  double sort_value = 0.0;
  bool numeric = false;
};

Cell text_cell(std::string text);
/// A number with `digits` significant digits ("—" for NaN, which sorts last).
Cell number_cell(double value, int digits = 3);

class Table {
 public:
  Table(std::string caption, std::vector<std::string> headers, std::vector<std::vector<Cell>> rows = {});
  std::string caption;               ///< says what the rows are and the units
  std::vector<std::string> headers;  ///< one per column
  /// Appends a row; throws InputError when the table would pass kMaxTableCells.
  void add(std::vector<Cell> row);
  const std::vector<std::vector<Cell>>& rows() const { return rows_; }

 private:
  std::vector<std::vector<Cell>> rows_;
  std::size_t cells_ = 0;
};

/// A <table> whose columns sort when their header is clicked.
Markup table_html(const Table& table);

/// The whole page: `title` as its <title> and <h1>, then `body`. Its
/// Content-Security-Policy runs no script but the sorting script, named by
/// its SHA-256, so markup that got in by a mistake still could not run one.
std::string page(const std::string& title, const Markup& body);

/// The policy's source for the sorting script: 'sha256-BASE64'.
std::string script_hash_source();

}  // namespace elbench::report
