// The project's own random numbers: the standard library's distributions differ between
// implementations, so every draw here is defined by this file alone. One Rng per purpose
// (noise, keeper, gait slip), each split from the episode seed by name.
#pragma once

#include <cstdint>
#include <string_view>

namespace spotkick {

/// 64-bit FNV-1a of BYTES, continuing from H (for seeds derived from names).
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = 0xcbf29ce484222325ULL);

/// SplitMix64 finaliser: a good 64-bit mix of X.
std::uint64_t mix64(std::uint64_t x);

/// xoshiro256** with portable uniform and normal draws.
class Rng {
 public:
  explicit Rng(std::uint64_t seed);
  /// A generator for PURPOSE, independent of the others split from the same seed.
  static Rng split(std::uint64_t seed, std::string_view purpose);

  std::uint64_t next_u64();
  /// Uniform in [0, 1) with 53 random bits.
  double uniform();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi);
  /// Standard normal by Box-Muller (the second value is cached).
  double normal();
  double normal(double mean, double stddev) { return mean + stddev * normal(); }

 private:
  std::uint64_t s_[4];
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace spotkick
