// Reads back a .npy trace (metrics/npy_trace): the columns by name, for the
// report. Only what elbench and NumPy write for such an array is accepted:
// format 1.0 or 2.0, a 1-d C-order structured array whose fields are all
// little-endian float64 ('<f8'); anything else is refused, naming the file.
#pragma once

#include <string>
#include <vector>

namespace elbench::metrics {

struct NpyColumns {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;  ///< one per name, each of the array's length
};

/// Parses `bytes`, the content of `file`. Throws std::runtime_error naming
/// the file and what is wrong with it.
NpyColumns read_npy_trace(const std::string& bytes, const std::string& file);

}  // namespace elbench::metrics
