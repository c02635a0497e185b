// Gaussian numbers addressed by a counter instead of drawn from a stream:
// the value at (seed, stream, tick, index) depends on those four numbers
// alone, so every controller of a run sees the same noise whatever it does,
// whichever thread runs it and whenever it stops. The mixing is SplitMix64's
// finalizer (Steele, Lea & Flood, OOPSLA 2014) and the transform Box–Muller,
// both written here, so the numbers are the same with any standard library
// (std::normal_distribution's are not).
#pragma once

#include <cmath>
#include <cstdint>

namespace elbench {

/// SplitMix64's output function: a bijection of 64-bit words that mixes
/// every input bit into every output bit.
inline std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// 64 random bits at (seed, stream, tick, index).
inline std::uint64_t counter_bits(std::uint64_t seed, std::uint64_t stream, std::uint64_t tick, std::uint64_t index) {
  return mix64(mix64(mix64(mix64(seed) ^ stream) ^ tick) ^ index);
}

/// A uniform number on [0, 1) at (seed, stream, tick, index): the top 53 bits.
inline double counter_uniform(std::uint64_t seed, std::uint64_t stream, std::uint64_t tick, std::uint64_t index) {
  return static_cast<double>(counter_bits(seed, stream, tick, index) >> 11) * 0x1.0p-53;
}

/// A standard normal number (mean 0, variance 1) at (seed, stream, tick, index).
inline double counter_gaussian(std::uint64_t seed, std::uint64_t stream, std::uint64_t tick, std::uint64_t index) {
  const std::uint64_t h = counter_bits(seed, stream, tick, index);
  const std::uint64_t h2 = mix64(h);
  // Uniforms on (0, 1) and [0, 1) from the top 53 bits of each word.
  const double u1 = (static_cast<double>(h >> 11) + 0.5) * 0x1.0p-53;
  const double u2 = static_cast<double>(h2 >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace elbench
