// Portable random numbers: std::mt19937_64 with hand-written distributions, so a seed gives the
// same scene with every standard library.
#pragma once

#include <cstdint>
#include <random>

namespace affmap::synth {

/// A seeded generator whose draws do not depend on the standard library's distributions.
class Random {
 public:
  /// Starts the stream of this seed.
  explicit Random(uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1), 53 random bits.
  double Unit();
  /// Uniform in [low, high).
  double Uniform(double low, double high);
  /// Uniform integer in [low, high], both included.
  int UniformInt(int low, int high);
  /// True with probability p.
  bool Chance(double p);
  /// Standard normal (Box-Muller: each pair of uniforms gives two values, returned in turn).
  double Normal();
  /// Uniform angle in [-pi, pi).
  double Angle();
  /// The next raw 64-bit value (to seed sub-streams).
  uint64_t Next() { return engine_(); }

 private:
  std::mt19937_64 engine_;
  double spare_normal_ = 0.0;
  bool has_spare_normal_ = false;
};

/// Mixes a value into a well-spread 64-bit hash (SplitMix64 finaliser).
uint64_t MixBits(uint64_t value);

}  // namespace affmap::synth
