// Sampling the piecewise-geodesic curve with its segment logarithms (curve/geodesic_sampling.hpp):
// the samples are evaluate()'s, the logarithms those of the sampled curve (segment_logs), and the
// CurveEvaluator gives the same values with and without cached logarithms.
#include <gtest/gtest.h>

#include <random>

#include "core/error.hpp"
#include "curve/discrete_curve.hpp"
#include "curve/geodesic_sampling.hpp"
#include "test_support.hpp"

using namespace lieshape;
using namespace lieshape::curve;
using namespace lieshape::testutil;
using lie::GroupKind;
using lie::ProductGroup;

namespace {

double max_element_gap(const lie::ProductElement& a, const lie::ProductElement& b) {
  double gap = 0.0;
  for (int i = 0; i < a.group().factors; ++i) {
    gap = std::max(gap, (a.rotation(i) - b.rotation(i)).cwiseAbs().maxCoeff());
    if (a.group().kind == GroupKind::SE3) gap = std::max(gap, (a.translation(i) - b.translation(i)).cwiseAbs().maxCoeff());
  }
  return gap;
}

// Parameters: `fine` uniform ones (resampling), or a warp-like non-decreasing sequence with
// repeats, knots of c hit exactly, and both ends.
Eigen::VectorXd warp_like(std::mt19937_64& rng, const DiscreteCurve& c, int n) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> t{0.0, 1.0};
  for (int k = 1; k < c.segments(); k += 3) t.push_back(c.grid()[k]);  // knots exactly
  while (static_cast<int>(t.size()) < n - 2) t.push_back(u(rng));
  t.push_back(t[2]);  // a repeated value
  t.push_back(0.5);
  std::sort(t.begin(), t.end());
  return Eigen::Map<Eigen::VectorXd>(t.data(), static_cast<Eigen::Index>(t.size()));
}

}  // namespace

class GeodesicSampling : public ::testing::TestWithParam<GroupKind> {};

TEST_P(GeodesicSampling, SamplesAndLogsAgreeWithEvaluateAndSegmentLogs) {
  std::mt19937_64 rng(41);
  const ProductGroup g{GetParam(), 4};
  for (int trial = 0; trial < 6; ++trial) {
    const int samples = 3 + 17 * trial;
    const Eigen::VectorXd grid = trial % 2 ? random_grid(rng, samples) : uniform_grid(samples);
    const DiscreteCurve c = random_curve(rng, g, samples, &grid);
    const RowMatrix logs = segment_logs(c);
    for (const int fine : {2, samples, 4 * samples + 1}) {
      for (int kind = 0; kind < 2; ++kind) {
        const Eigen::VectorXd t = kind == 0 ? uniform_grid(fine) : warp_like(rng, c, fine + 4);
        const Eigen::VectorXd on = uniform_grid(static_cast<int>(t.size()));
        const SampledCurve s = sample_with_logs(c, logs, t, on);
        ASSERT_EQ(s.curve.size(), t.size());
        EXPECT_EQ(s.curve.grid(), on);
        for (Eigen::Index m = 0; m < t.size(); ++m)
          EXPECT_LT(max_element_gap(s.curve.point(static_cast<int>(m)), evaluate(c, t[m])), 1e-14) << "sample " << m;
        // The logarithms by the same-segment rule against logarithms of the samples themselves.
        const RowMatrix direct = segment_logs(s.curve);
        ASSERT_EQ(s.logs.rows(), direct.rows());
        EXPECT_LT((s.logs - direct).cwiseAbs().maxCoeff(), 1e-13) << "trial " << trial << " fine " << fine;
      }
    }
  }
}

TEST_P(GeodesicSampling, EvaluatorWithCachedLogsGivesTheSameValues) {
  std::mt19937_64 rng(7);
  const ProductGroup g{GetParam(), 3};
  const DiscreteCurve c = random_curve(rng, g, 23);
  const RowMatrix logs = segment_logs(c);
  CurveEvaluator plain(c), cached(c, &logs);
  for (const double t : {0.0, 0.013, 0.2, 0.5, 0.51, 0.99, 1.0}) {
    const lie::ProductElement a = plain(t), b = cached(t), e = evaluate(c, t);
    EXPECT_EQ(max_element_gap(a, b), 0.0) << t;
    EXPECT_EQ(max_element_gap(a, e), 0.0) << t;
  }
  // evaluate() against the group's own geodesic (2.19), computed with ProductElement products.
  for (const double t : {0.013, 0.2, 0.51, 0.99}) {
    const int k = static_cast<int>(t * c.segments());
    const double u = t * c.segments() - k;
    EXPECT_LT(max_element_gap(evaluate(c, t), lie::geodesic(c.point(k), c.point(k + 1), u)), 1e-14) << t;
  }
  // The velocities (3.4) are the logarithms over the segment lengths.
  const RowMatrix eta = right_log_derivative(c);
  for (int k = 0; k < c.segments(); ++k)
    EXPECT_EQ(eta.row(k), logs.row(k) * (1.0 / (c.grid()[k + 1] - c.grid()[k])));
}

TEST_P(GeodesicSampling, RefusesDecreasingParametersAndWrongSizes) {
  std::mt19937_64 rng(3);
  const ProductGroup g{GetParam(), 2};
  const DiscreteCurve c = random_curve(rng, g, 9);
  const RowMatrix logs = segment_logs(c);
  Eigen::VectorXd t(4), on = uniform_grid(4);
  t << 0.0, 0.6, 0.5, 1.0;
  try {
    sample_with_logs(c, logs, t, on);
    FAIL() << "decreasing parameters accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("decrease at index 2"), std::string::npos) << e.what();
  }
  t << 0.0, 0.5, 0.6, 1.5;
  EXPECT_THROW(sample_with_logs(c, logs, t, on), InvalidArgument);
  t << 0.0, 0.5, 0.6, 1.0;
  EXPECT_THROW(sample_with_logs(c, logs.topRows(3), t, on), DimensionMismatch);
  EXPECT_THROW(sample_with_logs(c, logs, t, uniform_grid(5)), DimensionMismatch);
}

INSTANTIATE_TEST_SUITE_P(Groups, GeodesicSampling, ::testing::Values(GroupKind::SO3, GroupKind::SE3));
