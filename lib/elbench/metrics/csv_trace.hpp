// The per-controller trace at the log rate, one CSV row per sample.
#pragma once

#include <fstream>
#include <string>
#include <vector>

#include "elbench/metrics/trace_file.hpp"

namespace elbench::metrics {

/// The columns of every trace, in order: t, q1..qn, q_ref1..q_refn, e1..en,
/// ed1..edn, b1..bn, tau1..taun, khat0..khat(nz−1).
std::vector<std::string> trace_columns(int dofs, int adaptive_size);

/// Writes PATH: t, q1..qn, q_ref1..q_refn, e1..en, ed1..edn, b1..bn,
/// tau1..taun, khat0.. — angles in deg, rates in deg/s, torques in N·m, t in
/// s. Rows are streamed: memory does not grow.
class CsvTrace final : public TraceFile {
 public:
  /// Throws std::runtime_error when the file cannot be created.
  CsvTrace(const std::string& path, int dofs, int adaptive_size);
  void on_sample(const sim::Sample& s) override;
  /// Flushes; throws std::runtime_error if any write failed (disk full).
  void close() override;

 private:
  void put(double v);

  std::ofstream out_;
  std::string path_;
  std::vector<char> line_;
  std::size_t used_ = 0;
};

}  // namespace elbench::metrics
