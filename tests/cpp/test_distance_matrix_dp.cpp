// DP distance matrices: the prepared-curve pair routine equals align::align_dp exactly, for
// several option sets, grids and groups; the matrix equals pairwise align_dp for any thread count.
#include <gtest/gtest.h>

#include <random>

#include "align/dp_alignment.hpp"
#include "analysis/dp_distance_matrix.hpp"
#include "core/error.hpp"

using namespace lieshape;
using namespace lieshape::analysis;

namespace {

// c_{k+1} = exp(ds xi_k) c_k with a slowly varying random velocity, from a random start.
curve::DiscreteCurve make_curve(std::mt19937_64& rng, const lie::ProductGroup& g, const VectorXd& grid) {
  std::normal_distribution<double> n(0.0, 1.0);
  auto random_xi = [&](double scale) {
    VectorXd xi(g.dim());
    for (Eigen::Index i = 0; i < xi.size(); ++i) xi[i] = scale * n(rng);
    return xi;
  };
  std::vector<lie::ProductElement> pts{lie::ProductElement::exp(g, random_xi(1.0))};
  VectorXd xi = random_xi(3.0);
  for (Eigen::Index k = 0; k + 1 < grid.size(); ++k) {
    xi = 0.8 * xi + 0.6 * random_xi(3.0);
    pts.push_back(lie::ProductElement::exp(g, (grid[k + 1] - grid[k]) * xi) * pts.back());
  }
  return curve::DiscreteCurve(g, grid, std::move(pts));
}

VectorXd random_grid(std::mt19937_64& rng, int samples) {
  std::uniform_real_distribution<double> u(0.5, 1.5);
  VectorXd s(samples);
  s[0] = 0.0;
  for (int k = 1; k < samples; ++k) s[k] = s[k - 1] + u(rng);
  s /= s[samples - 1];
  s[samples - 1] = 1.0;
  return s;
}

std::vector<align::AlignmentOptions> option_sets() {
  std::vector<align::AlignmentOptions> out;
  align::AlignmentOptions plain;  // SquaredL2, product SRVT, Euclidean metric
  plain.dp.depth = 4;
  out.push_back(plain);
  align::AlignmentOptions thesis;  // what the thesis's code does
  thesis.dp.depth = 5;
  thesis.dp.energy = align::DpEnergy::SumOfNorms;
  thesis.dp.lambda = 1e-9;
  thesis.dp.thesis_quirks = true;
  thesis.srvt.normalization = srvt::SrvtNormalization::PerFactor;
  thesis.srvt.metric.rotation_weight = 2.0;
  thesis.srvt.zero_tolerance = 1e-6;
  out.push_back(thesis);
  align::AlignmentOptions regularised = plain;
  regularised.dp.depth = 3;
  regularised.dp.lambda = 0.05;
  out.push_back(regularised);
  return out;
}

}  // namespace

TEST(DpPairDistance, EqualsAlignDpExactly) {
  std::mt19937_64 rng(11);
  for (const lie::GroupKind kind : {lie::GroupKind::SO3, lie::GroupKind::SE3}) {
    const lie::ProductGroup g{kind, 3};
    const auto a = make_curve(rng, g, curve::uniform_grid(21));
    const auto b = make_curve(rng, g, curve::uniform_grid(21));
    const auto c = make_curve(rng, g, random_grid(rng, 17));  // another grid and sample count
    for (const auto& o : option_sets()) {
      const DpPreparedCurve pa = prepare_for_dp(a, o.srvt), pb = prepare_for_dp(b, o.srvt),
                            pc = prepare_for_dp(c, o.srvt);
      EXPECT_EQ(dp_pair_distance(pa, pb, o), align::align_dp(a, b, o).distance);
      EXPECT_EQ(dp_pair_distance(pb, pa, o), align::align_dp(b, a, o).distance);
      EXPECT_EQ(dp_pair_distance(pa, pc, o), align::align_dp(a, c, o).distance);
      EXPECT_EQ(dp_pair_distance(pc, pb, o), align::align_dp(c, b, o).distance);
      EXPECT_GT(dp_pair_distance(pa, pb, o), 0.0);
    }
  }
}

TEST(DpDistanceMatrix, EqualsPairwiseAlignDpForAnyThreadCount) {
  std::mt19937_64 rng(5);
  const lie::ProductGroup g{lie::GroupKind::SO3, 4};
  std::vector<curve::DiscreteCurve> curves;
  for (int i = 0; i < 6; ++i) curves.push_back(make_curve(rng, g, curve::uniform_grid(18 + i % 3)));
  const align::AlignmentOptions o = option_sets()[1];
  DistanceMatrixOptions m;
  m.threads = 1;
  const RowMatrix D1 = dp_distance_matrix(curves, o, m);
  m.threads = 2;
  const RowMatrix D2 = dp_distance_matrix(curves, o, m);
  m.threads = 5;
  const RowMatrix D5 = dp_distance_matrix(curves, o, m);
  EXPECT_EQ(D1, D2);
  EXPECT_EQ(D1, D5);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(D1(i, i), 0.0);
    for (int j = i + 1; j < 6; ++j) {
      const double expected = align::align_dp(curves[static_cast<size_t>(i)], curves[static_cast<size_t>(j)], o).distance;
      EXPECT_EQ(D1(i, j), expected);
      EXPECT_EQ(D1(j, i), expected);
    }
  }
}

TEST(DpDistanceMatrix, ReparameterisedCopyIsCloserThanOtherCurves) {
  // A curve and its own resampling under a warp are near each other after alignment.
  std::mt19937_64 rng(9);
  const lie::ProductGroup g{lie::GroupKind::SO3, 2};
  const auto base = make_curve(rng, g, curve::uniform_grid(40));
  VectorXd phi(40);
  for (int k = 0; k < 40; ++k) {
    const double s = k / 39.0;
    phi[k] = s * s * (3.0 - 2.0 * s) * 0.5 + 0.5 * s;  // smooth increasing warp
  }
  const auto warped = curve::reparameterize(base, phi);
  const auto other = make_curve(rng, g, curve::uniform_grid(40));
  align::AlignmentOptions o;
  o.dp.depth = 6;
  const RowMatrix D = dp_distance_matrix({base, warped, other}, o);
  EXPECT_LT(D(0, 1), 0.5 * D(0, 2));
  EXPECT_LT(D(0, 1), 0.5 * D(1, 2));
}

TEST(DpDistanceMatrix, RejectsMixedGroupsAndPropagatesDpErrors) {
  std::mt19937_64 rng(1);
  const auto a = make_curve(rng, {lie::GroupKind::SO3, 2}, curve::uniform_grid(10));
  const auto b = make_curve(rng, {lie::GroupKind::SO3, 3}, curve::uniform_grid(10));
  EXPECT_THROW(dp_distance_matrix({a, b}, {}), DimensionMismatch);
  // Sample counts too different for depth 1 are no longer refused (the resolution policy gives
  // both 31 samples); an error of the DP itself (a bad lambda) surfaces from the worker.
  const auto c = make_curve(rng, {lie::GroupKind::SO3, 2}, curve::uniform_grid(31));
  align::AlignmentOptions o;
  o.dp.depth = 1;
  DistanceMatrixOptions m;
  m.threads = 2;
  EXPECT_NO_THROW(dp_distance_matrix({a, c, a}, o, m));
  o.dp.lambda = -1.0;
  EXPECT_THROW(dp_distance_matrix({a, c, a}, o, m), InvalidArgument);
  EXPECT_EQ(dp_distance_matrix({}, o).size(), 0);
}
