// Scratch a constant object's evaluation needs and concurrent runs cannot
// share (a law's QP workspace, its regressor's matrix): one per thread and
// key, built on that thread's first use, reused after (so the step loop
// does not allocate). Only for scratch every evaluation overwrites before
// it reads it: a thread's history must never reach a result, or results
// would depend on the thread count. (Where the sizes are small and fixed,
// the stack is better still: model/plant.cpp's Terms.)
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

namespace elbench {

/// This thread's T for `key` (a size, or sizes folded into one index),
/// built by make() the first time. Each call site's T and make are its own.
template <class T, class Make>
T& thread_scratch(std::size_t key, Make&& make) {
  thread_local std::vector<std::unique_ptr<T>> by_key;
  if (by_key.size() <= key) by_key.resize(key + 1);
  std::unique_ptr<T>& slot = by_key[key];
  if (!slot) slot = std::make_unique<T>(make());
  return *slot;
}

}  // namespace elbench
