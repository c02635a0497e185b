#include "elbench/report/motion_view.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "elbench/report/report_inputs.hpp"

namespace elbench::report {
namespace {

using nlohmann::json;

/// A summary's drawing is bounded as elbench writes it (121 frames of at
/// most 34 points); past these it is not elbench's, and is refused.
constexpr std::size_t kMaxFrames = 1000, kMaxPoints = 64;
constexpr double kWidth = 260.0, kPad = 12.0;  // one law's drawing, in SVG units

struct Drawing {
  std::string law;
  std::vector<double> t;
  std::vector<std::vector<std::array<double, 3>>> frames;  ///< the skeleton's points per frame
  std::vector<std::array<double, 3>> reference;            ///< the reference's tip per frame
};

double finite_number(const json& j, const std::string& where) {
  if (!j.is_number() || !std::isfinite(j.get<double>())) throw InputError(where + ": not a finite number");
  return j.get<double>();
}

std::array<double, 3> point(const json& list, std::size_t at, const std::string& where) {
  return {finite_number(list[at], where), finite_number(list[at + 1], where), finite_number(list[at + 2], where)};
}

/// A controller's `motion` block, checked: its frames and points within the
/// bounds, every coordinate a finite number, one point count for all frames.
Drawing read_drawing(const json& c, const std::string& law, const std::string& path) {
  const json& m = c["motion"];
  const std::string where = path + ": controller " + law + ": motion";
  if (!m.is_object() || !m.contains("t") || !m["t"].is_array() || !m.contains("skeleton_m") ||
      !m["skeleton_m"].is_array() || !m.contains("reference_tip_m") || !m["reference_tip_m"].is_array()) {
    throw InputError(where + ": not a motion block as elbench writes it (t, skeleton_m, reference_tip_m)");
  }
  const json& t = m["t"];
  const json& frames = m["skeleton_m"];
  const json& reference = m["reference_tip_m"];
  if (t.size() > kMaxFrames || frames.size() != t.size() || reference.size() != t.size()) {
    throw InputError(where + ": " + std::to_string(t.size()) + " times for " + std::to_string(frames.size()) +
                     " frames and " + std::to_string(reference.size()) + " reference points (at most " +
                     std::to_string(kMaxFrames) + ", one of each per time)");
  }
  Drawing d{law, {}, {}, {}};
  for (std::size_t k = 0; k < t.size(); ++k) {
    d.t.push_back(finite_number(t[k], where + ".t"));
    const json& f = frames[k];
    if (!f.is_array() || f.size() % 3 != 0 || f.size() / 3 > kMaxPoints || f.size() < 6 ||
        (k && f.size() != frames[0].size())) {
      throw InputError(where + ".skeleton_m[" + std::to_string(k) + "]: not 2 to " + std::to_string(kMaxPoints) +
                       " points of x, y, z, as many as every other frame's");
    }
    std::vector<std::array<double, 3>> points;
    for (std::size_t i = 0; i < f.size(); i += 3) points.push_back(point(f, i, where + ".skeleton_m"));
    d.frames.push_back(std::move(points));
    if (!reference[k].is_array() || reference[k].size() != 3) {
      throw InputError(where + ".reference_tip_m[" + std::to_string(k) + "]: not a point x, y, z");
    }
    d.reference.push_back(point(reference[k], 0, where + ".reference_tip_m"));
  }
  return d;
}

/// The two base axes along which the arms move the most, and the box they span.
struct View {
  int a = 0, b = 2;
  double lo_a = 0, lo_b = 0, scale = 1, height = kWidth;
};

View view_of(const std::vector<Drawing>& drawings) {
  std::array<double, 3> lo, hi;
  lo.fill(std::numeric_limits<double>::infinity());
  hi.fill(-std::numeric_limits<double>::infinity());
  const auto take = [&](const std::array<double, 3>& p) {
    for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], p[i]), hi[i] = std::max(hi[i], p[i]);
  };
  for (const Drawing& d : drawings) {
    for (const auto& f : d.frames) std::for_each(f.begin(), f.end(), take);
    std::for_each(d.reference.begin(), d.reference.end(), take);
  }
  std::array<int, 3> axes{0, 1, 2};
  std::sort(axes.begin(), axes.end(), [&](int x, int y) { return hi[x] - lo[x] > hi[y] - lo[y]; });
  View v;
  v.a = std::min(axes[0], axes[1]);  // the base's order: x before y before z
  v.b = std::max(axes[0], axes[1]);
  const double span_a = std::max(hi[v.a] - lo[v.a], 1e-3), span_b = std::max(hi[v.b] - lo[v.b], 1e-3);
  v.scale = (kWidth - 2 * kPad) / std::max(span_a, span_b);  // one scale for both axes: lengths as they are
  v.lo_a = lo[v.a] - 0.5 * (std::max(span_a, span_b) - span_a);
  v.lo_b = lo[v.b];
  v.height = span_b * v.scale + 2 * kPad;
  return v;
}

constexpr const char* kAxisNames[] = {"x", "y", "z"};

}  // namespace

Markup motion_section(const json& summary, const std::string& path) {
  std::vector<Drawing> drawings;
  const json& controllers = summary["controllers"];
  if (!controllers.is_array()) return {};
  for (const json& c : controllers) {
    if (!c.is_object() || !c.contains("motion") || c["motion"].is_null()) continue;
    drawings.push_back(read_drawing(c, c.contains("name") && c["name"].is_string() ? c["name"].get<std::string>() : "",
                                    path));
  }
  if (drawings.empty()) return {};
  // A run that ended early has fewer frames: past its end it stays at its last.
  const Drawing& longest = *std::max_element(drawings.begin(), drawings.end(),
                                             [](const Drawing& a, const Drawing& b) { return a.t.size() < b.t.size(); });
  const std::size_t frames = longest.t.size();
  const View v = view_of(drawings);
  const auto x = [&](const std::array<double, 3>& p) { return kPad + (p[v.a] - v.lo_a) * v.scale; };
  const auto y = [&](const std::array<double, 3>& p) { return v.height - kPad - (p[v.b] - v.lo_b) * v.scale; };
  Html h;
  h << "<h3>The arm moving</h3>\n<p>Each law's arm as a stick figure (base, joints, tip) seen along the base's "
    << kAxisNames[3 - v.a - v.b] << " axis, " << kAxisNames[v.a] << " to the right, " << kAxisNames[v.b]
    << " up, one scale for both; the reference's tip path dashed, the law's tip path thin. Drag the slider to move "
       "every law to the same time; a run that ended early stays where it ended.</p>\n<p class=\"motion-control\"><input type=\"range\" min=\"0\" max=\""
    << static_cast<double>(frames - 1) << "\" value=\"0\" step=\"1\" aria-label=\"time\"> <output>t = "
    << longest.t.front() << " s</output></p>\n<div class=\"motion\">\n";
  for (const Drawing& d : drawings) {
    h << "<figure><svg viewBox=\"0 0 " << kWidth << " " << v.height << "\" role=\"img\"><title>" << d.law
      << ": the arm moving</title><desc>" << d.law << "'s arm at " << static_cast<double>(d.frames.size())
      << " times of its run, one shown at a time, with the reference's tip path and its own</desc>\n<polyline class=\"ref\" fill=\"none\" stroke=\"#888\" stroke-dasharray=\"4 3\" points=\"";
    for (const auto& p : d.reference) h << x(p) << "," << y(p) << " ";
    h << "\"/>\n<polyline fill=\"none\" stroke=\"#1f77b4\" stroke-width=\"0.6\" points=\"";
    for (const auto& f : d.frames) h << x(f.back()) << "," << y(f.back()) << " ";
    h << "\"/>\n";
    for (std::size_t k = 0; k < d.frames.size(); ++k) {
      h << "<g class=\"frame\" data-t=\"" << longest.t[std::min(k, frames - 1)] << "\"";
      if (k) h << " style=\"display:none\"";  // a literal: Html escapes a const char* as text
      h << "><polyline fill=\"none\" stroke=\"#222\" stroke-width=\"2.5\" stroke-linejoin=\"round\" points=\"";
      for (const auto& p : d.frames[k]) h << x(p) << "," << y(p) << " ";
      h << "\"/>";
      for (const auto& p : d.frames[k]) h << "<circle cx=\"" << x(p) << "\" cy=\"" << y(p) << "\" r=\"2.5\" fill=\"#d62728\"/>";
      h << "</g>\n";
    }
    h << "</svg><figcaption>" << d.law << "</figcaption></figure>\n";
  }
  h << "</div>\n";
  return std::move(h).done();
}

Markup margin_heatmap(const json& summary) {
  const json& controllers = summary["controllers"];
  const json& joints = summary["joints"];
  if (!controllers.is_array() || !joints.is_array() || controllers.empty()) return {};
  Html h;
  h << "<h3>Margins, law by joint</h3>\n<table class=\"heat\"><caption>The bound's margin over the window, 1 − "
       "max |e|/b per law and joint: 1 (green) never near the bound, 0 at it, below 0 (red) outside; — where the "
       "run gave none</caption>\n<thead><tr><th>controller</th>";
  for (const json& j : joints) h << "<th>" << (j.is_string() ? j.get<std::string>() : std::string()) << "</th>";
  h << "</tr></thead>\n<tbody>\n";
  for (const json& c : controllers) {
    h << "<tr><td>" << (c.contains("name") && c["name"].is_string() ? c["name"].get<std::string>() : std::string())
      << "</td>";
    const json* margins = c.contains("metrics") && c["metrics"].is_object() && c["metrics"].contains("bound_margin")
                              ? &c["metrics"]["bound_margin"]
                              : nullptr;
    for (std::size_t j = 0; j < joints.size(); ++j) {
      const bool known = margins && margins->is_array() && j < margins->size() && (*margins)[j].is_number() &&
                         std::isfinite((*margins)[j].get<double>());
      if (!known) {
        h << "<td data-v=\"-1e300\">—</td>";
        continue;
      }
      const double m = (*margins)[j].get<double>();
      // Green at 1, white at 0.5, red at 0 and below: the colour says how near the bound the law came.
      const double s = std::clamp(m, 0.0, 1.0);
      const int red = s < 0.5 ? 255 : static_cast<int>(std::lround(255 - 2 * (s - 0.5) * 155));
      const int green = s < 0.5 ? static_cast<int>(std::lround(100 + 2 * s * 155)) : 255;
      const int blue = s < 0.5 ? static_cast<int>(std::lround(100 + 2 * s * 155)) : static_cast<int>(std::lround(255 - 2 * (s - 0.5) * 155));
      char style[64];
      std::snprintf(style, sizeof style, "background:rgb(%d,%d,%d)", red, green, blue);
      char value[32];
      std::snprintf(value, sizeof value, "%.3g", m);
      h << "<td data-v=\"" << m << "\" style=\"" << std::string(style) << "\">" << std::string(value) << "</td>";
    }
    h << "</tr>\n";
  }
  h << "</tbody></table>\n";
  return std::move(h).done();
}

}  // namespace elbench::report
