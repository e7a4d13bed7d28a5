// G^n: factor-wise operations (2.31-2.32, 2.49-2.50), factor-major tangent ordering (2.34, 2.52),
// algebra metrics (2.26, 2.36, 2.45, 2.54), geodesic interpolation (2.19).
#include <gtest/gtest.h>

#include <random>

#include "core/error.hpp"
#include "lie/algebra_metric.hpp"
#include "lie/product_group.hpp"
#include "test_support.hpp"

using namespace lieshape;
using namespace lieshape::lie;

TEST(ProductGroup, DimensionsAndNames) {
  EXPECT_EQ((ProductGroup{GroupKind::SO3, 23}).dim(), 69);
  EXPECT_EQ((ProductGroup{GroupKind::SE3, 3}).dim(), 18);
  EXPECT_EQ((ProductGroup{GroupKind::SE3, 3}).name(), "SE(3)^3");
  EXPECT_EQ(parse_group_kind("se3"), GroupKind::SE3);
  EXPECT_THROW(parse_group_kind("so4"), InvalidArgument);
  EXPECT_THROW(ProductElement(ProductGroup{GroupKind::SO3, 0}), InvalidArgument);
}

TEST(ProductGroup, TangentIsFactorMajor) {
  const ProductGroup g{GroupKind::SE3, 2};
  Eigen::VectorXd xi(12);
  xi << 0.1, 0.2, 0.3, 1, 2, 3, -0.3, 0.0, 0.5, 4, 5, 6;
  const ProductElement p = ProductElement::exp(g, xi);
  Vector6 f1;
  f1 << -0.3, 0.0, 0.5, 4, 5, 6;
  const SE3 expected = se3_exp(f1);
  EXPECT_LT((p.rotation(1) - expected.R).norm(), 1e-15);
  EXPECT_LT((p.translation(1) - expected.t).norm(), 1e-15);
  EXPECT_LT((p.log() - xi).norm(), 1e-13);
}

TEST(ProductGroup, GroupAxioms) {
  std::mt19937_64 rng(21);
  for (GroupKind kind : {GroupKind::SO3, GroupKind::SE3}) {
    const ProductGroup g{kind, 4};
    const ProductElement a = testutil::random_element(rng, g), b = testutil::random_element(rng, g),
                         c = testutil::random_element(rng, g);
    EXPECT_LT((((a * b) * c) * (a * (b * c)).inverse()).log().norm(), 1e-12);
    EXPECT_LT((a * a.inverse()).log().norm(), 1e-13);
    EXPECT_LT((a.inverse() * a).log().norm(), 1e-13);
  }
  EXPECT_THROW(ProductElement(ProductGroup{GroupKind::SO3, 2}) * ProductElement(ProductGroup{GroupKind::SO3, 3}),
               DimensionMismatch);
  EXPECT_THROW(ProductElement::exp(ProductGroup{GroupKind::SO3, 2}, Eigen::VectorXd::Zero(5)), DimensionMismatch);
}

TEST(ProductGroup, GeodesicInterpolation) {
  std::mt19937_64 rng(22);
  const ProductGroup g{GroupKind::SE3, 2};
  const ProductElement a = testutil::random_element(rng, g), b = testutil::random_element(rng, g);
  EXPECT_LT((geodesic(a, b, 0.0) * a.inverse()).log().norm(), 1e-14);
  EXPECT_LT((geodesic(a, b, 1.0) * b.inverse()).log().norm(), 1e-12);
  // zeta(t) = exp(t log(b a^-1)) a: the "distance" from a grows linearly in t.
  const Eigen::VectorXd full = (b * a.inverse()).log();
  const Eigen::VectorXd part = (geodesic(a, b, 0.3) * a.inverse()).log();
  EXPECT_LT((part - 0.3 * full).norm(), 1e-12);
}

TEST(ProductGroup, ValidateRejectsBadElements) {
  ProductElement p(ProductGroup{GroupKind::SO3, 3});
  p.rotation(1)(0, 0) = 1.1;
  try {
    p.validate("sample 7");
    FAIL() << "no throw";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("sample 7, factor 1"), std::string::npos) << e.what();
  }
  p.rotation(1) = Matrix3::Identity();
  p.rotation(2)(1, 1) = std::nan("");
  EXPECT_THROW(p.validate("x"), InvalidArgument);
  p.rotation(2) = -Matrix3::Identity();  // orthogonal but a reflection
  EXPECT_THROW(p.validate("x"), InvalidArgument);
}

TEST(AlgebraMetric, FrobeniusAndWeightedCoordinates) {
  const ProductGroup g{GroupKind::SE3, 2};
  std::mt19937_64 rng(23);
  const Eigen::VectorXd xi = testutil::random_tangent(rng, g);
  // (2.54): sum of squared Frobenius norms of the hats = 2|w|^2 + |v|^2.
  double frob = 0.0;
  for (int i = 0; i < 2; ++i) frob += se3_hat(xi.segment<6>(6 * i)).squaredNorm();
  EXPECT_NEAR(std::pow(algebra_norm(g, xi, AlgebraMetric::frobenius()), 2), frob, 1e-12);
  // Weighted coordinates: Euclidean norm there is the metric's norm.
  lieshape::RowMatrix rows = xi.transpose();
  const AlgebraMetric m{4.0};
  m.apply(g, rows);
  EXPECT_NEAR(rows.norm(), algebra_norm(g, xi, m), 1e-12);
  m.apply(g, rows, true);
  EXPECT_LT((rows.transpose() - xi).norm(), 1e-15);
  EXPECT_THROW((AlgebraMetric{0.0}).validate(), InvalidArgument);
  EXPECT_THROW((AlgebraMetric{std::nan("")}).validate(), InvalidArgument);
}
