#include "elbench/report/html.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace elbench::report {
namespace {

// Readable on a laptop and on paper: a measure of about 100 characters,
// tables that scroll on their own, contrast above WCAG AA (#222 on white).
constexpr const char* kStyle = R"(
body{font:15px/1.45 system-ui,-apple-system,"Segoe UI",Roboto,sans-serif;color:#222;background:#fff;
  max-width:1100px;margin:0 auto;padding:0 1.2em 3em}
h1{font-size:1.6em;margin:.8em 0 .2em}h2{font-size:1.3em;margin-top:2em;border-bottom:1px solid #ccc}
h3{font-size:1.1em;margin-top:1.5em}
nav ul{columns:2;padding-left:1.2em}
.scroll{overflow-x:auto}
table{border-collapse:collapse;margin:.6em 0 1.2em;font-size:.88em}
caption{text-align:left;font-weight:600;padding:.3em 0}
th,td{border:1px solid #bbb;padding:.2em .45em;text-align:left;vertical-align:top}
td.n{text-align:right;font-variant-numeric:tabular-nums}
th{background:#eef1f5;cursor:pointer}th[aria-sort]::after{content:" \2195";color:#555}
tr:nth-child(even) td{background:#f7f7f7}
figure{margin:1em 0 1.6em;break-inside:avoid}svg{width:100%;height:auto;font-size:12px}
figcaption{font-size:.9em}.legend{display:block;margin-top:.2em}
.legend span{display:inline-block;margin-right:1em}.legend i{display:inline-block;width:1.6em;height:.35em;
  vertical-align:middle;margin-right:.35em}
pre{background:#f4f4f4;padding:.6em;overflow-x:auto;font-size:.85em;white-space:pre-wrap}
dl{display:grid;grid-template-columns:max-content auto;gap:.15em 1em}dt{font-weight:600}dd{margin:0}
.bad{color:#a00000;font-weight:600}.good{color:#006400}
@media print{body{max-width:none;font-size:11pt}th{cursor:auto}nav{display:none}.scroll{overflow:visible}}
)";

// Sorting by a click, the page's only script; without it the tables read
// as written.
constexpr const char* kScript = R"(
document.querySelectorAll("table").forEach(function (table) {
  table.querySelectorAll("th").forEach(function (th, column) {
    th.setAttribute("aria-sort", "none");
    th.addEventListener("click", function () {
      var up = th.getAttribute("aria-sort") !== "ascending";
      table.querySelectorAll("th").forEach(function (h) { h.setAttribute("aria-sort", "none"); });
      th.setAttribute("aria-sort", up ? "ascending" : "descending");
      var body = table.tBodies[0], rows = Array.prototype.slice.call(body.rows);
      rows.sort(function (a, b) {
        var x = a.cells[column], y = b.cells[column];
        var p = x.dataset.v, q = y.dataset.v, r;
        if (p !== undefined && q !== undefined) r = parseFloat(p) - parseFloat(q);
        else r = x.textContent.localeCompare(y.textContent);
        return up ? r : -r;
      });
      rows.forEach(function (row) { body.appendChild(row); });
    });
  });
});
)";

}  // namespace

std::string escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

Cell text_cell(std::string text) { return {std::move(text), 0.0, false}; }

Cell number_cell(double value, int digits) {
  if (!std::isfinite(value)) return {"—", std::numeric_limits<double>::max(), true};
  std::ostringstream s;
  s.precision(digits);
  s << value;
  return {s.str(), value, true};
}

std::string table_html(const Table& t) {
  std::ostringstream s;
  s << "<div class=\"scroll\"><table>\n<caption>" << escape(t.caption) << "</caption>\n<thead><tr>";
  for (const auto& h : t.headers) s << "<th scope=\"col\">" << escape(h) << "</th>";
  s << "</tr></thead>\n<tbody>\n";
  for (const auto& row : t.rows) {
    s << "<tr>";
    for (const Cell& c : row) {
      if (c.numeric) {
        std::ostringstream v;
        v.precision(17);
        v << c.sort_value;
        s << "<td class=\"n\" data-v=\"" << v.str() << "\">" << escape(c.text) << "</td>";
      } else {
        s << "<td>" << escape(c.text) << "</td>";
      }
    }
    s << "</tr>\n";
  }
  s << "</tbody></table></div>\n";
  return s.str();
}

std::string page(const std::string& title, const std::string& body) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
         // Nothing from the network, not even by mistake: the page is its own world.
         "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src 'unsafe-inline'; "
         "script-src 'unsafe-inline'; img-src data:\">\n<title>" +
         escape(title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n<main>\n<h1>" + escape(title) +
         "</h1>\n" + body + "</main>\n<script>" + kScript + "</script>\n</body>\n</html>\n";
}

}  // namespace elbench::report
