// Geodesic-interpolation alignment by Levenberg-Marquardt (thesis 3.4, 3.44-3.45).
#include <gtest/gtest.h>

#include <unsupported/Eigen/NumericalDiff>

#include <cmath>
#include <random>

#include "align/geodesic_lm_alignment.hpp"
#include "core/error.hpp"
#include "core/normal_sampler.hpp"
#include "synthetic/synthetic_curves.hpp"

namespace {

using namespace lieshape;
using align::GeodesicLmOptions;
using lie::GroupKind;
using lie::ProductGroup;

#ifdef NDEBUG
constexpr bool kFullRuns = true;
#else
constexpr bool kFullRuns = false;  // Debug / sanitizer builds: fewer pairs
#endif

TEST(SoftmaxWarp, MonotoneByConstructionWithExactEnds) {
  NormalSampler n(1);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd theta(19);
    for (auto& x : theta) x = (trial < 25 ? 1.0 : 30.0) * n.standard();
    const Eigen::VectorXd y = align::softmax_node_values(theta);
    ASSERT_EQ(y.size(), 21);
    EXPECT_EQ(y[0], 0.0);
    EXPECT_EQ(y[20], 1.0);
    for (int m = 1; m <= 20; ++m) EXPECT_GE(y[m], y[m - 1]);
    if (trial < 25)
      for (int m = 1; m <= 20; ++m) EXPECT_GT(y[m], y[m - 1]);
  }
  const Eigen::VectorXd id = align::softmax_node_values(Eigen::VectorXd::Zero(9));
  for (int m = 0; m <= 10; ++m) EXPECT_NEAR(id[m], m / 10.0, 1e-15);
  EXPECT_THROW(align::softmax_node_values(Eigen::VectorXd::Constant(3, std::nan(""))), InvalidArgument);
}

TEST(SoftmaxWarp, PiecewiseLinearInterpolation) {
  Eigen::VectorXd nodes(3);
  nodes << 0.0, 0.8, 1.0;
  Eigen::VectorXd at(5);
  at << 0.0, 0.25, 0.5, 0.75, 1.0;
  const Eigen::VectorXd y = align::piecewise_linear_warp(nodes, at);
  EXPECT_NEAR(y[1], 0.4, 1e-15);
  EXPECT_NEAR(y[2], 0.8, 1e-15);
  EXPECT_NEAR(y[3], 0.9, 1e-15);
  EXPECT_EQ(y[4], 1.0);
  at[2] = 1.2;
  EXPECT_THROW(align::piecewise_linear_warp(nodes, at), InvalidArgument);
}

TEST(GeodesicCost, IsTheSumOfSquaredFrobeniusNormsOfTheLogs) {
  const ProductGroup g{GroupKind::SO3, 3};
  const auto a = synthetic::synthetic_curve(g, 1), b = synthetic::synthetic_curve(g, 4);
  const Eigen::VectorXd phi = synthetic::SineDiffeomorphism::random(1)(a.grid());
  double expected = 0.0;
  for (int k = 0; k < b.size(); ++k) {
    const Eigen::VectorXd w = (curve::evaluate(a, phi[k]).inverse() * b.point(k)).log();
    for (int f = 0; f < 3; ++f) expected += lie::hat(w.segment<3>(3 * f)).squaredNorm();  // ||.||_F^2, (3.45)
  }
  EXPECT_NEAR(align::geodesic_interpolation_cost(a, b, phi), expected, 1e-12 * expected);
  EXPECT_NEAR(align::geodesic_interpolation_cost(a, a, a.grid()), 0.0, 1e-20);
}

TEST(GeodesicResidual, ChainRuleJacobianMatchesNumericalDiff) {
  for (auto kind : {GroupKind::SO3, GroupKind::SE3}) {
    const ProductGroup g{kind, 3};
    const auto ceq = synthetic::synthetic_curve(g, 4), cj = synthetic::synthetic_curve(g, 4, synthetic::SineDiffeomorphism::random(2));
    align::GeodesicResidual f(ceq, cj, 12, lie::AlgebraMetric::frobenius());
    Eigen::NumericalDiff<align::GeodesicResidual, Eigen::Central> nd(f);
    NormalSampler n(3);
    Eigen::VectorXd theta(f.inputs());
    for (auto& x : theta) x = 0.4 * n.standard();
    Eigen::MatrixXd J1, J2(f.values(), f.inputs());
    f.df(theta, J1);
    nd.df(theta, J2);
    // Measured: relative difference ~1e-7 (central differences in theta and in t).
    EXPECT_LT((J1 - J2).cwiseAbs().maxCoeff(), 1e-5 * J2.cwiseAbs().maxCoeff()) << g.name();
  }
}

TEST(GeodesicLm, RecoversAnExactlyRepresentableWarp) {
  // h = g o phi* with phi* piecewise linear on the LM's own nodes: the optimum is phi* with cost 0.
  const ProductGroup g{GroupKind::SE3, 1};
  const auto c = synthetic::synthetic_curve(g, 2);
  Eigen::VectorXd theta(9);
  theta << 0.3, -0.4, 0.5, 0.1, -0.2, 0.6, -0.5, 0.2, 0.0;
  const Eigen::VectorXd nodes = align::softmax_node_values(theta);
  const Eigen::VectorXd phi_true = align::piecewise_linear_warp(nodes, c.grid());
  const auto h = curve::reparameterize(c, phi_true);
  GeodesicLmOptions o;
  o.pieces = 10;
  const auto r = align::align_geodesic_lm(c, h, o);
  EXPECT_LT(r.cost, 1e-12);
  EXPECT_LT((r.node_values - nodes).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((r.phi - phi_true).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_GT(r.identity_cost, 1e-2);
}

TEST(GeodesicLm, RecoversThePhiOfSameShapePairs) {
  // c^eq aligned to c^j = c^eq o phi_j: phi_hat ~ phi_j. Measured over all 9 pairs per group:
  // mean |phi_hat - phi| <= 0.0004, max <= 0.0023 (20 pieces; the piecewise-linear phi limits it).
  for (auto kind : {GroupKind::SO3, GroupKind::SE3})
    for (int factors : {1, 3}) {
      if (!kFullRuns && factors == 1) continue;
      const ProductGroup g{kind, factors};
      const auto set = synthetic::chapter3_curve_set(g);
      for (int s = 0; s < 3; ++s)
        for (int j = 0; j < 3; ++j) {
          if (!kFullRuns && j != s) continue;
          const auto& ceq = set.curves[static_cast<size_t>(4 * s + 3)].curve;
          const auto& cj = set.curves[static_cast<size_t>(4 * s + j)].curve;
          const auto r = align::align_geodesic_lm(ceq, cj);
          const Eigen::VectorXd err = (r.phi - set.warps[static_cast<size_t>(j)](cj.grid())).cwiseAbs();
          EXPECT_LT(err.mean(), 0.002) << g.name() << " shape " << s << " phi_" << j + 1;
          EXPECT_LT(err.maxCoeff(), 0.01) << g.name() << " shape " << s << " phi_" << j + 1;
          EXPECT_LT(r.cost, 1e-3 * r.identity_cost);
        }
    }
}

TEST(GeodesicLm, RestartsAreSeededAndNumericalDiffAgrees) {
  const ProductGroup g{GroupKind::SO3, 1};
  const auto ceq = synthetic::synthetic_curve(g, 1), cj = synthetic::synthetic_curve(g, 1, synthetic::SineDiffeomorphism::random(3));
  GeodesicLmOptions o;
  o.pieces = 8;
  o.restarts = 3;
  o.seed = 5;
  const auto a = align::align_geodesic_lm(ceq, cj, o), b = align::align_geodesic_lm(ceq, cj, o);
  ASSERT_EQ(a.start_costs.size(), 3u);
  EXPECT_EQ(a.start_costs, b.start_costs);
  EXPECT_EQ(a.phi, b.phi);
  EXPECT_EQ(a.cost, *std::min_element(a.start_costs.begin(), a.start_costs.end()));
  o.jacobian = align::LmJacobian::NumericalDiff;
  const auto c = align::align_geodesic_lm(ceq, cj, o);
  EXPECT_NEAR(c.cost, a.cost, 1e-6 * a.identity_cost);
  EXPECT_LT((c.phi - a.phi).cwiseAbs().maxCoeff(), 1e-4);
  o.restarts = 1;
  EXPECT_EQ(align::align_geodesic_lm(ceq, cj, o).start_costs.size(), 1u);
}

TEST(GeodesicLm, OnePieceIsTheIdentity) {
  const ProductGroup g{GroupKind::SO3, 1};
  const auto a = synthetic::synthetic_curve(g, 1), b = synthetic::synthetic_curve(g, 2);
  GeodesicLmOptions o;
  o.pieces = 1;
  const auto r = align::align_geodesic_lm(a, b, o);
  EXPECT_LT((r.phi - a.grid()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_DOUBLE_EQ(r.cost, r.identity_cost);
}

TEST(GeodesicLm, RejectsBadInput) {
  const auto a = synthetic::synthetic_curve({GroupKind::SO3, 1}, 1);
  const auto b = synthetic::synthetic_curve({GroupKind::SE3, 1}, 1);
  EXPECT_THROW(align::align_geodesic_lm(a, b), DimensionMismatch);
  auto bad = [&](auto mutate, auto exception_tag) {
    GeodesicLmOptions o;
    mutate(o);
    EXPECT_THROW(align::align_geodesic_lm(a, a, o), decltype(exception_tag));
  };
  bad([](GeodesicLmOptions& o) { o.pieces = 0; }, InvalidArgument(""));
  bad([](GeodesicLmOptions& o) { o.pieces = 1000000; }, ResourceLimit(""));
  bad([](GeodesicLmOptions& o) { o.restarts = 0; }, InvalidArgument(""));
  bad([](GeodesicLmOptions& o) { o.initial_spread = std::nan(""); }, InvalidArgument(""));
  bad([](GeodesicLmOptions& o) { o.initial_spread = -1.0; }, InvalidArgument(""));
  bad([](GeodesicLmOptions& o) { o.tolerance = 0.0; }, InvalidArgument(""));
  bad([](GeodesicLmOptions& o) { o.max_evaluations = 0; }, InvalidArgument(""));
  bad([](GeodesicLmOptions& o) { o.metric.rotation_weight = 0.0; }, InvalidArgument(""));
  EXPECT_THROW(align::geodesic_interpolation_cost(a, a, Eigen::VectorXd::Zero(5)), DimensionMismatch);
  Eigen::VectorXd phi = a.grid();
  phi[3] = 1.5;
  EXPECT_THROW(align::geodesic_interpolation_cost(a, a, phi), InvalidArgument);
}

}  // namespace
