#include "elbench/stats/upper_quantile.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <functional>
#include <limits>

namespace elbench::stats {

UpperQuantile::UpperQuantile(double q, long max_count)
    : q_(q), max_count_(max_count),
      keep_(max_count > 0 ? static_cast<std::size_t>(std::ceil((1.0 - q) * static_cast<double>(max_count - 1))) + 2
                          : std::numeric_limits<std::size_t>::max()) {
  assert(q >= 0.0 && q <= 1.0);
  if (max_count > 0) heap_.reserve(keep_);
}

void UpperQuantile::add(double v) {
  ++n_;
  if (heap_.size() < keep_) {
    heap_.push_back(v);
    std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
  } else if (v > heap_.front()) {
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
    heap_.back() = v;
    std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
  }
}

double UpperQuantile::value() const {
  assert(n_ > 0);
  if (max_count_ > 0 && n_ > max_count_) return std::numeric_limits<double>::quiet_NaN();
  // Order statistics i of all n values, ascending, are the kept ones' from
  // the top: sorted[i] = top[n − 1 − i], top descending.
  std::vector<double> top = heap_;
  std::sort(top.begin(), top.end(), std::greater<>());
  const double pos = q_ * static_cast<double>(n_ - 1);
  const auto lo = static_cast<long>(std::floor(pos));
  const long hi = std::min(lo + 1, n_ - 1);
  const auto at = [&](long i) { return top[static_cast<std::size_t>(n_ - 1 - i)]; };
  return at(lo) + (pos - static_cast<double>(lo)) * (at(hi) - at(lo));
}

}  // namespace elbench::stats
