#include "core/random_generator.hpp"

#include "core/error.hpp"

namespace lieshape {

namespace {
constexpr double kTwoPowMinus53 = 1.0 / 9007199254740992.0;  // 2^-53, exact
inline std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
}  // namespace

std::uint64_t SplitMix64::next() {
  std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

Xoshiro256StarStar::Xoshiro256StarStar(std::uint64_t seed) {
  SplitMix64 sm(seed);
  for (auto& word : s_) word = sm.next();
}

Xoshiro256StarStar Xoshiro256StarStar::from_state(const std::array<std::uint64_t, 4>& state) {
  if (state[0] == 0 && state[1] == 0 && state[2] == 0 && state[3] == 0)
    throw InvalidArgument("xoshiro256** state must not be all zero");
  Xoshiro256StarStar g;
  g.s_ = state;
  return g;
}

std::uint64_t Xoshiro256StarStar::next() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Xoshiro256StarStar::uniform53() { return static_cast<double>(next() >> 11) * kTwoPowMinus53; }

double Xoshiro256StarStar::uniform53_open_closed() {
  return static_cast<double>((next() >> 11) + 1) * kTwoPowMinus53;
}

}  // namespace lieshape
