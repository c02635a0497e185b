// The per-controller trace at the log rate, one CSV row per sample.
#pragma once

#include <fstream>
#include <string>

#include "elbench/sim/sample.hpp"

namespace elbench::io {

/// Writes DIR/NAME.csv: t, q1, q2, qd1, qd2 (the reference q_d), e1, e2,
/// ed1, ed2, b1, b2, tau1, tau2, khat0.. — angles in deg, rates in deg/s,
/// torques in N·m, t in s. Rows are streamed: memory does not grow.
class CsvTrace final : public sim::SampleObserver<2> {
 public:
  /// Throws std::runtime_error when the file cannot be created.
  CsvTrace(const std::string& path, int adaptive_size);
  void on_sample(const sim::Sample<2>& s) override;
  /// Flushes; throws std::runtime_error if any write failed (disk full).
  void close();

 private:
  void put(double v);

  std::ofstream out_;
  std::string path_;
  int nz_;
  char line_[512];
  std::size_t used_ = 0;
};

}  // namespace elbench::io
