#include "elbench/report/report_inputs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "elbench/base/printable.hpp"
#include "elbench/base/read_file.hpp"
#include "elbench/io/json_summary.hpp"
#include "elbench/metrics/npy_reader.hpp"

namespace elbench::report {
namespace fs = std::filesystem;
namespace {

/// The cells of one CSV line (elbench writes no quoted cells but its
/// message column, which may be quoted and hold commas).
std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '"') {
      if (quoted && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else {
        quoted = !quoted;
      }
    } else if (c == ',' && !quoted) {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

nlohmann::json parse_json(const std::string& text, const std::string& path) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not JSON (" + e.what() + ")");
  }
}

bool is_run_summary(const nlohmann::json& j) { return j.is_object() && j.contains("controllers") && j.contains("joints"); }
bool is_tune_summary(const nlohmann::json& j) { return j.is_object() && j.contains("laws") && j.contains("budget_simulations"); }
bool is_suite_summary(const nlohmann::json& j) { return j.is_object() && j.contains("suite") && j.contains("ranking"); }
bool is_sweep_summary(const nlohmann::json& j) { return j.is_object() && j.contains("groups") && j.contains("runs"); }

/// Refuses a name from `summary` that could not be a file's name in its
/// folder: empty, "." or "..", a separator, or a control character.
void check_plain_name(const std::string& name, const std::string& summary) {
  const bool plain = !name.empty() && name != "." && name != ".." &&
                     std::none_of(name.begin(), name.end(), [](char c) {
                       return c == '/' || c == '\\' || static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
                     });
  if (!plain) {
    throw InputError(summary + ": the name '" + printable(name) +
                     "' cannot name a file in its folder (a name from a summary is a plain file name)");
  }
}

/// `dir`/`name``suffix`, a file the input names: `name` must be plain and the
/// file, its links followed, must lie inside `dir`. "" when there is no such file.
std::string file_named_by(const fs::path& dir, const std::string& name, const std::string& suffix,
                          const std::string& summary) {
  check_plain_name(name, summary);
  std::error_code ec, dir_ec, file_ec;
  const fs::path file = dir / (name + suffix);
  if (!fs::is_regular_file(file, ec)) return "";
  const fs::path inside = fs::weakly_canonical(dir, dir_ec), real = fs::weakly_canonical(file, file_ec);
  const auto rel = real.lexically_relative(inside);
  if (dir_ec || file_ec || rel.empty() || *rel.begin() == "..") {
    throw InputError(file.string() + ": leads outside its folder " + dir.string() + " (a link); refused");
  }
  return file.string();
}

/// The journal of a tune summary's law whose search it kept:
/// evaluations-LAW, or with several searches evaluations-LAW-seedS (S the
/// kept search's seed, a whole number, else none is read).
std::string journal_stem(const nlohmann::json& law) {
  const std::string stem = "evaluations-" + law.value("name", std::string());
  const auto searches = law.find("searches");
  if (searches == law.end() || !searches->is_array() || searches->size() < 2) return stem;
  const auto kept = law.find("kept_search");
  if (kept == law.end() || !kept->is_number_unsigned() || kept->get<std::size_t>() >= searches->size()) return stem;
  const auto& search = (*searches)[kept->get<std::size_t>()];
  if (!search.is_object() || !search.contains("seed") || !search["seed"].is_number_unsigned()) return stem;
  return stem + "-seed" + std::to_string(search["seed"].get<std::uint64_t>());
}

}  // namespace

Input recognised_input(const std::string& path);

const std::vector<double>* NumericCsv::find(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return &columns[i];
  }
  return nullptr;
}

int TextCsv::index(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<int>(i);
  }
  return -1;
}

std::string read_recorded(const std::string& path, std::vector<ReadFile>& files) {
  std::string s;
  try {
    s = read_regular_file(path);  // bounded, and a FIFO is refused at once
  } catch (const std::runtime_error& e) {
    throw InputError(e.what());
  }
  files.push_back({path, s.size(), io::sha256_hex(s)});
  return s;
}

NumericCsv parse_numeric_csv(const std::string& text, const std::string& path) {
  NumericCsv out;
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw InputError(path + ": empty, expected a CSV header");
  out.names = cells_of(line);
  out.columns.resize(out.names.size());
  for (long n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    const char* p = line.c_str();
    for (std::size_t k = 0; k < out.names.size(); ++k) {
      char* end = nullptr;
      const double v = std::strtod(p, &end);
      const bool number = end != p;
      out.columns[k].push_back(number ? v : std::nan(""));
      p = number ? end : p;
      while (*p && *p != ',') ++p;  // a cell that is not a number
      if (k + 1 < out.names.size()) {
        if (*p != ',') throw InputError(path + ":" + std::to_string(n) + ": expected " + std::to_string(out.names.size()) + " cells");
        ++p;
      }
    }
    if (*p) throw InputError(path + ":" + std::to_string(n) + ": more cells than the header's " + std::to_string(out.names.size()));
  }
  return out;
}

NumericCsv read_trace(const std::string& path, std::vector<ReadFile>& files) {
  const std::string bytes = read_recorded(path, files);
  if (fs::path(path).extension() != ".npy") return parse_numeric_csv(bytes, path);
  try {
    metrics::NpyColumns npy = metrics::read_npy_trace(bytes, path);
    return {std::move(npy.names), std::move(npy.columns)};
  } catch (const std::runtime_error& e) {
    throw InputError(e.what());
  }
}

TextCsv parse_text_csv(const std::string& text, const std::string& path) {
  TextCsv out;
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw InputError(path + ": empty, expected a CSV header");
  out.names = cells_of(line);
  for (long n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    out.rows.push_back(cells_of(line));
    if (out.rows.back().size() != out.names.size()) {
      throw InputError(path + ":" + std::to_string(n) + ": " + std::to_string(out.rows.back().size()) +
                       " cells, the header has " + std::to_string(out.names.size()));
    }
  }
  return out;
}

Input read_input(const std::string& path) {
  try {
    return recognised_input(path);
  } catch (const nlohmann::json::exception& e) {  // a name that is no text, a list that is no list: edited
    throw InputError(path + ": not a summary as elbench writes it (" + e.what() + ")");
  }
}

Input recognised_input(const std::string& path) {
  Input in;
  in.path = path;
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) {
    in.summary = parse_json(read_recorded(path, in.files), path);
    if (!is_run_summary(in.summary)) {
      throw InputError(path + ": not a run's JSON summary (elbench run --json FILE); give a sweep's or a tune's "
                       "folder, not its summary.json");
    }
    in.kind = InputKind::run;
    in.tables.assign(in.summary["controllers"].size(), "");
    return in;
  }
  if (!fs::is_directory(path, ec)) throw InputError(path + ": no such file or folder");
  const fs::path dir(path);
  const fs::path summary = dir / "summary.json";
  if (!fs::is_regular_file(summary, ec) || file_named_by(dir, "summary", ".json", path).empty()) {
    throw InputError(path + ": no summary.json: expected a run's trace folder (run --csv DIR), a sweep's, a tune's or a suite's folder");
  }
  in.summary = parse_json(read_recorded(summary.string(), in.files), summary.string());
  if (is_run_summary(in.summary)) {
    in.kind = InputKind::run;
    for (const auto& c : in.summary["controllers"]) {  // a --csv or an --npy folder
      const std::string name = c.value("name", std::string());
      const std::string csv = file_named_by(dir, name, ".csv", summary.string());
      in.tables.push_back(!csv.empty() ? csv : file_named_by(dir, name, ".npy", summary.string()));
    }
  } else if (is_tune_summary(in.summary)) {
    in.kind = InputKind::tune;
    for (const auto& law : in.summary["laws"]) {
      check_plain_name(law.value("name", std::string()), summary.string());
      in.tables.push_back(file_named_by(dir, journal_stem(law), ".csv", summary.string()));
    }
  } else if (is_suite_summary(in.summary)) {
    in.kind = InputKind::suite;
  } else if (is_sweep_summary(in.summary)) {
    in.kind = InputKind::sweep;
    const std::string runs = file_named_by(dir, "runs", ".csv", summary.string());
    if (runs.empty()) throw InputError(path + ": a sweep folder without runs.csv");
    in.tables.push_back(runs);
  } else {
    throw InputError(summary.string() + ": not the summary of a run, a sweep, a tune or a suite");
  }
  return in;
}

}  // namespace elbench::report
