// A small seeded random generator with the same stream on every platform (std::normal_distribution
// is implementation-defined): xoshiro256** seeded through splitmix64, normals by Box-Muller.
#pragma once

#include <cstdint>

namespace cohort::vision {

class Rng {
 public:
  Rng() { reseed(0); }
  explicit Rng(std::uint64_t seed) { reseed(seed); }
  void reseed(std::uint64_t seed);
  std::uint64_t next();
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Standard normal.
  double normal();

 private:
  std::uint64_t s_[4] = {};
  double spare_ = 0;
  bool has_spare_ = false;
};

}  // namespace cohort::vision
