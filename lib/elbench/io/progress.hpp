// Progress of long work on stderr: a study of a 7-joint arm ran 216 s in
// silence. On a terminal, one live line (done/total, rate, ETA) redrawn at
// most ten times a second; in a log (a pipe, a file, a Slurm job), a line
// every five seconds at most, so short commands print nothing. No C++
// progress library is packaged in Debian (indicators, tqdm.cpp are not), and
// this is sixty lines.
#pragma once

#include <cstddef>
#include <functional>
#include <mutex>
#include <ostream>
#include <string>

namespace elbench::io {

enum class ProgressStyle { off, live, lines };

/// The style for a command: off when `silenced` (--no-progress) or
/// ELBENCH_PROGRESS is 0 or off; live or lines when it says so; else live
/// on a terminal and lines elsewhere. Throws std::invalid_argument for
/// another value of ELBENCH_PROGRESS.
ProgressStyle progress_style(bool silenced);

/// Counts units of work as they finish, from any thread, and shows them.
class Progress {
 public:
  /// `unit`: what is counted ("runs"); `now`: seconds on a steady clock
  /// (a test's own clock; the steady clock by default).
  Progress(std::string unit, std::size_t total, ProgressStyle style, std::ostream& out,
           std::function<double()> now = {});
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  ~Progress() { finish(); }

  /// `count` more units done (one by default); `replayed`: read back, not
  /// worked (a resumed journal's), so counted in done but not in the rate.
  void step(std::size_t count = 1, bool replayed = false);
  /// Clears the live line (the table follows on stdout); idempotent.
  void finish();

 private:
  void show(double t);

  std::string unit_;
  std::size_t total_, done_ = 0, replayed_ = 0;
  ProgressStyle style_;
  std::ostream& out_;
  std::function<double()> now_;
  double start_, shown_ = -1e300;
  bool drawn_ = false;  ///< a live line is on the terminal
  std::mutex mutex_;
};

}  // namespace elbench::io
