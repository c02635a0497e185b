// The pieces of elbench's HTML report: escaped text, tables, and the page
// around them (inline CSS and one small inline script that sorts tables;
// nothing is fetched, so the file opens offline, e.g. from a mail).
#pragma once

#include <string>
#include <vector>

namespace elbench::report {

/// Text made safe inside HTML elements and attribute values.
std::string escape(const std::string& text);

/// A table cell: its text, and for a number the value it sorts by.
struct Cell {
  std::string text;
  double sort_value = 0.0;
  bool numeric = false;
};

Cell text_cell(std::string text);
/// A number with `digits` significant digits ("—" for NaN, which sorts last).
Cell number_cell(double value, int digits = 3);

struct Table {
  std::string caption;               ///< says what the rows are and the units
  std::vector<std::string> headers;  ///< one per column
  std::vector<std::vector<Cell>> rows;
};

/// A <table> whose columns sort when their header is clicked.
std::string table_html(const Table& table);

/// The whole page: `title` as its <title> and <h1>, then `body`.
std::string page(const std::string& title, const std::string& body);

}  // namespace elbench::report
