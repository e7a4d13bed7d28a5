#pragma once
/// \file random_generator.hpp
/// Seeded pseudo-random numbers that are bit-for-bit identical on every platform (native and
/// wasm): the library never uses <random>'s distributions, whose output is implementation-defined.
///
/// Specification (tested in tests/cpp/test_synthetic_random.cpp):
///  - SplitMix64 (Steele, Lea, Flood 2014; Vigna's splitmix64.c): state += 0x9e3779b97f4a7c15,
///    then the mix z = (z ^ z>>30) * 0xbf58476d1ce4e5b9; z = (z ^ z>>27) * 0x94d049bb133111eb;
///    z ^ z>>31. From state 0 the first outputs are 0xe220a8397b1dcdaf, 0x6e789e6aa1b965f4, ...
///  - Xoshiro256StarStar (Blackman, Vigna 2018, xoshiro256starstar.c), the generator used for all
///    draws. A 64-bit seed fills the 256-bit state with four successive SplitMix64 outputs of the
///    seed (the seeding the authors recommend). From the raw state {1, 2, 3, 4} the first outputs
///    are 11520, 0, 1509978240, 1215971899390074240 (published reference vector).
///  - uniform53(): (next() >> 11) * 2^-53, an exact 53-bit dyadic in [0, 1).
///  - uniform53_open_closed(): ((next() >> 11) + 1) * 2^-53, in (0, 1] (safe for log).
#include <array>
#include <cstdint>

namespace lieshape {

/// SplitMix64: a 64-bit counter-based generator, used here to expand seeds.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t state) : state_(state) {}
  std::uint64_t next();

 private:
  std::uint64_t state_;
};

/// xoshiro256**: the library's random generator.
class Xoshiro256StarStar {
 public:
  /// Seeds the state with four SplitMix64(seed) outputs.
  explicit Xoshiro256StarStar(std::uint64_t seed);
  /// Uses `state` as the raw 256-bit state (must not be all zero; throws InvalidArgument).
  static Xoshiro256StarStar from_state(const std::array<std::uint64_t, 4>& state);

  std::uint64_t next();
  /// Exact 53-bit uniform in [0, 1).
  double uniform53();
  /// Exact 53-bit uniform in (0, 1].
  double uniform53_open_closed();

  const std::array<std::uint64_t, 4>& state() const { return s_; }

 private:
  Xoshiro256StarStar() = default;
  std::array<std::uint64_t, 4> s_{};
};

}  // namespace lieshape
