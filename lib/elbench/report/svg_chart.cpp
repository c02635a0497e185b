#include "elbench/report/svg_chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "elbench/report/html.hpp"

namespace elbench::report {
namespace {

// Okabe & Ito's palette without its yellow (too pale on white), then grey.
constexpr const char* kPalette[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#56B4E9",
                                    "#E69F00", "#000000", "#999999", "#882255", "#44AA99"};
constexpr int kPaletteSize = sizeof(kPalette) / sizeof(kPalette[0]);

// The plot's frame in the SVG's own units (it scales to its box's width):
// a full chart's, and a small multiple's, drawn at about half the width
// with the same text size.
struct Frame {
  double width, height, left, right, top, bottom;
  int x_ticks;
};
constexpr Frame kFull{720, 320, 70, 20, 12, 46, 8};
constexpr Frame kSmall{360, 230, 58, 12, 10, 42, 4};

std::string color(int i) { return i < 0 ? "#333333" : kPalette[i % kPaletteSize]; }

/// A coordinate to a tenth of the frame's unit (about a tenth of a pixel
/// on a laptop): finer only makes the file larger.
std::string num(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", v);
  std::string s(text);
  if (s.size() > 2 && s.compare(s.size() - 2, 2, ".0") == 0) s.resize(s.size() - 2);
  return s;
}

std::string tick_label(double v) {
  if (v == 0.0) return "0";
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return !(lo <= hi); }
};

/// Maps data to the frame; a log axis maps log10 of the value.
struct Axes {
  Range x, y;
  bool log_y;
  Frame f;
  double px(double v) const { return f.left + (v - x.lo) / (x.hi - x.lo) * (f.width - f.left - f.right); }
  double py(double v) const {
    const double u = log_y ? std::log10(v) : v;
    return f.top + (y.hi - u) / (y.hi - y.lo) * (f.height - f.top - f.bottom);
  }
  bool shows(double v) const { return std::isfinite(v) && (!log_y || v > 0.0); }
};

/// A range with room: a single value gets ±1 (or a decade), else 4 % each side.
Range padded(Range r, bool log) {
  if (r.empty()) return {0.0, 1.0};
  if (r.hi - r.lo == 0.0) return log ? Range{r.lo - 0.5, r.hi + 0.5} : Range{r.lo - 1.0, r.hi + 1.0};
  const double pad = 0.04 * (r.hi - r.lo);
  return {r.lo - pad, r.hi + pad};
}

std::string path_of(const Axes& a, const std::vector<double>& x, const std::vector<double>& y) {
  std::ostringstream d;
  bool pen = false;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
    if (!std::isfinite(x[i]) || !a.shows(y[i])) {
      pen = false;
      continue;
    }
    // Clamp to the frame: a point past a quantile-limited range is drawn at its edge.
    const double yy = std::clamp(a.py(y[i]), a.f.top, a.f.height - a.f.bottom);
    d << (pen ? 'L' : 'M') << num(a.px(x[i])) << ' ' << num(yy) << ' ';
    pen = true;
  }
  return d.str();
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int count) {
  std::vector<double> out;
  if (!(hi > lo) || count < 1) return out;
  const double raw = (hi - lo) / count;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double step = raw / p < 1.5 ? p : raw / p < 3.5 ? 2 * p : raw / p < 7.5 ? 5 * p : 10 * p;
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * step; t += step) out.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  return out;
}

void thin(std::vector<double>& x, std::vector<double>& y, std::size_t buckets) {
  if (x.size() <= 2 * buckets || x.size() < 2 || buckets == 0) return;
  std::vector<double> tx, ty;
  const double x0 = x.front(), span = x.back() - x.front();
  std::size_t i = 0;
  for (std::size_t b = 0; b < buckets && i < x.size(); ++b) {
    const double end = x0 + span * static_cast<double>(b + 1) / static_cast<double>(buckets);
    std::size_t lo = i, hi = i;
    const std::size_t first = i;
    for (; i < x.size() && (x[i] <= end || b + 1 == buckets); ++i) {
      if (!std::isfinite(y[i])) continue;
      if (!std::isfinite(y[lo]) || y[i] < y[lo]) lo = i;
      if (!std::isfinite(y[hi]) || y[i] > y[hi]) hi = i;
    }
    if (i == first) continue;
    for (const std::size_t k : {std::min(lo, hi), std::max(lo, hi)}) {
      tx.push_back(x[k]);
      ty.push_back(y[k]);
      if (lo == hi) break;
    }
  }
  x.swap(tx);
  y.swap(ty);
}

Markup figure(const Chart& c) {
  const Frame f = c.small ? kSmall : kFull;
  Axes a{{}, {}, c.log_y, f};
  for (const Line& l : c.lines) {
    for (std::size_t i = 0; i < l.x.size() && i < l.y.size(); ++i) {
      if (!a.shows(l.y[i])) continue;
      a.x.add(l.x[i]);
      a.y.add(c.log_y ? std::log10(l.y[i]) : l.y[i]);
    }
  }
  for (const Band& b : c.bands) {
    for (std::size_t i = 0; i < b.x.size(); ++i) {
      a.x.add(b.x[i]);
      for (const double v : {b.lo[i], b.hi[i]}) {
        if (a.shows(v)) a.y.add(c.log_y ? std::log10(v) : v);
      }
    }
  }
  if (std::isfinite(c.y_min) && std::isfinite(c.y_max) && c.y_max > c.y_min) {
    a.y = c.log_y ? Range{std::log10(c.y_min), std::log10(c.y_max)} : Range{c.y_min, c.y_max};
  }
  a.x = a.x.empty() ? Range{0.0, 1.0} : (a.x.hi > a.x.lo ? a.x : Range{a.x.lo - 1.0, a.x.hi + 1.0});
  a.y = padded(a.y, c.log_y);

  Html s;
  const std::string id = "fig" + std::to_string(std::hash<std::string>{}(c.title + c.description) % 1000000007);
  s << "<figure>\n<svg viewBox=\"0 0 " << f.width << ' ' << f.height << "\" role=\"img\" aria-labelledby=\"" << id
    << "t " << id << "d\" xmlns=\"http://www.w3.org/2000/svg\">\n<title id=\"" << id << "t\">" << c.title
    << "</title>\n<desc id=\"" << id << "d\">" << c.description << "</desc>\n";
  s << "<rect x=\"" << f.left << "\" y=\"" << f.top << "\" width=\"" << f.width - f.left - f.right << "\" height=\""
    << f.height - f.top - f.bottom << "\" fill=\"none\" stroke=\"#444\"/>\n";
  // Ticks and grid.
  for (const double t : nice_ticks(a.x.lo, a.x.hi, f.x_ticks)) {
    const double x = a.px(t);
    s << "<line x1=\"" << num(x) << "\" y1=\"" << f.top << "\" x2=\"" << num(x) << "\" y2=\"" << f.height - f.bottom
      << "\" stroke=\"#e4e4e4\"/><text x=\"" << num(x) << "\" y=\"" << f.height - f.bottom + 16
      << "\" text-anchor=\"middle\">" << tick_label(t) << "</text>\n";
  }
  std::vector<double> yt;
  if (c.log_y) {
    // Decades; within less than two of them, also 2 and 5 times each.
    const bool fine = a.y.hi - a.y.lo < 2.0;
    for (double e = std::floor(a.y.lo); e <= std::ceil(a.y.hi); ++e) {
      for (const double m : {1.0, 2.0, 5.0}) {
        const double t = e + std::log10(m);
        if ((m == 1.0 || fine) && t >= a.y.lo && t <= a.y.hi) yt.push_back(t);
      }
    }
    if (yt.size() > 8 && !fine) {  // every other decade
      std::vector<double> fewer;
      for (std::size_t i = 0; i < yt.size(); i += 2) fewer.push_back(yt[i]);
      yt.swap(fewer);
    }
  } else {
    yt = nice_ticks(a.y.lo, a.y.hi, 6);
  }
  for (const double t : yt) {
    const double v = c.log_y ? std::pow(10.0, t) : t;
    const double y = a.py(v);
    s << "<line x1=\"" << f.left << "\" y1=\"" << num(y) << "\" x2=\"" << f.width - f.right << "\" y2=\"" << num(y)
      << "\" stroke=\"#e4e4e4\"/><text x=\"" << f.left - 6 << "\" y=\"" << num(y + 4) << "\" text-anchor=\"end\">"
      << tick_label(v) << "</text>\n";
  }
  s << "<text x=\"" << num((f.left + f.width - f.right) / 2) << "\" y=\"" << f.height - 8
    << "\" text-anchor=\"middle\">" << c.x_label << "</text>\n"
    << "<text transform=\"translate(16 " << num((f.top + f.height - f.bottom) / 2)
    << ") rotate(-90)\" text-anchor=\"middle\">" << c.y_label << "</text>\n";
  // Bands under the lines.
  for (const Band& b : c.bands) {
    std::vector<double> x = b.x, y = b.hi;
    for (std::size_t i = b.x.size(); i-- > 0;) {
      x.push_back(b.x[i]);
      y.push_back(b.lo[i]);
    }
    const std::string d = path_of(a, x, y);
    if (!d.empty()) s << "<path d=\"" << d << "Z\" fill=\"" << color(b.color) << "\" fill-opacity=\"0.18\" stroke=\"none\"/>\n";
  }
  for (const Line& l : c.lines) {
    if (l.points) {
      for (std::size_t i = 0; i < l.x.size() && i < l.y.size(); ++i) {
        if (!std::isfinite(l.x[i]) || !a.shows(l.y[i])) continue;
        s << "<circle cx=\"" << num(a.px(l.x[i])) << "\" cy=\""
          << num(std::clamp(a.py(l.y[i]), f.top, f.height - f.bottom)) << "\" r=\"2.5\" fill=\"" << color(l.color)
          << "\"/>";
      }
      s << "\n";
      continue;
    }
    const std::string d = path_of(a, l.x, l.y);
    if (d.empty()) continue;
    s << "<path d=\"" << d << "\" fill=\"none\" stroke=\"" << color(l.color) << "\" stroke-width=\"1.3\"";
    if (l.dashed) s << " stroke-dasharray=\"5 3\"";
    s << "/>\n";
  }
  s << "</svg>\n<figcaption>" << c.title;
  // The legend, in the caption: text a reader can select and a printer keeps.
  if (!c.lines.empty()) {
    s << "<span class=\"legend\">";
    for (const Line& l : c.lines) {
      if (l.label.empty()) continue;
      // A dashed line's swatch is dashed too (it was a solid block, unlike the line it names).
      if (l.dashed) {
        s << "<span><i style=\"height:0;border-top:.22em dashed " << color(l.color) << "\"></i>" << l.label << "</span>";
      } else {
        s << "<span><i style=\"background:" << color(l.color) << "\"></i>" << l.label << "</span>";
      }
    }
    s << "</span>";
  }
  s << "</figcaption>\n</figure>\n";
  return std::move(s).done();
}

}  // namespace elbench::report
