// Line charts as inline SVG for the HTML report: no script and no file of
// their own, so a browser or a mail client draws them as they are.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "elbench/report/html.hpp"

namespace elbench::report {

/// One curve; non-finite values break it (a gap, not a jump to zero).
struct Line {
  std::string label;
  std::vector<double> x, y;
  int color = 0;        ///< index into the palette (colour-blind safe, Okabe & Ito 2008); -1: dark grey
  bool dashed = false;  ///< e.g. a bound, beside the errors it bounds
  bool points = false;  ///< dots, not a line (one per run of a sweep)
};

/// A shaded interval around a curve, e.g. a median's 95 % interval.
struct Band {
  std::vector<double> x, lo, hi;
  int color = 0;
};

struct Chart {
  std::string title;        ///< the figure's caption
  std::string description;  ///< what a reader who cannot see it should know: its alt text
  std::string x_label, y_label;
  std::vector<Line> lines;
  std::vector<Band> bands;
  bool log_y = false;  ///< a log axis (values ≤ 0 are left out)
  bool small = false;  ///< a small multiple: half the width, the same text size, for a grid of them
  /// The y range drawn, when not all of the data: a quantile range, so that
  /// a burst of one sample does not flatten every curve (its value is in
  /// the tables). Both NaN: the data's range.
  double y_min = std::numeric_limits<double>::quiet_NaN(), y_max = std::numeric_limits<double>::quiet_NaN();
};

/// The chart as one <figure> element: the SVG, titled and described for
/// screen readers, and its caption.
Markup figure(const Chart& chart);

/// Keeps at most 2·buckets points of (x, y), x increasing: per bucket of x
/// its lowest and highest y, in order, so a spike survives the thinning.
void thin(std::vector<double>& x, std::vector<double>& y, std::size_t buckets);

/// Ticks for [lo, hi]: about `count` round values (1, 2 or 5 times a power of ten).
std::vector<double> nice_ticks(double lo, double hi, int count);

}  // namespace elbench::report
