// SE(3): (omega, v) ordering (2.39-2.40), exp/log with J_l (2.41-2.44), group operations.
#include <gtest/gtest.h>

#include <random>
#include <unsupported/Eigen/MatrixFunctions>

#include "lie/se3.hpp"
#include "test_support.hpp"

using namespace lieshape::lie;

namespace {
Vector6 random_twist(std::mt19937_64& rng, double scale) {
  Vector6 xi;
  xi << lieshape::testutil::random_vector3(rng, scale), lieshape::testutil::random_vector3(rng, scale);
  return xi;
}
}  // namespace

TEST(SE3, HatOrdersRotationFirst) {
  Vector6 xi;
  xi << 1, 2, 3, 4, 5, 6;
  const Matrix4 X = se3_hat(xi);
  Matrix4 expected;
  expected << 0, -3, 2, 4, 3, 0, -1, 5, -2, 1, 0, 6, 0, 0, 0, 0;  // (2.39)
  EXPECT_EQ(X, expected);
  EXPECT_EQ(se3_vee(X), xi);
}

TEST(SE3, ExpMatchesMatrixExponential) {
  std::mt19937_64 rng(11);
  for (int t = 0; t < 50; ++t) {
    const Vector6 xi = random_twist(rng, 1.0);
    const Matrix4 reference = se3_hat(xi).exp();
    EXPECT_LT((se3_exp(xi).matrix() - reference).norm(), 1e-12);
  }
}

TEST(SE3, ExpLogRoundTrip) {
  std::mt19937_64 rng(12);
  for (int t = 0; t < 300; ++t) {
    Vector6 xi = random_twist(rng, 0.9);
    if (xi.head<3>().norm() > 3.0) continue;
    EXPECT_LT((se3_log(se3_exp(xi)) - xi).norm(), 1e-11);
  }
  for (double theta : {0.0, 1e-12, 1e-6, M_PI - 1e-6}) {
    Vector6 xi;
    xi << theta * Vector3(0, 0.6, 0.8), Vector3(1.0, -2.0, 0.5);
    EXPECT_LT((se3_log(se3_exp(xi)) - xi).norm(), 1e-8) << "theta = " << theta;
  }
}

TEST(SE3, CompositionInverseAndFrobenius) {
  std::mt19937_64 rng(13);
  const SE3 a = se3_exp(random_twist(rng, 1.0)), b = se3_exp(random_twist(rng, 1.0));
  EXPECT_LT(((a * b).matrix() - a.matrix() * b.matrix()).norm(), 1e-14);
  EXPECT_LT(((a * a.inverse()).matrix() - Matrix4::Identity()).norm(), 1e-14);
  const Vector6 xi = random_twist(rng, 1.0);
  // (2.45): ||hat(xi)||_F^2 = 2 |w|^2 + |v|^2.
  EXPECT_NEAR(se3_hat(xi).squaredNorm(), 2 * xi.head<3>().squaredNorm() + xi.tail<3>().squaredNorm(), 1e-13);
}
