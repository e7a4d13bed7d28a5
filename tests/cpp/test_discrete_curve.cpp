// Discrete curves: validation, right translation (2.15), geodesic evaluation (3.1-3.3),
// reparameterisation (3.6-3.7), right log-derivative (3.4-3.5).
#include <gtest/gtest.h>

#include <random>

#include "core/error.hpp"
#include "curve/discrete_curve.hpp"
#include "test_support.hpp"

using namespace lieshape;
using namespace lieshape::curve;
using lie::GroupKind;
using lie::ProductGroup;
using lie::ProductElement;

namespace {
double element_distance(const ProductElement& a, const ProductElement& b) { return (a * b.inverse()).log().norm(); }

template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(DiscreteCurve, ValidatesInput) {
  const ProductGroup g{GroupKind::SO3, 2};
  const ProductElement e(g);
  EXPECT_NE(error_of([&] { DiscreteCurve::uniform(g, {e}); }).find("at least 2 samples"), std::string::npos);
  Eigen::VectorXd grid(3);
  grid << 0.0, 0.5, 0.5;
  EXPECT_NE(error_of([&] { DiscreteCurve(g, grid, {e, e, e}); }).find("not strictly increasing at index 2"),
            std::string::npos);
  grid << 0.0, 0.5, 0.9;
  EXPECT_NE(error_of([&] { DiscreteCurve(g, grid, {e, e, e}); }).find("from 0 to 1"), std::string::npos);
  grid << 0.0, std::nan(""), 1.0;
  EXPECT_NE(error_of([&] { DiscreteCurve(g, grid, {e, e, e}); }).find("grid value 1 is not finite"), std::string::npos);
  grid << 0.0, 0.5, 1.0;
  EXPECT_THROW(DiscreteCurve(g, grid, {e, e}), DimensionMismatch);
  const ProductElement other(ProductGroup{GroupKind::SO3, 3});
  EXPECT_THROW(DiscreteCurve(g, grid, {e, other, e}), DimensionMismatch);
  ProductElement bad = e;
  bad.rotation(0) *= 2.0;
  EXPECT_NE(error_of([&] { DiscreteCurve(g, grid, {e, e, bad}); }).find("curve sample 2, factor 0"), std::string::npos);
}

TEST(DiscreteCurve, RightTranslationStartsAtIdentity) {
  std::mt19937_64 rng(31);
  const ProductGroup g{GroupKind::SE3, 3};
  const DiscreteCurve c = testutil::random_curve(rng, g, 20);
  const DiscreteCurve e = right_translate_to_identity(c);
  EXPECT_LT(e.point(0).log().norm(), 1e-14);
  // (2.15): e(t) = c(t) c(0)^-1.
  for (int k = 0; k < c.size(); ++k)
    EXPECT_LT(element_distance(e.point(k), c.point(k) * c.point(0).inverse()), 1e-13);
}

TEST(DiscreteCurve, EvaluateInterpolatesGeodesically) {
  std::mt19937_64 rng(32);
  const ProductGroup g{GroupKind::SO3, 2};
  const Eigen::VectorXd grid = testutil::random_grid(rng, 9);
  const DiscreteCurve c = testutil::random_curve(rng, g, 9, &grid);
  for (int k = 0; k < c.size(); ++k) EXPECT_LT(element_distance(evaluate(c, grid[k]), c.point(k)), 1e-12);
  // Inside segment k, (3.3): kappa(t) = exp((t - s_k) eta_k) c_k.
  const RowMatrix eta = right_log_derivative(c);
  const int k = 4;
  const double t = grid[k] + 0.37 * (grid[k + 1] - grid[k]);
  const Eigen::VectorXd step = (t - grid[k]) * eta.row(k).transpose();
  EXPECT_LT(element_distance(evaluate(c, t), ProductElement::exp(g, step) * c.point(k)), 1e-12);
  EXPECT_THROW(evaluate(c, 1.5), InvalidArgument);
  EXPECT_THROW(evaluate(c, std::nan("")), InvalidArgument);
}

TEST(DiscreteCurve, RightLogDerivativeIsConstantPerSegment) {
  std::mt19937_64 rng(33);
  const ProductGroup g{GroupKind::SE3, 2};
  const DiscreteCurve c = testutil::random_curve(rng, g, 12);
  const RowMatrix eta = right_log_derivative(c);
  ASSERT_EQ(eta.rows(), 11);
  ASSERT_EQ(eta.cols(), 12);
  // (3.5): on segment k the curve is exp((t-s_k) eta_k) c_k; its right log-derivative, estimated
  // by a central difference at an interior point, equals eta_k.
  const int k = 5;
  const double h = 1e-6, t = 0.5 * (c.grid()[k] + c.grid()[k + 1]);
  const Eigen::VectorXd fd = (evaluate(c, t + h) * evaluate(c, t - h).inverse()).log() / (2 * h);
  EXPECT_LT((fd - eta.row(k).transpose()).norm(), 1e-6);
}

TEST(DiscreteCurve, ReparameterizeAndResample) {
  std::mt19937_64 rng(34);
  const ProductGroup g{GroupKind::SO3, 3};
  const DiscreteCurve c = testutil::random_curve(rng, g, 15);
  const DiscreteCurve same = reparameterize(c, c.grid());
  for (int k = 0; k < c.size(); ++k) EXPECT_LT(element_distance(same.point(k), c.point(k)), 1e-13);
  Eigen::VectorXd phi = c.grid().array().square();
  const DiscreteCurve warped = reparameterize(c, phi);
  for (int k = 0; k < c.size(); ++k) EXPECT_LT(element_distance(warped.point(k), evaluate(c, phi[k])), 1e-13);
  phi[3] = phi[2] - 0.01;
  EXPECT_THROW(reparameterize(c, phi), InvalidArgument);
  EXPECT_THROW(reparameterize(c, Eigen::VectorXd::LinSpaced(4, 0, 1)), DimensionMismatch);
  const DiscreteCurve fine = resample(c, uniform_grid(29));
  for (int k = 0; k < c.size(); ++k) EXPECT_LT(element_distance(fine.point(2 * k), c.point(k)), 1e-12);
}
