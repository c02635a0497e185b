#include "elbench/io/text_rows.hpp"

#include <algorithm>
#include <numeric>

#include "elbench/io/text_cells.hpp"

namespace elbench::io {
namespace {

std::vector<int> widths_of(const TextRows& rows, const std::vector<std::size_t>& columns) {
  std::vector<int> widths;
  for (const std::size_t c : columns) {
    int w = 0;
    for (const auto& row : rows) w = std::max(w, width(row[c]));
    widths.push_back(w);
  }
  return widths;
}

}  // namespace

int text_rows_width(const TextRows& rows, const std::vector<std::size_t>& columns) {
  int total = 0;
  for (const int w : widths_of(rows, columns)) total += w + 2;
  return total - 2;
}

void print_text_rows(std::ostream& out, const TextRows& rows, const std::vector<std::size_t>& columns) {
  const std::vector<int> widths = widths_of(rows, columns);
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t k = 0; k + 1 < columns.size(); ++k) line += pad(row[columns[k]], widths[k] + 2, false);
    const int indent = width(line);
    out << wrapped(line + row[columns.back()], kTerminalWidth, indent) << "\n";
  }
}

void print_text_rows(std::ostream& out, const TextRows& rows) {
  if (rows.empty()) return;
  std::vector<std::size_t> columns(rows.front().size());
  std::iota(columns.begin(), columns.end(), 0);
  print_text_rows(out, rows, columns);
}

}  // namespace elbench::io
