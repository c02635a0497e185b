// What `elbench report` reads: a run (its JSON summary, alone or in the
// trace folder that `run --csv DIR` writes beside its CSVs), a sweep, a
// tune or a suite folder, recognised by what they hold, each file checksummed as
// it is read.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace elbench::report {

/// A bad input: "PATH: what is wrong" (the command exits 2 with it).
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class InputKind { run, sweep, tune, suite };

/// A file as read: its path, size and SHA-256, for the report's provenance.
struct ReadFile {
  std::string path;
  std::uintmax_t bytes = 0;
  std::string sha256;
};

/// A CSV's columns by name, every cell a number (NaN where the cell is not one).
struct NumericCsv {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  /// The column called `name`, or nullptr.
  const std::vector<double>* find(const std::string& name) const;
};

/// A CSV's cells as text, row by row.
struct TextCsv {
  std::vector<std::string> names;
  std::vector<std::vector<std::string>> rows;
  /// The index of column `name`, or -1.
  int index(const std::string& name) const;
};

struct Input {
  InputKind kind = InputKind::run;
  std::string path;        ///< as given
  nlohmann::json summary;  ///< the run's JSON, or the folder's summary.json
  std::vector<ReadFile> files;
  /// run: per controller of the summary, its trace, NAME.csv or NAME.npy
  /// ("" when the input has none); tune: per law, its journal evaluations-LAW.csv.
  std::vector<std::string> tables;
};

/// Recognises and reads `path`. Throws InputError naming the path and what
/// was expected of it.
Input read_input(const std::string& path);

/// Reads `path` whole and records it in `files`. Throws InputError.
std::string read_recorded(const std::string& path, std::vector<ReadFile>& files);

/// Parses CSV text (a header line, then rows of as many cells). Throws
/// InputError naming `path` and the line for a row of another width.
NumericCsv parse_numeric_csv(const std::string& text, const std::string& path);
TextCsv parse_text_csv(const std::string& text, const std::string& path);

/// A run's trace, a .csv or a .npy file (metrics/npy_reader), read and
/// recorded in `files`. Throws InputError.
NumericCsv read_trace(const std::string& path, std::vector<ReadFile>& files);

}  // namespace elbench::report
