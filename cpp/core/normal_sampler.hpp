#pragma once
/// \file normal_sampler.hpp
/// Standard normal draws by the Box-Muller transform on exact 53-bit uniforms, bit-for-bit
/// reproducible across platforms (random_generator.hpp, portable_math.hpp).
///
/// Specification (tested in tests/cpp/test_synthetic_random.cpp): each pair of draws takes two
/// generator outputs, u1 = uniform53_open_closed() in (0, 1], then u2 = uniform53() in [0, 1), and
/// yields z0 = sqrt(-2 log u1) cos(2 pi u2) first, z1 = sqrt(-2 log u1) sin(2 pi u2) second;
/// log and sin/cos are portable_log / sin_cos_turns, sqrt is IEEE-exact.
#include <cstdint>

#include "core/random_generator.hpp"

namespace lieshape {

class NormalSampler {
 public:
  explicit NormalSampler(std::uint64_t seed) : rng_(seed) {}
  explicit NormalSampler(Xoshiro256StarStar rng) : rng_(rng) {}

  /// One N(0, 1) draw.
  double standard();
  /// One N(mean, stddev^2) draw: mean + stddev * standard(). stddev must be finite and >= 0.
  double normal(double mean, double stddev);

 private:
  Xoshiro256StarStar rng_;
  double cached_ = 0.0;
  bool has_cached_ = false;
};

}  // namespace lieshape
