// SO(3): hat/vee (2.21-2.22), exp/log (2.23-2.25) incl. theta near 0 and pi, J_l (2.42, 2.44).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <unsupported/Eigen/MatrixFunctions>

#include "core/error.hpp"
#include "lie/so3.hpp"
#include "test_support.hpp"

using namespace lieshape::lie;

TEST(SO3, HatVeeFollowThesisConvention) {
  const Vector3 w(1.0, 2.0, 3.0);
  Matrix3 expected;
  expected << 0, -3, 2, 3, 0, -1, -2, 1, 0;  // (2.21)
  EXPECT_EQ(hat(w), expected);
  EXPECT_EQ(vee(hat(w)), w);  // (2.22)
  const Vector3 x(-0.3, 0.7, 1.1);
  EXPECT_NEAR((hat(w) * x - w.cross(x)).norm(), 0.0, 1e-15);  // hat(w) x = w x x
}

TEST(SO3, ExpMatchesMatrixExponential) {
  std::mt19937_64 rng(1);
  for (int t = 0; t < 50; ++t) {
    const Vector3 w = lieshape::testutil::random_vector3(rng, 1.5);
    const Matrix3 reference = hat(w).exp();
    EXPECT_LT((so3_exp(w) - reference).norm(), 1e-13);
  }
}

TEST(SO3, ExpLogRoundTripRandom) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> angle(0.0, M_PI - 1e-3);
  for (int t = 0; t < 500; ++t) {
    Vector3 axis = lieshape::testutil::random_vector3(rng).normalized();
    const Vector3 w = angle(rng) * axis;
    EXPECT_LT((so3_log(so3_exp(w)) - w).norm(), 1e-12) << "w = " << w.transpose();
    const Matrix3 R = so3_exp(w);
    EXPECT_LT(orthogonality_error(R), 1e-14);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
  }
}

TEST(SO3, LogAccurateNearZero) {
  for (double theta : {0.0, 1e-16, 1e-12, 1e-9, 1e-6, 1e-4, 1.0001e-4, 1e-3}) {
    const Vector3 w = theta * Vector3(0.48, -0.6, 0.64);  // unit axis
    const Vector3 back = so3_log(so3_exp(w));
    EXPECT_LE((back - w).norm(), 1e-15 + 1e-12 * theta) << "theta = " << theta;
  }
}

TEST(SO3, LogAccurateNearPi) {
  const Vector3 axis = Vector3(1.0, -2.0, 0.5).normalized();
  for (double eps : {1e-2, 1e-4, 1e-6, 1e-8, 1e-10, 1e-12}) {
    const Vector3 w = (M_PI - eps) * axis;
    const Vector3 back = so3_log(so3_exp(w));
    EXPECT_LT((back - w).norm(), 1e-9) << "pi - " << eps;
  }
  // Exactly pi: either sign of the axis is a valid logarithm.
  const Vector3 w = M_PI * axis;
  const Vector3 back = so3_log(so3_exp(w));
  EXPECT_NEAR(back.norm(), M_PI, 1e-12);
  EXPECT_LT(std::min((back - w).norm(), (back + w).norm()), 1e-7);
  EXPECT_LT((so3_exp(back) - so3_exp(w)).norm(), 1e-12);
}

TEST(SO3, LogOfExactRotationsAboutAxes) {
  // 180 degrees about x: R = diag(1, -1, -1), where (2.25) divides 0 by 0.
  Matrix3 R = Vector3(1, -1, -1).asDiagonal();
  Vector3 w = so3_log(R);
  EXPECT_NEAR(std::abs(w.x()), M_PI, 1e-15);
  EXPECT_NEAR(w.y(), 0.0, 1e-15);
  EXPECT_NEAR(w.z(), 0.0, 1e-15);
  // Slightly non-orthogonal input must not give NaN (arccos argument clamped).
  R = Matrix3::Identity() * (1.0 + 1e-12);
  w = so3_log(R);
  EXPECT_TRUE(w.allFinite());
  EXPECT_LT(w.norm(), 1e-10);
}

TEST(SO3, LeftJacobianInverse) {
  std::mt19937_64 rng(3);
  for (int t = 0; t < 200; ++t) {
    const Vector3 w = lieshape::testutil::random_vector3(rng, 1.2);
    EXPECT_LT((so3_left_jacobian(w) * so3_left_jacobian_inverse(w) - Matrix3::Identity()).norm(), 1e-12);
  }
  for (double theta : {0.0, 1e-12, 1e-5, 3.0, M_PI - 1e-6}) {
    const Vector3 w = theta * Vector3(0.0, 0.6, 0.8);
    EXPECT_LT((so3_left_jacobian(w) * so3_left_jacobian_inverse(w) - Matrix3::Identity()).norm(), 1e-10)
        << "theta = " << theta;
  }
}

TEST(SO3, LeftJacobianIsTheDifferentialOfExp) {
  // exp(w + d) = exp(J_l(w) d) exp(w) + O(|d|^2): the defining property of the left Jacobian.
  std::mt19937_64 rng(4);
  for (int t = 0; t < 20; ++t) {
    const Vector3 w = lieshape::testutil::random_vector3(rng, 1.0);
    const Vector3 d = 1e-6 * lieshape::testutil::random_vector3(rng, 1.0);
    const Matrix3 lhs = so3_exp(w + d);
    const Matrix3 rhs = so3_exp(so3_left_jacobian(w) * d) * so3_exp(w);
    EXPECT_LT((lhs - rhs).norm(), 1e-11);
  }
}

TEST(SO3, FrobeniusNormRelation) {
  const Vector3 w(0.3, -1.2, 2.0);
  EXPECT_NEAR(0.5 * hat(w).squaredNorm(), w.squaredNorm(), 1e-14);  // (2.26)
}

TEST(SO3, ProjectionGivesRotation) {
  std::mt19937_64 rng(5);
  const Matrix3 R = so3_exp(lieshape::testutil::random_vector3(rng));
  const Matrix3 noisy = R + 1e-3 * Matrix3::Random();
  const Matrix3 P = project_to_so3(noisy);
  EXPECT_LT(orthogonality_error(P), 1e-14);
  EXPECT_LT((P - R).norm(), 1e-2);
  // A matrix of rank 2 has one nearest rotation (a reflection's det is fixed): R itself when the
  // third column of R is dropped.
  Matrix3 rank2 = R;
  rank2.col(2).setZero();
  EXPECT_LT((project_to_so3(rank2) - R).norm(), 1e-12);
  // Rank 0 or 1 (and non-finite entries): no rotation is the nearest one; it said the identity.
  Matrix3 rank1 = Matrix3::Zero();
  rank1(0, 0) = 2.0;
  EXPECT_THROW(project_to_so3(Matrix3::Zero()), lieshape::InvalidArgument);
  EXPECT_THROW(project_to_so3(rank1), lieshape::InvalidArgument);
  EXPECT_THROW(project_to_so3(Matrix3::Constant(NAN)), lieshape::InvalidArgument);
}
