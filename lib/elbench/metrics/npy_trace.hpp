// The per-controller trace as a NumPy .npy file (format 1.0): a structured
// array with the CSV's columns as float64 fields, read by np.load as
// traces["e1"]. A two-link study's CSV traces are 200 MB of text; these are
// 8 bytes a number and load without parsing.
#pragma once

#include <fstream>
#include <string>
#include <vector>

#include "elbench/metrics/trace_file.hpp"

namespace elbench::metrics {

/// Writes PATH in the CSV's units. Rows are streamed; the header's row
/// count, written last, has a fixed width, so the file is rewritten in place.
class NpyTrace final : public TraceFile {
 public:
  /// Throws std::runtime_error when the file cannot be created.
  NpyTrace(const std::string& path, int dofs, int adaptive_size);
  void on_sample(const sim::Sample& s) override;
  void close() override;

  /// The .npy header (magic, version, length, dictionary) for `rows` rows of
  /// these fields: the same length for any row count.
  static std::string header(const std::vector<std::string>& fields, std::size_t rows);

 private:
  std::ofstream out_;
  std::string path_;
  std::vector<std::string> fields_;
  std::vector<double> row_;
  std::size_t rows_ = 0;
};

}  // namespace elbench::metrics
