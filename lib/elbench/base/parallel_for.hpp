// Independent work items on a few threads, results by index: the one thread
// pool of elbench (a study's controllers, a sweep's runs).
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <system_error>
#include <thread>
#include <vector>

namespace elbench {

/// Threads to use for `items` work items: `requested` (0: one per core),
/// at least 1 and at most one per item.
inline std::size_t thread_count(unsigned requested, std::size_t items) {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  return std::max<std::size_t>(1, std::min<std::size_t>(requested ? requested : cores, items));
}

/// Calls work(i) once for every i in [0, n) on `threads` threads, the
/// caller's among them. Items are independent, so results written by index
/// do not depend on the thread count. After all threads have joined, the
/// exception of the lowest failing index (if any) is rethrown.
template <class Work>
void parallel_for(std::size_t n, std::size_t threads, Work&& work) {
  std::vector<std::exception_ptr> errors(n);
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t i; (i = next++) < n;) {
      try {
        work(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t k = 1; k < threads; ++k) {
    // A thread the system cannot start (a process or memory limit) leaves
    // its share to the threads that did start, the caller's at least: the
    // work is done, more slowly, instead of std::terminate on the way out.
    try {
      pool.emplace_back(worker);
    } catch (const std::system_error&) {
      break;
    }
  }
  worker();
  for (auto& t : pool) t.join();
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

}  // namespace elbench
