// The synthetic curves of thesis 3.3.3: velocity fields (3.32, 3.33, 3.41), the ODE (3.31) by
// RKMK4 and classical RK4 (order, exact solutions, drift from the group), curves c o phi (3.42),
// the 12-curve sets and perturbed time grids.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "core/error.hpp"
#include "lie/se3.hpp"
#include "synthetic/body_velocity_ode.hpp"
#include "synthetic/synthetic_curves.hpp"
#include "synthetic/velocity_fields.hpp"
#include "test_support.hpp"

namespace {

using namespace lieshape;
using namespace lieshape::synthetic;
using lie::GroupKind;
using lie::ProductElement;
using lie::ProductGroup;

double element_distance(const ProductElement& a, const ProductElement& b) { return (a.inverse() * b).log().norm(); }

TEST(VelocityFields, ValuesAtChosenTimes) {
  // (3.32)/(3.33) at t = 0, where most terms vanish, and entries that are constant.
  EXPECT_TRUE(omega(1, 0.0).isApprox(Eigen::Vector3d(0, 4, 0)));
  EXPECT_TRUE(omega(4, 0.0).isApprox(Eigen::Vector3d(0, 5, 0)));
  EXPECT_TRUE(omega(8, 0.0).isApprox(Eigen::Vector3d(0, 4, 0)));
  EXPECT_EQ(omega(7, 0.4)[0], -1.0);
  EXPECT_EQ(v(9, 0.4)[2], -0.5);
  EXPECT_TRUE(v(2, 0.0).isApprox(Eigen::Vector3d(0, 1, 1)));
  EXPECT_TRUE(v(5, 0.0).isApprox(Eigen::Vector3d(1, 0, 0)));
  const double t = 0.7;
  EXPECT_DOUBLE_EQ(omega(3, t)[1], 5 * std::sin(4 * t) * std::sin(6 * t));
  EXPECT_DOUBLE_EQ(v(5, t)[1], std::log(1.7));
  EXPECT_DOUBLE_EQ(v(6, t)[2], std::sin(t * t * t));
}

TEST(VelocityFields, ReadingsOfV1) {
  const double t = 0.5;
  const double a = 3 * t * std::sin(t) * std::cos(t);
  EXPECT_TRUE(v(1, t).isApprox(Eigen::Vector3d(a, t, std::cos(t))));  // default: first three entries
  EXPECT_TRUE(v(1, t, V1Reading::DropFirst).isApprox(Eigen::Vector3d(t, std::cos(t), std::sin(3 * t))));
  EXPECT_TRUE(v(1, t, V1Reading::MergeTCos).isApprox(Eigen::Vector3d(a, t * std::cos(t), std::sin(3 * t))));
}

TEST(VelocityFields, CompositeLayoutFollows341) {
  const ProductGroup se3x3{GroupKind::SE3, 3};
  const double t = 0.3;
  const Eigen::VectorXd u = shape_velocity(se3x3, 4, t);
  ASSERT_EQ(u.size(), 18);
  for (int f = 0; f < 3; ++f) {
    EXPECT_TRUE(u.segment<3>(6 * f).isApprox(omega(4 + f, t)));
    EXPECT_TRUE(u.segment<3>(6 * f + 3).isApprox(v(4 + f, t)));
  }
  const Eigen::VectorXd w = shape_velocity({GroupKind::SO3, 3}, 7, t);
  ASSERT_EQ(w.size(), 9);
  EXPECT_TRUE(w.segment<3>(6).isApprox(omega(9, t)));
}

TEST(VelocityFields, RejectsBadIndicesAndTimes) {
  EXPECT_THROW(omega(0, 0.1), InvalidArgument);
  EXPECT_THROW(omega(10, 0.1), InvalidArgument);
  EXPECT_THROW(v(1, std::nan("")), InvalidArgument);
  EXPECT_THROW(v(5, -1.0), InvalidArgument);
  EXPECT_THROW(shape_velocity({GroupKind::SO3, 3}, 8, 0.1), InvalidArgument);
  EXPECT_THROW(shape_velocity({GroupKind::SO3, 1}, 0, 0.1), InvalidArgument);
  EXPECT_THROW(chapter3_shapes({GroupKind::SO3, 2}), InvalidArgument);
}

TEST(AlgebraBracket, EqualsTheMatrixCommutator) {
  std::mt19937_64 rng(1);
  for (auto kind : {GroupKind::SO3, GroupKind::SE3}) {
    const ProductGroup g{kind, 2};
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::VectorXd a = testutil::random_tangent(rng, g), b = testutil::random_tangent(rng, g);
      const Eigen::VectorXd c = algebra_bracket(g, a, b);
      for (int f = 0; f < 2; ++f) {
        if (kind == GroupKind::SO3) {
          const lie::Matrix3 A = lie::hat(a.segment<3>(3 * f)), B = lie::hat(b.segment<3>(3 * f));
          EXPECT_TRUE(lie::vee(A * B - B * A).isApprox(c.segment<3>(3 * f), 1e-12));
        } else {
          const lie::Matrix4 A = lie::se3_hat(a.segment<6>(6 * f)), B = lie::se3_hat(b.segment<6>(6 * f));
          EXPECT_TRUE(lie::se3_vee(A * B - B * A).isApprox(c.segment<6>(6 * f), 1e-12));
        }
      }
    }
  }
}

// g(t) = exp(t a) exp(t b) solves g' = g u^ with u(t) = Ad_{exp(-t b)} a + b.
struct ExactProductSolution {
  ProductGroup group;
  Eigen::VectorXd a, b;
  Eigen::VectorXd velocity(double t) const {
    Eigen::VectorXd u(group.dim());
    const ProductElement E = ProductElement::exp(group, -t * b);
    for (int f = 0; f < group.factors; ++f) {
      const int d = group.factor_dim();
      const lie::Matrix3 R = E.rotation(f);
      const lie::Vector3 w = R * a.segment<3>(d * f);
      u.segment<3>(d * f) = w + b.segment<3>(d * f);
      if (group.kind == GroupKind::SE3)  // Ad_(R,p) (w, v) = (R w, R v + p x R w)
        u.segment<3>(d * f + 3) = R * a.segment<3>(d * f + 3) + E.translation(f).cross(w) + b.segment<3>(d * f + 3);
    }
    return u;
  }
  ProductElement at(double t) const { return ProductElement::exp(group, t * a) * ProductElement::exp(group, t * b); }
};

double error_at_one(const ExactProductSolution& ex, OdeMethod method, double h) {
  OdeOptions o;
  o.method = method;
  o.max_step = h;
  Eigen::VectorXd times(1);
  times << 1.0;
  const auto sol = solve_body_velocity_ode(ex.group, [&](double t) { return ex.velocity(t); }, times, o);
  return element_distance(sol.points[0], ex.at(1.0));
}

TEST(BodyVelocityOde, BothMethodsConvergeWithOrderFourToAnExactSolution) {
  std::mt19937_64 rng(2);
  for (auto kind : {GroupKind::SO3, GroupKind::SE3}) {
    const ProductGroup g{kind, 2};
    const ExactProductSolution ex{g, testutil::random_tangent(rng, g, 2.0), testutil::random_tangent(rng, g, 2.0)};
    for (auto method : {OdeMethod::Rkmk4, OdeMethod::Rk4Matrix}) {
      const double e1 = error_at_one(ex, method, 1.0 / 10), e2 = error_at_one(ex, method, 1.0 / 20),
                   e3 = error_at_one(ex, method, 1.0 / 40);
      const double order = std::log2(e2 / e3);
      EXPECT_GT(std::log2(e1 / e2), 3.5) << g.name() << (method == OdeMethod::Rkmk4 ? " rkmk4" : " rk4");
      EXPECT_GT(order, 3.7) << g.name() << (method == OdeMethod::Rkmk4 ? " rkmk4" : " rk4");
      EXPECT_LT(order, 4.5) << g.name() << (method == OdeMethod::Rkmk4 ? " rkmk4" : " rk4");
      EXPECT_LT(error_at_one(ex, method, 1e-3), 1e-10);
    }
  }
}

TEST(BodyVelocityOde, ConstantVelocityGivesTheExponential) {
  std::mt19937_64 rng(3);
  const ProductGroup g{GroupKind::SE3, 3};
  const Eigen::VectorXd xi = testutil::random_tangent(rng, g, 2.0);
  const Eigen::VectorXd times = curve::uniform_grid(11);
  OdeOptions o;
  o.max_step = 0.05;
  const auto sol = solve_body_velocity_ode(g, [&](double) { return xi; }, times, o);
  for (int k = 0; k < 11; ++k) EXPECT_LT(element_distance(sol.points[static_cast<size_t>(k)], ProductElement::exp(g, times[k] * xi)), 1e-13);
}

TEST(BodyVelocityOde, RkmkStaysOnTheGroupAndRk4DriftsOff) {
  // The thesis's fields, solved as the thesis did (one step per grid gap of 1/99) and finely.
  const ProductGroup g{GroupKind::SE3, 3};
  const Eigen::VectorXd grid = curve::uniform_grid(100);
  OdeOptions coarse_rkmk, coarse_rk4;
  coarse_rkmk.max_step = coarse_rk4.max_step = INFINITY;
  coarse_rk4.method = OdeMethod::Rk4Matrix;
  double drift_rkmk = 0.0, drift_rk4 = 0.0;
  for (int shape : {1, 4, 7}) {
    drift_rkmk = std::max(drift_rkmk, solve_shape(g, shape, grid, coarse_rkmk).max_orthogonality_error);
    drift_rk4 = std::max(drift_rk4, solve_shape(g, shape, grid, coarse_rk4).max_orthogonality_error);
  }
  // Measured: RKMK4 4.8e-15, RK4 4.8e-8 (SE(3)^3 fields, h = 1/99).
  EXPECT_LT(drift_rkmk, 1e-13);
  EXPECT_GT(drift_rk4, 1e-9);
  EXPECT_LT(drift_rk4, 1e-6);
}

TEST(BodyVelocityOde, DefaultStepIsAccurateOnTheThesisFields) {
  // Max step 1e-3 against 2.5e-4 (RKMK4 error ~ h^4, so the finer solution is ~256x better).
  const ProductGroup g{GroupKind::SE3, 3};
  const Eigen::VectorXd grid = curve::uniform_grid(100);
  OdeOptions fine;
  fine.max_step = 2.5e-4;
  double worst = 0.0;
  for (int shape : {1, 4, 7}) {
    const auto a = solve_shape(g, shape, grid), b = solve_shape(g, shape, grid, fine);
    for (int k = 0; k < 100; ++k) worst = std::max(worst, element_distance(a.points[static_cast<size_t>(k)], b.points[static_cast<size_t>(k)]));
  }
  EXPECT_LT(worst, 1e-10);  // measured 3.5e-12
}

TEST(BodyVelocityOde, RejectsBadInput) {
  const ProductGroup g{GroupKind::SO3, 1};
  const VelocityField u = [](double t) { return Eigen::VectorXd(omega(1, t)); };
  Eigen::VectorXd times(3);
  times << 0.0, 0.5, 0.4;
  EXPECT_THROW(solve_body_velocity_ode(g, u, times), InvalidArgument);
  times << -0.1, 0.5, 0.6;
  EXPECT_THROW(solve_body_velocity_ode(g, u, times), InvalidArgument);
  times << 0.0, std::nan(""), 1.0;
  EXPECT_THROW(solve_body_velocity_ode(g, u, times), InvalidArgument);
  times << 0.0, 0.5, 1.0;
  OdeOptions o;
  o.max_step = 0.0;
  EXPECT_THROW(solve_body_velocity_ode(g, u, times, o), InvalidArgument);
  o.max_step = std::nan("");
  EXPECT_THROW(solve_body_velocity_ode(g, u, times, o), InvalidArgument);
  o.max_step = 1e-12;
  EXPECT_THROW(solve_body_velocity_ode(g, u, times, o), ResourceLimit);
  EXPECT_THROW(solve_body_velocity_ode(g, [](double) { return Eigen::VectorXd::Zero(6).eval(); }, times),
               DimensionMismatch);
  EXPECT_THROW(solve_body_velocity_ode(g, [](double) { return Eigen::VectorXd::Constant(3, std::nan("")).eval(); }, times),
               InvalidArgument);
  EXPECT_THROW(solve_body_velocity_ode(g, VelocityField{}, times), InvalidArgument);
}

TEST(SyntheticCurves, ReparameterisedCurveIsTheOdeSolutionAtWarpedTimes) {
  // c^j(s_k) = c^eq(phi_j(s_k)) (3.42): each sample equals the ODE solved to that single time.
  const ProductGroup g{GroupKind::SO3, 3};
  const auto phi = SineDiffeomorphism::random(2);
  const curve::DiscreteCurve c = synthetic_curve(g, 4, phi);
  ASSERT_EQ(c.size(), 100);
  for (int k : {0, 13, 50, 77, 99}) {
    Eigen::VectorXd t(1);
    t << phi(c.grid()[k]);
    OdeOptions fine;
    fine.max_step = 2.5e-4;
    EXPECT_LT(element_distance(c.point(k), solve_shape(g, 4, t, fine).points[0]), 1e-10) << k;
  }
  // and the equidistant curve is sample k at s_k.
  const curve::DiscreteCurve eq = synthetic_curve(g, 4);
  EXPECT_LT(element_distance(eq.point(99), solve_shape(g, 4, curve::uniform_grid(100)).points[99]), 1e-15);
}

TEST(SyntheticCurves, TwelveCurveSetsOnEveryGroup) {
  for (auto kind : {GroupKind::SO3, GroupKind::SE3})
    for (int factors : {1, 3}) {
      const ProductGroup g{kind, factors};
      const CurveSet set = chapter3_curve_set(g);
      ASSERT_EQ(set.curves.size(), 12u);
      ASSERT_EQ(set.warps.size(), 3u);
      EXPECT_EQ(set.shapes, factors == 1 ? std::vector<int>({1, 2, 3}) : std::vector<int>({1, 4, 7}));
      EXPECT_LT(set.max_orthogonality_error, 1e-13) << g.name();  // measured 1.3e-14
      for (size_t i = 0; i < 12; ++i) {
        const auto& c = set.curves[i];
        EXPECT_EQ(c.shape, set.shapes[i / 4]);
        EXPECT_EQ(c.warp, i % 4 == 3 ? -1 : static_cast<int>(i % 4));
        EXPECT_EQ(c.curve.size(), 100);
        EXPECT_EQ(c.curve.group(), g);
        EXPECT_LT((c.curve.point(0).log()).norm(), 1e-15);  // g(0) = e
      }
      // Same shape, same endpoint: phi_j(1) = 1, so c^j(1) = c^eq(1) exactly (same ODE steps).
      for (size_t i = 0; i < 12; ++i)
        EXPECT_LT(element_distance(set.curves[i].curve.point(99), set.curves[i / 4 * 4 + 3].curve.point(99)), 1e-12);
    }
  EXPECT_EQ(chapter3_curve_set({GroupKind::SO3, 3}).curves[5].label, "c_(4,5,6)^2");
  EXPECT_EQ(chapter3_curve_set({GroupKind::SE3, 1}).curves[3].label, "c_1^eq");
}

TEST(SyntheticCurves, DeterministicAcrossRuns) {
  const ProductGroup g{GroupKind::SE3, 1};
  const CurveSet a = chapter3_curve_set(g), b = chapter3_curve_set(g);
  for (size_t i = 0; i < 12; ++i)
    for (int k = 0; k < 100; ++k) {
      EXPECT_EQ(a.curves[i].curve.point(k).rotation(0), b.curves[i].curve.point(k).rotation(0));
      EXPECT_EQ(a.curves[i].curve.point(k).translation(0), b.curves[i].curve.point(k).translation(0));
    }
}

TEST(SyntheticCurves, BadOptions) {
  SyntheticCurveOptions o;
  o.samples = 1;
  EXPECT_THROW(synthetic_curve({GroupKind::SO3, 1}, 1, o), InvalidArgument);
  o.samples = 0;
  EXPECT_THROW(synthetic_curve({GroupKind::SO3, 1}, 1, o), InvalidArgument);
  o.samples = 10;
  EXPECT_THROW(synthetic_curve_at({GroupKind::SO3, 1}, 1, curve::uniform_grid(11), o), DimensionMismatch);
  EXPECT_THROW(synthetic_curve({GroupKind::SO3, 1}, 9 + 1, o), InvalidArgument);
}

TEST(PerturbedTimes, EndpointsFixedLinearInEpsilonAndValidated) {
  const Eigen::VectorXd s = curve::uniform_grid(100);
  const Eigen::VectorXd t1 = perturbed_times(s, 1e-4, 7), t2 = perturbed_times(s, 2e-4, 7);
  EXPECT_EQ(t1[0], 0.0);
  EXPECT_EQ(t1[99], 1.0);
  double moved = 0.0;
  for (int k = 1; k < 99; ++k) {
    // Exact up to rounding s_k + eps z_k once per grid (|s_k| <= 1: 3 half-ulps of 1 = 3.3e-16).
    EXPECT_NEAR(t2[k] - s[k], 2.0 * (t1[k] - s[k]), 3.4e-16);
    moved = std::max(moved, std::abs(t1[k] - s[k]));
  }
  EXPECT_GT(moved, 1e-5);
  EXPECT_TRUE(perturbed_times(s, 0.0, 7).isApprox(s));
  EXPECT_THROW(perturbed_times(s, -1e-3, 7), InvalidArgument);
  EXPECT_THROW(perturbed_times(s, std::nan(""), 7), InvalidArgument);
  EXPECT_THROW(perturbed_times(s, 0.05, 7), InvalidArgument);  // would reorder the grid
}

}  // namespace
