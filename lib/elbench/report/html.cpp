#include "elbench/report/html.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <openssl/evp.h>
#include <sstream>

#include "elbench/report/report_inputs.hpp"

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
figcaption{font-size:.9em}.multiples{display:grid;grid-template-columns:repeat(auto-fill,minmax(320px,1fr));gap:0 1.5em}
.multiples figure{margin:.3em 0 1em}.legend{display:block;margin-top:.2em}
.legend span{display:inline-block;margin-right:1em}.legend i{display:inline-block;width:1.6em;height:.35em;
  vertical-align:middle;margin-right:.35em}
pre{background:#f4f4f4;padding:.6em;overflow-x:auto;font-size:.85em;white-space:pre-wrap}
dl{display:grid;grid-template-columns:max-content auto;gap:.15em 1em}dt{font-weight:600}dd{margin:0}
.bad{color:#a00000;font-weight:600}.good{color:#006400}
.motion{display:grid;grid-template-columns:repeat(auto-fill,minmax(230px,1fr));gap:.6em}
.motion figure{margin:0}.motion svg{border:1px solid #ddd}input[type=range]{width:60%;vertical-align:middle}
table.heat td{text-align:center}
@media print{body{max-width:none;font-size:11pt}th{cursor:auto}nav{display:none}.scroll{overflow:visible}}
)";

// Sorting by a click, and the motion view's slider: the page's only script;
// without it the tables read as written and each arm shows its first frame.
constexpr const char* kScript = R"(
document.querySelectorAll("input[type=range]").forEach(function (range) {
  var section = range.closest("section"), out = range.parentNode.querySelector("output");
  range.addEventListener("input", function () {
    var k = Number(range.value), t = null;
    section.querySelectorAll("div.motion svg").forEach(function (svg) {
      var frames = svg.querySelectorAll("g.frame"), shown = Math.min(k, frames.length - 1);
      frames.forEach(function (g, i) { g.style.display = i === shown ? "" : "none"; });
      if (frames.length === Number(range.max) + 1) t = frames[k].dataset.t;
    });
    if (out && t !== null) out.textContent = "t = " + t + " s";
  });
});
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

Html& Html::operator<<(const std::string& text) {
  const std::string safe = escape(text);
  return append(safe.data(), safe.size());
}

Html& Html::append(const char* text, std::size_t size) {
  if (out_.size() + size > kMaxPageBytes) {
    throw InputError("the report would pass " + std::to_string(kMaxPageBytes >> 20) +
                     " MiB of HTML (the bound on a page; what it shows comes from this input)");
  }
  out_.append(text, size);
  return *this;
}

Html& Html::number(double value, bool integral) {
  char text[32];
  std::snprintf(text, sizeof text, integral ? "%.0f" : "%g", value);  // %g: what an ostream writes by default
  return append(text, std::strlen(text));
}

Cell text_cell(std::string text) { return {std::move(text), 0.0, false}; }

Cell number_cell(double value, int digits) {
  if (!std::isfinite(value)) return {"—", std::numeric_limits<double>::max(), true};
  std::ostringstream s;
  s.precision(digits);
  s << value;
  return {s.str(), value, true};
}

Table::Table(std::string caption_text, std::vector<std::string> header_texts, std::vector<std::vector<Cell>> rows)
    : caption(std::move(caption_text)), headers(std::move(header_texts)) {
  for (auto& row : rows) add(std::move(row));
}

void Table::add(std::vector<Cell> row) {
  cells_ += row.size();
  if (cells_ > kMaxTableCells) {
    throw InputError("the table \"" + caption.substr(0, 60) + "…\" would pass " + std::to_string(kMaxTableCells) +
                     " cells (the bound on one table of a report)");
  }
  rows_.push_back(std::move(row));
}

Markup table_html(const Table& t) {
  Html s;
  s << "<div class=\"scroll\"><table>\n<caption>" << t.caption << "</caption>\n<thead><tr>";
  for (const auto& h : t.headers) s << "<th scope=\"col\">" << h << "</th>";
  s << "</tr></thead>\n<tbody>\n";
  for (const auto& row : t.rows()) {
    s << "<tr>";
    for (const Cell& c : row) {
      if (c.numeric) {
        char v[32];
        std::snprintf(v, sizeof v, "%.17g", c.sort_value);
        s << "<td class=\"n\" data-v=\"" << std::string(v) << "\">" << c.text << "</td>";
      } else {
        s << "<td>" << c.text << "</td>";
      }
    }
    s << "</tr>\n";
  }
  s << "</tbody></table></div>\n";
  return std::move(s).done();
}

std::string script_hash_source() {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  EVP_Digest(kScript, std::strlen(kScript), digest, &length, EVP_sha256(), nullptr);
  unsigned char base64[4 * ((EVP_MAX_MD_SIZE + 2) / 3) + 1];
  EVP_EncodeBlock(base64, digest, static_cast<int>(length));
  return "'sha256-" + std::string(reinterpret_cast<const char*>(base64)) + "'";
}

std::string page(const std::string& title, const Markup& body) {
  Html h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
       "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
       // Nothing from the network, not even by mistake: the page is its own
       // world; and no script runs but the one below, by its hash.
       "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src 'unsafe-inline'; "
       "script-src "
    << Markup{script_hash_source()} << "; img-src data:\">\n<title>" << title << "</title>\n<style>"
    << Markup{kStyle} << "</style>\n</head>\n<body>\n<main>\n<h1>" << title << "</h1>\n"
    << body << "</main>\n<script>" << Markup{kScript} << "</script>\n</body>\n</html>\n";
  return std::move(h).done().html;
}

}  // namespace elbench::report
