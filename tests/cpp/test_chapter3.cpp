// The chapter-3 experiments (thesis 3.3.4): DP phi recovery at depth 10, block structure of the
// 12x12 d_S* matrices, the depth sweep levelling off, and the perturbation study's order.
// Thresholds are stated from the measured values (see each comment). Debug / sanitizer builds run
// a reduced set (one group, fewer samples) to stay fast.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "synthetic/chapter3_experiments.hpp"

namespace {

using namespace lieshape;
using namespace lieshape::synthetic;
using lie::GroupKind;
using lie::ProductGroup;

#ifdef NDEBUG
constexpr bool kFullRuns = true;
#else
constexpr bool kFullRuns = false;
#endif

std::vector<ProductGroup> groups() {
  if (!kFullRuns) return {{GroupKind::SE3, 3}};
  return {{GroupKind::SO3, 1}, {GroupKind::SE3, 1}, {GroupKind::SO3, 3}, {GroupKind::SE3, 3}};
}

CurveSetOptions set_options() {
  CurveSetOptions o;
  if (!kFullRuns) o.curve.samples = 50;
  return o;
}

TEST(Chapter3, DpDepth10RecoversTheWarps) {
  // Measured (100 samples): mean |phi_hat - phi| 0.0014-0.0016 per group, max 0.0046.
  // 50 samples (Debug runs): mean 0.0026, max 0.0091.
  const double mean_bound = kFullRuns ? 0.004 : 0.008, max_bound = kFullRuns ? 0.01 : 0.02;
  for (const auto& g : groups()) {
    const CurveSet set = chapter3_curve_set(g, set_options());
    double mean = 0.0;
    for (const RecoveryRow& r : dp_recovery(set, {})) {
      EXPECT_LT(r.max_error, max_bound) << g.name() << " shape " << r.shape << " phi_" << r.warp;
      mean += r.mean_error / 9.0;
    }
    EXPECT_LT(mean, mean_bound) << g.name();
  }
}

TEST(Chapter3, DpDistanceMatricesAreBlockDiagonal) {
  // Every same-shape d_S* below every different-shape one. Measured ratios
  // max(intra)/min(inter): SO(3) 0.099, SE(3) 0.066, SO(3)^3 0.065, SE(3)^3 0.067 (100 samples);
  // 0.10-0.15 with 50 samples.
  for (const auto& g : groups()) {
    const DistanceMatrixResult m = dp_distance_matrix(chapter3_curve_set(g, set_options()), {});
    ASSERT_EQ(m.distances.rows(), 12);
    EXPECT_LT(m.ratio, 0.2) << g.name() << ": " << m.max_intra << " / " << m.min_inter;
    for (int a = 0; a < 12; ++a) EXPECT_LT(std::abs(m.distances(a, a)), 1e-12) << g.name();
  }
}

TEST(Chapter3, DepthSweepLevelsOffAfterDepthFour) {
  // Fig. 3.14-3.15: fast decrease, then little change. Measured (SO(3)): mean d_S* 0.770 (depth 1),
  // 0.106 (4), 0.067 (10); the gain after depth 4 is 0.059-0.089 (100 samples), 0.029-0.044 (50)
  // of the gain up to depth 4, so below 1/10 in every group.
  for (const auto& g : groups()) {
    const auto rows = depth_sweep(chapter3_curve_set(g, set_options()), {}, 10);
    ASSERT_EQ(rows.size(), 90u);
    std::vector<double> mean(11, 0.0);
    for (const auto& r : rows) mean[static_cast<size_t>(r.depth)] += r.distance / 9.0;
    for (int d = 2; d <= 10; ++d) EXPECT_LE(mean[d], mean[d - 1] + 1e-12) << g.name() << " depth " << d;
    EXPECT_LT(mean[4] - mean[10], 0.1 * (mean[1] - mean[4])) << g.name();
  }
}

TEST(Chapter3, PerturbationDistancesConvergeWithOrderOne) {
  // Fig. 3.17: d_P*(c^eq, c^eps) ~ eps. Measured orders 1.0014-1.0018 per shape; d_S* equals d_P* (the
  // perturbations stay below a grid cell, where the DP cannot improve on the identity path).
  for (const auto& g : groups()) {
    const CurveSet set = chapter3_curve_set(g, set_options());
    const auto rows = perturbation_study(set, set_options().curve, {}, Chapter3Options::default_epsilons(), 7);
    ASSERT_EQ(rows.size(), 30u);
    for (const auto& r : rows) EXPECT_LE(r.d_s, r.d_p * (1 + 1e-9)) << g.name() << " eps " << r.epsilon;
    for (const auto& f : perturbation_fits(rows)) {
      EXPECT_GT(f.order, 0.95) << g.name() << " " << f.metric << " shape " << f.shape;
      EXPECT_LT(f.order, 1.05) << g.name() << " " << f.metric << " shape " << f.shape;
    }
  }
}

TEST(Chapter3, DriftTableSeparatesTheMethods) {
  // Measured: RKMK4 drift 1.3e-14 (h <= 1e-3) / 4.8e-15 (one step per gap); classical RK4
  // 6.9e-14 / 1.1e-8 (SO(3) fields), 2.9e-13 / 4.8e-8 (SO(3)^3 fields).
  const auto rows = drift_table({GroupKind::SO3, 3}, {});
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].method, "rkmk4");
  EXPECT_LT(rows[0].drift, 1e-13);
  EXPECT_LT(rows[1].drift, 1e-13);
  EXPECT_EQ(rows[3].method, "rk4-matrix");
  EXPECT_GT(rows[3].drift, 1e-9);
  EXPECT_LT(rows[3].drift, 1e-6);
  EXPECT_LT(rows[0].max_error, 1e-10);  // h <= 1e-3 against the 1e-4 reference
}

TEST(Chapter3, LogLogSlopeAndBlockSeparationHelpers) {
  std::vector<double> x, y;
  for (int i = 0; i < 6; ++i) {
    x.push_back(std::ldexp(1.0, -i));
    y.push_back(3.0 * std::pow(x.back(), 1.5));
  }
  EXPECT_NEAR(log_log_slope(x, y), 1.5, 1e-12);
  EXPECT_THROW(log_log_slope({1.0}, {1.0}), InvalidArgument);
  EXPECT_THROW(log_log_slope({1.0, 1.0}, {1.0, 2.0}), InvalidArgument);
  EXPECT_THROW(log_log_slope({1.0, 2.0}, {1.0, -2.0}), InvalidArgument);
  EXPECT_THROW(log_log_slope({1.0, 2.0}, {1.0}), InvalidArgument);

  Eigen::MatrixXd m = Eigen::MatrixXd::Constant(4, 4, 5.0);
  m.block(0, 0, 2, 2) << 0, 1, 2, 0;
  m.block(2, 2, 2, 2) << 0, 3, 0.5, 0;
  m(0, 3) = 4.0;
  double intra, inter;
  block_separation(m, 2, intra, inter);
  EXPECT_EQ(intra, 3.0);
  EXPECT_EQ(inter, 4.0);
  EXPECT_THROW(block_separation(m, 3, intra, inter), InvalidArgument);
}

TEST(Chapter3, BadOptions) {
  const CurveSet set = chapter3_curve_set({GroupKind::SO3, 1}, [] {
    CurveSetOptions o;
    o.curve.samples = 20;
    return o;
  }());
  EXPECT_THROW(depth_sweep(set, {}, 0), InvalidArgument);
  SyntheticCurveOptions c;
  c.samples = 20;
  EXPECT_THROW(perturbation_study(set, c, {}, {0.5}, 1), InvalidArgument);  // reorders the grid
  EXPECT_THROW(perturbation_study(set, c, {}, {-1e-3}, 1), InvalidArgument);
  align::AlignmentOptions bad;
  bad.dp.depth = 0;
  EXPECT_THROW(dp_recovery(set, bad), InvalidArgument);
}

}  // namespace
