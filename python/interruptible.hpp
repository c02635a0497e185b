// Long work from Python that Ctrl-C stops: with the GIL released, Python
// runs its signal handlers only when some thread asks it to, so the work
// runs on a thread of its own while the calling thread asks every 50 ms.
// Leaving Python stops it too: a run in flight on a daemon thread would
// otherwise be cut down mid-C++ at finalization (abort, exit 134).
#pragma once

#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <exception>
#include <optional>
#include <thread>

namespace elbench::python {

/// Set when Python exits (stop_work_in_flight, at atexit): work in flight stops.
inline std::atomic<bool> exiting{false};
/// Calls of interruptible() whose thread has not yet taken the GIL back.
inline std::atomic<int> in_flight{0};

/// At Python's exit, before its threads are cut down: stops the work in
/// flight and waits, the GIL released, until every such call has its
/// thread back in Python (at most 30 s: a run stops within about a second).
inline void stop_work_in_flight() {
  exiting = true;
  pybind11::gil_scoped_release release;
  for (int k = 0; k < 3000 && in_flight > 0; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(10));
}

/// Runs work(&cancel) on a worker thread; the caller's thread (Python's
/// main thread) checks for signals meanwhile. On KeyboardInterrupt it sets
/// `cancel`, waits for the work to stop (the runs throw at their next
/// logged sample, within about a second), and raises it in Python. Else the
/// work's result or exception comes back. Called with the GIL held.
template <class Work>
auto interruptible(Work&& work) -> decltype(work(static_cast<const std::atomic<bool>*>(nullptr))) {
  using Result = decltype(work(static_cast<const std::atomic<bool>*>(nullptr)));
  std::atomic<bool> cancel{false}, done{false};
  std::optional<Result> result;
  std::exception_ptr error;
  bool interrupted = false, stopped = false;
  // Counted from before the GIL is let go until after it is taken back (this
  // guard's end): exit waits for exactly that.
  struct InFlight {
    InFlight() { ++in_flight; }
    ~InFlight() { --in_flight; }
  } counted;
  {
    pybind11::gil_scoped_release release;  // the work's Python laws take it per call
    std::thread worker([&] {
      try {
        result.emplace(work(&cancel));
      } catch (...) {
        error = std::current_exception();
      }
      done = true;
    });
    while (!done) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      if (exiting) {  // Python is leaving: stop, without taking the GIL its exit holds
        stopped = cancel = true;
        break;
      }
      pybind11::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) {  // a handler raised (KeyboardInterrupt): it stays set
        interrupted = true;
        cancel = true;
        break;
      }
    }
    worker.join();
  }
  if (interrupted) throw pybind11::error_already_set();
  if (stopped) {  // the thread ends quietly: SystemExit is what threading ignores
    PyErr_SetString(PyExc_SystemExit, "elbench: stopped, Python is exiting");
    throw pybind11::error_already_set();
  }
  if (error) std::rethrow_exception(error);
  return std::move(*result);
}

}  // namespace elbench::python
