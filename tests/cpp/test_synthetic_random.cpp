// Seeded random numbers: golden checks against the published reference outputs of SplitMix64 and
// xoshiro256**, the exact-uniform and Box-Muller specifications, and the portable log / sin / cos
// against the platform's long-double functions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/error.hpp"
#include "core/normal_sampler.hpp"
#include "core/portable_math.hpp"
#include "core/random_generator.hpp"

namespace {

using namespace lieshape;

TEST(SplitMix64, MatchesPublishedOutputsForSeedZero) {
  // Vigna's splitmix64.c from state 0.
  SplitMix64 g(0);
  EXPECT_EQ(g.next(), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(g.next(), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(g.next(), 0x06c45d188009454fULL);
  EXPECT_EQ(g.next(), 0xf88bb8a8724c81ecULL);
}

TEST(Xoshiro256StarStar, MatchesPublishedReferenceVector) {
  // The reference vector of xoshiro256starstar.c from the raw state {1, 2, 3, 4} (as used by
  // e.g. rand_xoshiro's tests).
  auto g = Xoshiro256StarStar::from_state({1, 2, 3, 4});
  const std::uint64_t expected[] = {11520ULL,
                                    0ULL,
                                    1509978240ULL,
                                    1215971899390074240ULL,
                                    1216172134540287360ULL,
                                    607988272756665600ULL,
                                    16172922978634559625ULL,
                                    8476171486693032832ULL,
                                    10595114339597558777ULL,
                                    2904607092377533576ULL};
  for (std::uint64_t e : expected) EXPECT_EQ(g.next(), e);
}

TEST(Xoshiro256StarStar, SeedingFillsStateWithSplitMix64Outputs) {
  for (std::uint64_t seed : {0ULL, 1ULL, 42ULL, 0xffffffffffffffffULL}) {
    SplitMix64 sm(seed);
    const Xoshiro256StarStar g(seed);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(g.state()[static_cast<size_t>(i)], sm.next()) << "seed " << seed;
  }
}

TEST(Xoshiro256StarStar, AllZeroStateIsRejected) {
  EXPECT_THROW(Xoshiro256StarStar::from_state({0, 0, 0, 0}), InvalidArgument);
}

TEST(Xoshiro256StarStar, SameSeedSameSequenceDifferentSeedDifferent) {
  Xoshiro256StarStar a(7), b(7), c(8);
  int differ = 0;
  for (int i = 0; i < 1000; ++i) {
    const auto x = a.next();
    EXPECT_EQ(x, b.next());
    differ += x != c.next();
  }
  EXPECT_EQ(differ, 1000);
}

TEST(Xoshiro256StarStar, UniformsAreExact53BitDyadics) {
  Xoshiro256StarStar g(3), raw(3);
  for (int i = 0; i < 2000; ++i) {
    const double u = g.uniform53();
    EXPECT_EQ(u, std::ldexp(static_cast<double>(raw.next() >> 11), -53));
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    const double v = g.uniform53_open_closed();
    EXPECT_EQ(v, std::ldexp(static_cast<double>((raw.next() >> 11) + 1), -53));
    ASSERT_GT(v, 0.0);
    ASSERT_LE(v, 1.0);
  }
}

double ulp_distance(double a, double b) { return std::abs(a - b) / std::ldexp(1.0, std::ilogb(b) - 52); }

TEST(PortableLog, AgreesWithLongDoubleLogWithinTwoUlp) {
  Xoshiro256StarStar g(11);
  std::vector<double> xs = {1.0, 2.0, 0.5, 0.7071067811865476, 1.4142135623730951, std::ldexp(1.0, -53),
                            1e-300, 1e300, 3.0, 10.0, 0.1, 1.0 - 1e-16, 1.0 + 2.2e-16};
  for (int i = 0; i < 20000; ++i) xs.push_back(g.uniform53_open_closed());
  for (int i = 0; i < 2000; ++i) xs.push_back(std::ldexp(g.uniform53_open_closed(), static_cast<int>(g.next() % 400) - 200));
  double worst = 0.0;
  for (double x : xs) {
    const double ref = static_cast<double>(std::log(static_cast<long double>(x)));
    if (ref == 0.0) {
      EXPECT_EQ(portable_log(x), 0.0);
      continue;
    }
    worst = std::max(worst, ulp_distance(portable_log(x), ref));
  }
  // Measured: worst 1 ulp on this platform; 2 ulp bound stated in portable_math.hpp.
  EXPECT_LE(worst, 2.0);
}

TEST(PortableLog, RejectsNonPositiveAndNonFinite) {
  EXPECT_THROW(portable_log(0.0), InvalidArgument);
  EXPECT_THROW(portable_log(-1.0), InvalidArgument);
  EXPECT_THROW(portable_log(std::nan("")), InvalidArgument);
  EXPECT_THROW(portable_log(INFINITY), InvalidArgument);
}

TEST(PortableSinCos, AgreesWithLongDoubleWithin4e16) {
  const long double two_pi = 6.283185307179586476925286766559L;
  Xoshiro256StarStar g(12);
  double worst = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const double u = (i % 2 ? 1.0 : -3.0) * g.uniform53();
    const SinCos sc = sin_cos_turns(u);
    const long double a = two_pi * static_cast<long double>(u);
    worst = std::max(worst, std::abs(sc.sin - static_cast<double>(std::sin(a))));
    worst = std::max(worst, std::abs(sc.cos - static_cast<double>(std::cos(a))));
  }
  // Measured worst 3.0e-16 (rounding of f pi/2 plus the series); bound stated in portable_math.hpp.
  EXPECT_LE(worst, 4e-16);
}

TEST(PortableSinCos, ExactAtQuarterTurns) {
  EXPECT_EQ(sin_cos_turns(0.0).sin, 0.0);
  EXPECT_EQ(sin_cos_turns(0.0).cos, 1.0);
  EXPECT_EQ(sin_cos_turns(0.25).sin, 1.0);
  EXPECT_EQ(sin_cos_turns(0.25).cos, 0.0);
  EXPECT_EQ(sin_cos_turns(0.5).sin, 0.0);
  EXPECT_EQ(sin_cos_turns(0.5).cos, -1.0);
  EXPECT_EQ(sin_cos_turns(1.5).sin, 0.0);
  EXPECT_EQ(sin_cos_turns(2.0).sin, 0.0);
  EXPECT_THROW(sin_cos_turns(std::nan("")), InvalidArgument);
  EXPECT_THROW(sin_cos_turns(1e17), InvalidArgument);
}

TEST(NormalSampler, FollowsTheBoxMullerSpecification) {
  NormalSampler n(5);
  Xoshiro256StarStar g(5);
  const long double two_pi = 6.283185307179586476925286766559L;
  for (int i = 0; i < 500; ++i) {
    const long double u1 = g.uniform53_open_closed(), u2 = g.uniform53();
    const long double r = std::sqrt(-2.0L * std::log(u1));
    EXPECT_NEAR(n.standard(), static_cast<double>(r * std::cos(two_pi * u2)), 4e-15);
    EXPECT_NEAR(n.standard(), static_cast<double>(r * std::sin(two_pi * u2)), 4e-15);
  }
}

TEST(NormalSampler, MomentsAndDistributionOfManyDraws) {
  NormalSampler n(2024);
  const int count = 100000;
  std::vector<double> z(count);
  double mean = 0.0;
  for (auto& x : z) mean += (x = n.standard()) / count;
  double var = 0.0;
  for (double x : z) var += (x - mean) * (x - mean) / (count - 1);
  // Standard errors: mean 1/sqrt(n) = 0.0032, variance sqrt(2/n) = 0.0045; bounds at ~4 sigma.
  EXPECT_LT(std::abs(mean), 0.013);
  EXPECT_LT(std::abs(var - 1.0), 0.018);
  // Kolmogorov-Smirnov: D below the 0.1% critical value 1.95/sqrt(n).
  std::sort(z.begin(), z.end());
  double D = 0.0;
  for (int i = 0; i < count; ++i) {
    const double F = 0.5 * std::erfc(-z[static_cast<size_t>(i)] / std::sqrt(2.0));
    D = std::max({D, std::abs(F - static_cast<double>(i) / count), std::abs(F - static_cast<double>(i + 1) / count)});
  }
  EXPECT_LT(D, 1.95 / std::sqrt(static_cast<double>(count)));
}

TEST(NormalSampler, RejectsBadParameters) {
  NormalSampler n(1);
  EXPECT_THROW(n.normal(0.0, -1.0), InvalidArgument);
  EXPECT_THROW(n.normal(std::nan(""), 1.0), InvalidArgument);
  EXPECT_THROW(n.normal(0.0, INFINITY), InvalidArgument);
  NormalSampler a(9), b(9);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(a.normal(1.0, 2.0), 1.0 + 2.0 * b.standard());
}

}  // namespace
