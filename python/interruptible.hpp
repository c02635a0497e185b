// Long work from Python that Ctrl-C stops: with the GIL released, Python
// runs its signal handlers only when some thread asks it to, so the work
// runs on a thread of its own while the calling thread asks every 50 ms.
#pragma once

#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <exception>
#include <optional>
#include <thread>

namespace elbench::python {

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
  bool interrupted = false;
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
  if (error) std::rethrow_exception(error);
  return std::move(*result);
}

}  // namespace elbench::python
