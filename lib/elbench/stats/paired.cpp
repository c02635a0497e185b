#include "elbench/stats/paired.hpp"

#include <cassert>
#include <cmath>

namespace elbench::stats {

PairedComparison compare_paired(const std::vector<double>& law, const std::vector<double>& reference,
                                bool higher_is_better) {
  assert(law.size() == reference.size());
  std::vector<double> d;
  PairedComparison c;
  for (std::size_t k = 0; k < law.size(); ++k) {
    if (std::isnan(law[k]) || std::isnan(reference[k])) continue;
    d.push_back(law[k] - reference[k]);
    c.wins += higher_is_better ? law[k] > reference[k] : law[k] < reference[k];
  }
  c.pairs = static_cast<long>(d.size());
  c.difference = median_interval(d);
  c.test = wilcoxon_signed_rank(d);
  return c;
}

}  // namespace elbench::stats
