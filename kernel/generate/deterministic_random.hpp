// SPDX-License-Identifier: MIT
#pragma once
// Random numbers that are bit-identical on every platform. std::mt19937_64's
// output sequence is fixed by the C++ standard, but the std distributions
// (uniform_real_distribution, shuffle, ...) are implementation-defined, so the
// generators here turn the raw 64-bit words into numbers themselves, using only
// exactly rounded IEEE operations (no libm transcendental functions either).
#include <cstdint>
#include <random>

namespace granula::kernel {

using Rng = std::mt19937_64;

// Uniform in [0, 1): the top 53 bits of one word, scaled by 2^-53 (exact).
// Engine: Rng, or anything whose operator() returns 64 random bits.
template <class Engine>
double uniform_double(Engine& rng) {
  return static_cast<double>(static_cast<std::uint64_t>(rng()) >> 11) * 0x1.0p-53;
}

// Uniform in [lo, hi) (hi itself can come out by rounding when |lo| >> hi - lo).
template <class Engine>
double uniform_double(Engine& rng, double lo, double hi) {
  return lo + (hi - lo) * uniform_double(rng);
}

// Uniform integer in [0, n), n > 0, without modulo bias: words in the last,
// incomplete block of n are rejected.
template <class Engine>
std::uint64_t uniform_index(Engine& rng, std::uint64_t n) {
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;  // a multiple of n
  std::uint64_t word = static_cast<std::uint64_t>(rng());
  while (word >= limit) word = static_cast<std::uint64_t>(rng());
  return word % n;
}

}  // namespace granula::kernel
