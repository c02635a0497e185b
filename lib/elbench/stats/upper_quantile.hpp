// A high quantile (the 99th percentile) of a stream, from its largest
// values only: constant memory, allocated once.
#pragma once

#include <cstddef>
#include <vector>

namespace elbench::stats {

/// The type-7 q-quantile (sample_quantile's) of the values added, for a
/// stream of at most `max_count` values: it keeps the ⌈(1 − q)(max_count − 1)⌉
/// + 2 largest, which hold the two order statistics the quantile
/// interpolates between. max_count ≤ 0: unknown, and every value is kept.
class UpperQuantile {
 public:
  UpperQuantile(double q, long max_count);
  void add(double v);
  long count() const { return n_; }
  /// The quantile of the values so far (count() > 0); NaN past max_count,
  /// where the kept values no longer suffice.
  double value() const;

 private:
  double q_;
  long max_count_;
  std::size_t keep_;
  long n_ = 0;
  std::vector<double> heap_;  // a min-heap of the largest values
};

}  // namespace elbench::stats
