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

/// The file extension of a format, with its dot: ".csv", ".npy".
inline const char* extension(TraceFormat f) { return f == TraceFormat::csv ? ".csv" : ".npy"; }

/// A trace at PATH (without extension: the format adds it) for n joints and
/// `adaptive_size` estimates; throws std::runtime_error when it cannot be made.
std::unique_ptr<TraceFile> make_trace(TraceFormat format, const std::string& path, int dofs, int adaptive_size);

}  // namespace elbench::metrics
