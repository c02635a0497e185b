// The JSON of a statistic, written once for every file that holds one
// (the run summary, a sweep's summary, a breaking-point search).
#pragma once

#include <cmath>
#include <nlohmann/json.hpp>

#include "elbench/stats/intervals.hpp"
#include "elbench/stats/paired.hpp"

namespace elbench::io {

using Json = nlohmann::ordered_json;

/// A number, or null for NaN (a figure a run did not reach).
inline Json maybe(double v) { return std::isnan(v) ? Json(nullptr) : Json(v); }

/// A median with its interval and count.
inline Json interval_json(const stats::Interval& i) {
  return {{"median", maybe(i.estimate)}, {"lo", maybe(i.lo)}, {"hi", maybe(i.hi)}, {"n", i.n}};
}

/// A share of trials with its interval.
inline Json share_json(const stats::Interval& i) {
  return {{"count", std::lround(i.estimate * static_cast<double>(i.n))}, {"n", i.n}, {"share", maybe(i.estimate)},
          {"lo", maybe(i.lo)}, {"hi", maybe(i.hi)}};
}

/// A law against a reference: the paired difference, the wins, the test.
inline Json paired_json(const stats::PairedComparison& c) {
  return {{"median_difference", maybe(c.difference.estimate)}, {"lo", maybe(c.difference.lo)},
          {"hi", maybe(c.difference.hi)}, {"wins", c.wins}, {"pairs", c.pairs}, {"w_plus", c.test.w_plus},
          {"p", maybe(c.test.p)}, {"exact", c.test.exact}};
}

}  // namespace elbench::io
