// A table of text cells on the terminal: columns as wide as their widest
// cell and two spaces apart, the last one wrapped under itself where the
// line would pass the terminal's width. The study tables print through it.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace elbench::io {

using TextRows = std::vector<std::vector<std::string>>;

/// The width of `columns` of `rows` so printed.
int text_rows_width(const TextRows& rows, const std::vector<std::size_t>& columns);

/// Prints `columns` of `rows` (every row has them): a long last cell (a
/// gain list) wraps at its ", " under itself, never into the next line's
/// first column.
void print_text_rows(std::ostream& out, const TextRows& rows, const std::vector<std::size_t>& columns);

/// Every column of `rows`, in order.
void print_text_rows(std::ostream& out, const TextRows& rows);

}  // namespace elbench::io
