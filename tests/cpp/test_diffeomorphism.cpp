// Random diffeomorphisms phi(x) = x + F(x) of the sine basis (thesis 3.34-3.40).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "core/normal_sampler.hpp"
#include "synthetic/sine_diffeomorphism.hpp"

namespace {

using namespace lieshape;
using namespace lieshape::synthetic;

const long double kPiL = 3.141592653589793238462643383279502884L;

TEST(SineDiffeomorphism, EndpointsExactAndStrictlyIncreasing) {
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const auto phi = SineDiffeomorphism::random(seed);
    EXPECT_EQ(phi(0.0), 0.0);
    EXPECT_EQ(phi(1.0), 1.0);
    double previous = 0.0, min_derivative = 2.0;
    for (int i = 1; i <= 2000; ++i) {
      const double x = i / 2000.0;
      const double y = phi(x);
      ASSERT_GT(y, previous) << "seed " << seed << " x " << x;
      ASSERT_LE(y, 1.0);
      previous = y;
      min_derivative = std::min(min_derivative, phi.derivative(x));
    }
    // phi' >= eps = 1e-8 by (3.40), up to rounding of the cosine sum.
    EXPECT_GT(min_derivative, 0.0) << "seed " << seed;
  }
}

TEST(SineDiffeomorphism, ValuesAndDerivativeFollowTheFormulas) {
  const auto phi = SineDiffeomorphism::random(3);
  const auto& a = phi.weights();
  for (int i = 0; i <= 100; ++i) {
    const long double x = i / 100.0L;
    long double F = 0.0L, dF = 0.0L;
    for (size_t n = 1; n <= a.size(); ++n) {
      F += a[n - 1] * std::sin(n * kPiL * x) / (n * kPiL);  // (3.36)
      dF += a[n - 1] * std::cos(n * kPiL * x);              // (3.37)
    }
    // Measured: phi within 1 ulp, phi' within 3 ulp of 1 (6.7e-16) of the long-double formulas.
    EXPECT_NEAR(phi(static_cast<double>(x)), static_cast<double>(x + F), 2e-16);
    EXPECT_NEAR(phi.derivative(static_cast<double>(x)), static_cast<double>(1.0L + dF), 1e-15);
  }
  // The derivative is that of phi: central differences agree to O(h^2).
  for (double x : {0.1, 0.33, 0.5, 0.77, 0.9}) {
    const double h = 1e-5;
    EXPECT_NEAR((phi(x + h) - phi(x - h)) / (2 * h), phi.derivative(x), 1e-8);
  }
}

TEST(SineDiffeomorphism, WeightsAreScaledToL1NormOneMinusEpsilon) {
  const auto phi = SineDiffeomorphism::random(5);
  ASSERT_EQ(phi.weights().size(), 4u);
  double l1_raw = 0.0, l1 = 0.0;
  for (double w : phi.raw_weights()) l1_raw += std::abs(w);
  for (double a : phi.weights()) l1 += std::abs(a);
  EXPECT_NEAR(l1, 1.0 - 1e-8, 1e-15);  // (3.40)
  for (size_t n = 0; n < 4; ++n)
    EXPECT_NEAR(phi.weights()[n], phi.raw_weights()[n] * (1.0 - 1e-8) / l1_raw, 1e-16);
}

TEST(SineDiffeomorphism, RawWeightsAreTwiceTheFirstStandardNormals) {
  // N(0, 2) read as numpy's normal(0, 2): standard deviation 2.
  for (std::uint64_t seed : {1ULL, 2ULL, 3ULL, 99ULL}) {
    const auto phi = SineDiffeomorphism::random(seed);
    NormalSampler z(seed);
    for (double w : phi.raw_weights()) EXPECT_EQ(w, 2.0 * z.standard());
  }
  // Over many seeds the raw weights have standard deviation ~2 (8000 draws: s.e. of s ~ 0.016).
  double sum2 = 0.0;
  int count = 0;
  for (std::uint64_t seed = 0; seed < 2000; ++seed) {
    const auto phi = SineDiffeomorphism::random(seed);
    for (double w : phi.raw_weights()) {
      sum2 += w * w;
      ++count;
    }
  }
  EXPECT_NEAR(std::sqrt(sum2 / count), 2.0, 0.07);
}

TEST(SineDiffeomorphism, ReadingOfTheWeightVarianceDoesNotChangePhi) {
  // Rescaling w by 1/||w||_1 (3.40) cancels the scale: std 2 and std 1 give the same phi bit for bit
  // (the raw weights differ by the exact factor 2).
  SineDiffeomorphismOptions std1;
  std1.weight_stddev = 1.0;
  const auto a = SineDiffeomorphism::random(4), b = SineDiffeomorphism::random(4, std1);
  for (size_t n = 0; n < 4; ++n) EXPECT_EQ(a.raw_weights()[n], 2.0 * b.raw_weights()[n]);
  for (int i = 0; i <= 50; ++i) EXPECT_EQ(a(i / 50.0), b(i / 50.0));
}

TEST(SineDiffeomorphism, DeterministicPerSeedAndDifferentAcrossSeeds) {
  const auto a = SineDiffeomorphism::random(1), b = SineDiffeomorphism::random(1), c = SineDiffeomorphism::random(2);
  EXPECT_EQ(a.raw_weights(), b.raw_weights());
  EXPECT_NE(a.raw_weights(), c.raw_weights());
  double max_diff = 0.0;
  for (int i = 0; i <= 100; ++i) max_diff = std::max(max_diff, std::abs(a(i / 100.0) - c(i / 100.0)));
  EXPECT_GT(max_diff, 1e-3);
}

TEST(SineDiffeomorphism, BasisSizeIsRespected) {
  SineDiffeomorphismOptions o;
  o.basis_size = 7;
  const auto phi = SineDiffeomorphism::random(1, o);
  EXPECT_EQ(phi.weights().size(), 7u);
  EXPECT_EQ(phi(1.0), 1.0);
}

TEST(SineDiffeomorphism, RejectsBadInput) {
  SineDiffeomorphismOptions o;
  o.basis_size = 0;
  EXPECT_THROW(SineDiffeomorphism::random(1, o), InvalidArgument);
  o.basis_size = -3;
  EXPECT_THROW(SineDiffeomorphism::random(1, o), InvalidArgument);
  o.basis_size = 1000000;
  EXPECT_THROW(SineDiffeomorphism::random(1, o), ResourceLimit);
  o = {};
  o.epsilon = 0.0;
  EXPECT_THROW(SineDiffeomorphism::random(1, o), InvalidArgument);
  o.epsilon = 1.0;
  EXPECT_THROW(SineDiffeomorphism::random(1, o), InvalidArgument);
  o.epsilon = std::nan("");
  EXPECT_THROW(SineDiffeomorphism::random(1, o), InvalidArgument);
  o = {};
  o.weight_stddev = 0.0;
  EXPECT_THROW(SineDiffeomorphism::random(1, o), InvalidArgument);
  EXPECT_THROW(SineDiffeomorphism({0.0, 0.0}), InvalidArgument);
  EXPECT_THROW(SineDiffeomorphism({}), InvalidArgument);
  EXPECT_THROW(SineDiffeomorphism({1.0, std::nan("")}), InvalidArgument);
  const auto phi = SineDiffeomorphism::random(1);
  EXPECT_THROW(phi(-0.1), InvalidArgument);
  EXPECT_THROW(phi(1.5), InvalidArgument);
  EXPECT_THROW(phi(std::nan("")), InvalidArgument);
  EXPECT_THROW(phi.derivative(2.0), InvalidArgument);
}

}  // namespace
