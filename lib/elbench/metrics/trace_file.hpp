// A per-controller trace file at the log rate: CSV text (csv_trace.hpp) or
// a NumPy array (npy_trace.hpp), the same columns either way.
#pragma once

#include <memory>
#include <string>

#include "elbench/sim/sample.hpp"

namespace elbench::metrics {

/// A trace being written sample by sample.
class TraceFile : public sim::SampleObserver {
 public:
  /// Flushes; throws std::runtime_error if any write failed (disk full).
  virtual void close() = 0;
};

enum class TraceFormat { csv, npy };

/// What a run keeps besides its metrics. How its trace is written: its format, and its rate (Hz; 0: every
/// logged sample). A rate below the log rate keeps every k-th logged
/// sample, k = round(log rate / rate), the first (t = 0) included: the
/// figures need far fewer points than the metrics (150 s of twelve laws at
/// 1 kHz are 196 MB of CSV; at 100 Hz, a tenth).
struct TraceSpec {
  TraceFormat format = TraceFormat::csv;
  double rate = 0.0;
  /// Keep the run's pose at evenly spaced times (experiment::MotionFrames),
  /// for the report's drawing of the arm moving; a study of thousands of
  /// runs that reports none leaves it off.
  bool motion = false;
};

/// Every `stride`-th sample of what it is given, from the first, to `to`.
class DecimatedSamples final : public sim::SampleObserver {
 public:
  DecimatedSamples(sim::SampleObserver& to, long stride) : to_(to), stride_(stride < 1 ? 1 : stride) {}
  void on_sample(const sim::Sample& s) override {
    if (count_++ % stride_ == 0) to_.on_sample(s);
  }

 private:
  sim::SampleObserver& to_;
  long stride_, count_ = 0;
};

/// The file extension of a format, with its dot: ".csv", ".npy".
inline const char* extension(TraceFormat f) { return f == TraceFormat::csv ? ".csv" : ".npy"; }

/// A trace at PATH (without extension: the format adds it) for n joints and
/// `adaptive_size` estimates; throws std::runtime_error when it cannot be made.
std::unique_ptr<TraceFile> make_trace(TraceFormat format, const std::string& path, int dofs, int adaptive_size);

}  // namespace elbench::metrics
