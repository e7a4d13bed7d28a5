// The elastic (Karcher) mean and median (cpp/shape/elastic_mean.hpp), checked against
// independently computed alignments: reparameterisations, Frechet values at the inputs, input
// order, a common right translation, the centring of the warps and an outlier.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "align/dp_alignment.hpp"
#include "align/elastic_dp.hpp"
#include "core/error.hpp"
#include "shape/elastic_mean.hpp"
#include "shape/warp.hpp"
#include "test_support.hpp"

using namespace lieshape;
using curve::DiscreteCurve;
using lie::GroupKind;
using lie::ProductElement;
using lie::ProductGroup;

namespace {

// Both groups natively (4.6 s CPU in Release); SO(3) only under the sanitizers.
#ifdef LIESHAPE_UNDER_SANITIZER
const std::vector<GroupKind> kKinds{GroupKind::SO3};
#else
const std::vector<GroupKind> kKinds{GroupKind::SO3, GroupKind::SE3};
#endif

// A closed-form curve in G^n (as in test_elastic_dp.cpp) with a shape parameter `b` that bends it.
ProductElement closed_form(const ProductGroup& g, double t, double bend = 0.0) {
  ProductElement p(g);
  for (int i = 0; i < g.factors; ++i) {
    lie::Vector6 a, b;
    a << 1.0 + i, -0.5 * i, 2.0, 0.5, -1.0, 0.3 * i;
    b << 0.3 + bend, 0.8 - 0.2 * i, -0.4 * i + bend, 1.0, 0.2, -0.7;
    const lie::SE3 x = lie::se3_exp(t * a) * lie::se3_exp(std::sin(2 * M_PI * t) * b);
    p.rotation(i) = x.R;
    if (g.kind == GroupKind::SE3) p.translation(i) = x.t;
  }
  return p;
}

DiscreteCurve sampled(const ProductGroup& g, const Eigen::VectorXd& grid, double bend,
                      double (*warp)(double) = nullptr) {
  std::vector<ProductElement> pts;
  for (Eigen::Index k = 0; k < grid.size(); ++k) pts.push_back(closed_form(g, warp ? warp(grid[k]) : grid[k], bend));
  return DiscreteCurve(g, grid, pts);
}

double warp_plus(double t) { return t + 0.9 * std::sin(2 * M_PI * t) / (2 * M_PI); }
double warp_minus(double t) { return t - 0.9 * std::sin(2 * M_PI * t) / (2 * M_PI); }
double warp_cubic(double t) { return t * t * (3 - 2 * t); }

// F(mu) computed here with align_dp, independently of the module.
double frechet(const DiscreteCurve& mu, const std::vector<DiscreteCurve>& cs, const align::AlignmentOptions& o,
               shape::Statistic s) {
  double sum = 0.0;
  for (const auto& c : cs) {
    const double d = align::align_dp(mu, c, o).distance;
    sum += s == shape::Statistic::Mean ? d * d : d;
  }
  return sum / static_cast<double>(cs.size());
}

double max_point_difference(const DiscreteCurve& a, const DiscreteCurve& b) {
  double m = 0.0;
  for (int k = 0; k < a.size(); ++k)
    for (int i = 0; i < a.group().factors; ++i) {
      m = std::max(m, (a.point(k).rotation(i) - b.point(k).rotation(i)).cwiseAbs().maxCoeff());
      m = std::max(m, (a.point(k).translation(i) - b.point(k).translation(i)).cwiseAbs().maxCoeff());
    }
  return m;
}

// A noisy set: bent copies of one shape, each warped, on grids of different sizes.
std::vector<DiscreteCurve> noisy_set(const ProductGroup& g) {
  const double bends[] = {-0.4, 0.3, -0.3, 0.4, 0.35};  // no input near the centre 0.07
  double (*warps[])(double) = {nullptr, warp_plus, warp_minus, warp_cubic, nullptr};
  const int samples[] = {61, 55, 70, 61, 64};
  std::vector<DiscreteCurve> out;
  for (int i = 0; i < 5; ++i) out.push_back(sampled(g, curve::uniform_grid(samples[i]), bends[i], warps[i]));
  return out;
}

// The set at its common sample count (align/resolution_policy.hpp), where elastic_mean holds it:
// pairwise, the policy would compare two inputs at their own pair's count instead.
std::vector<DiscreteCurve> at_common_samples(const std::vector<DiscreteCurve>& set) {
  int m = 0;
  for (const auto& c : set) m = std::max(m, c.size());
  std::vector<DiscreteCurve> out;
  for (const auto& c : set) out.push_back(c.size() == m ? c : curve::resample(c, curve::uniform_grid(m)));
  return out;
}

align::AlignmentOptions sum_of_norms() {
  align::AlignmentOptions o;
  o.dp = {10, align::DpEnergy::SumOfNorms, 0.0, false};
  return o;
}

}  // namespace

TEST(ElasticMean, MeanOfACurveAndItsReparameterisationsIsThatCurve) {
  for (GroupKind kind : kKinds) {
    const ProductGroup g{kind, 3};
    const Eigen::VectorXd grid = curve::uniform_grid(101);
    const DiscreteCurve c = sampled(g, grid, 0.0);
    // c itself is not among them.
    const std::vector<DiscreteCurve> set{sampled(g, grid, 0.0, warp_plus), sampled(g, grid, 0.0, warp_minus),
                                         sampled(g, grid, 0.0, warp_cubic)};
    for (auto energy : {align::DpEnergy::SquaredL2, align::DpEnergy::SumOfNorms}) {
      shape::ElasticMeanOptions o;
      o.alignment.dp = {10, energy, 0.0, false};
      const shape::ElasticMean m = shape::elastic_mean(set, o);
      // The scale of the problem: how far the inputs are from c before alignment.
      double unaligned = 0.0, floor = 0.0;
      for (const auto& x : set) {
        const align::Alignment a = align::align_dp(c, x, o.alignment);
        unaligned = std::max(unaligned, a.unaligned_distance);
        floor = std::max(floor, a.distance);  // how well the DP can undo each warp
      }
      // Measured: d(c, mean) = 0.09-0.13 against unaligned distances 1.97-2.63 (4.7-5%): the
      // DP's piecewise-linear warps on 100 segments cannot undo these strong warps (slopes 0.1 to
      // 1.9) better than that, and d(c, mean) is within that floor.
      const double d = align::align_dp(c, m.curve, o.alignment).distance;
      EXPECT_LE(d, floor + 1e-12) << g.name();
      EXPECT_LT(d, 0.07 * unaligned) << g.name();
      // F at the mean does not exceed F at the best input (the DP's floor, ~0.005 here).
      EXPECT_LE(m.frechet, *std::min_element(m.input_frechet.begin(), m.input_frechet.end())) << g.name();
      // The mean starts where c does (all inputs start at c(0)).
      EXPECT_LT(max_point_difference(curve::resample(m.curve, grid), c), 1.0) << g.name();
      for (int i = 0; i < g.factors; ++i)
        EXPECT_LT((m.curve.point(0).rotation(i) - c.point(0).rotation(i)).norm(), 1e-12);
    }
  }
}

TEST(ElasticMean, FrechetFunctionAtTheMeanIsAtMostAtEveryInput) {
  for (GroupKind kind : kKinds) {
    const ProductGroup g{kind, 2};
    const std::vector<DiscreteCurve> set = noisy_set(g);
    for (auto stat : {shape::Statistic::Mean, shape::Statistic::Median}) {
      shape::ElasticMeanOptions o;
      o.alignment = sum_of_norms();
      o.statistic = stat;
      const shape::ElasticMean m = shape::elastic_mean(set, o);
      double best_input = INFINITY;
      const std::vector<DiscreteCurve> held = at_common_samples(set);
      for (std::size_t j = 0; j < set.size(); ++j) {
        const double fj = frechet(held[j], held, o.alignment, stat);
        EXPECT_NEAR(m.input_frechet[j], fj, 1e-12 * std::max(1.0, fj)) << j;
        best_input = std::min(best_input, fj);
      }
      // The reported F is F at the returned curve, recomputed here by align_dp.
      const double at_mean = frechet(m.curve, set, o.alignment, stat);
      EXPECT_NEAR(at_mean, m.frechet, 1e-12 * at_mean);
      // (up to rounding: the median ends at the medoid, recomputed here from its right translate)
      EXPECT_LE(at_mean, best_input * (1.0 + 1e-12));
      if (stat == shape::Statistic::Mean) {
        // The iteration does real work: measured F(mean) / F(medoid) = 0.68 (SO(3)), 0.72 (SE(3)),
        // in 4 iterations. The median of this set lies at an input (in one dimension it would be
        // the sample median 0.3): its first Weiszfeld step does not decrease F.
        EXPECT_LT(at_mean, 0.8 * best_input) << g.name();
      } else {
        EXPECT_LE(m.frechet, best_input) << g.name();
      }
      EXPECT_DOUBLE_EQ(m.history.front().frechet, best_input);
      double last = m.history.front().frechet;
      for (std::size_t k = 1; k < m.history.size(); ++k) {
        if (!m.history[k].accepted) {
          EXPECT_GE(m.history[k].frechet, last);
          EXPECT_EQ(k + 1, m.history.size());  // a rejected candidate ends the iteration
          continue;
        }
        EXPECT_LT(m.history[k].frechet, last);
        last = m.history[k].frechet;
      }
      EXPECT_NEAR(last, m.frechet, 1e-12 * last);
      EXPECT_TRUE(m.converged);
      EXPECT_EQ(m.alignment.curves.size(), set.size());
    }
  }
}

TEST(ElasticMean, WarpsToTheCentredMeanAverageToTheIdentity) {
  const ProductGroup g{GroupKind::SO3, 3};
  const std::vector<DiscreteCurve> set = noisy_set(g);
  shape::ElasticMeanOptions o;
  o.alignment = sum_of_norms();
  std::vector<Eigen::VectorXd> phis;
  const shape::ElasticMean centred = shape::elastic_mean(set, o);
  for (const auto& a : centred.alignment.curves) phis.push_back(a.phi);
  const double dev_centred = shape::warp_deviation(centred.alignment.grid, shape::mean_warp(phis));
  o.centre = false;
  o.initial = 3;  // start at the input warped by the cubic, so the mean inherits its parameterisation
  const shape::ElasticMean raw = shape::elastic_mean(set, o);
  phis.clear();
  for (const auto& a : raw.alignment.curves) phis.push_back(a.phi);
  const double dev_raw = shape::warp_deviation(raw.alignment.grid, shape::mean_warp(phis));
  // Measured: 0.004 centred (the last iteration's change) vs 0.046.
  EXPECT_LT(dev_centred, 0.03);
  EXPECT_GT(dev_raw, 2 * dev_centred);
}

TEST(ElasticMean, DoesNotDependOnTheInputOrder) {
  const ProductGroup g{GroupKind::SE3, 2};
  const std::vector<DiscreteCurve> set = noisy_set(g);
  const std::vector<int> order{3, 0, 4, 2, 1};
  std::vector<DiscreteCurve> permuted;
  for (int i : order) permuted.push_back(set[static_cast<std::size_t>(i)]);
  for (auto stat : {shape::Statistic::Mean, shape::Statistic::Median}) {
    shape::ElasticMeanOptions o;
    o.alignment = sum_of_norms();
    o.statistic = stat;
    const shape::ElasticMean a = shape::elastic_mean(set, o);
    const shape::ElasticMean b = shape::elastic_mean(permuted, o);
    ASSERT_EQ(a.curve.size(), b.curve.size());
    // Summation order only changes rounding (~1e-16); the DP's decisions do not change.
    EXPECT_LT(max_point_difference(a.curve, b.curve), 1e-9);
    EXPECT_NEAR(a.frechet, b.frechet, 1e-12);
    EXPECT_EQ(a.history.size(), b.history.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
      const auto& x = a.alignment.curves[static_cast<std::size_t>(order[k])];
      const auto& y = b.alignment.curves[k];
      EXPECT_NEAR(x.distance, y.distance, 1e-9);
      EXPECT_LT((x.phi - y.phi).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
}

TEST(ElasticMean, CommonRightTranslationMovesTheMeanWithIt) {
  std::mt19937_64 rng(16);
  for (GroupKind kind : kKinds) {
    const ProductGroup g{kind, 2};
    const std::vector<DiscreteCurve> set = noisy_set(g);
    const ProductElement h = testutil::random_element(rng, g);
    std::vector<DiscreteCurve> moved;
    for (const auto& c : set) {
      std::vector<ProductElement> pts;
      for (const auto& p : c.points()) pts.push_back(p * h);
      moved.emplace_back(g, c.grid(), pts);
    }
    shape::ElasticMeanOptions o;
    o.alignment = sum_of_norms();
    const shape::ElasticMean a = shape::elastic_mean(set, o);
    const shape::ElasticMean b = shape::elastic_mean(moved, o);
    std::vector<ProductElement> expected;
    for (const auto& p : a.curve.points()) expected.push_back(p * h);
    ASSERT_EQ(a.curve.size(), b.curve.size());
    EXPECT_LT(max_point_difference(b.curve, DiscreteCurve(g, a.curve.grid(), expected)), 1e-9) << g.name();
    EXPECT_NEAR(a.frechet, b.frechet, 1e-12);
  }
}

TEST(ElasticMean, MedianResistsAnOutlier) {
  const ProductGroup g{GroupKind::SO3, 2};
  const Eigen::VectorXd grid = curve::uniform_grid(61);
  std::vector<DiscreteCurve> set;
  for (double bend : {-0.05, 0.0, 0.03, 0.06}) set.push_back(sampled(g, grid, bend));
  set.push_back(sampled(g, grid, 2.5));  // far from the others
  const DiscreteCurve centre = sampled(g, grid, 0.01);
  shape::ElasticMeanOptions o;
  o.alignment = sum_of_norms();
  const shape::ElasticMean mean = shape::elastic_mean(set, o);
  o.statistic = shape::Statistic::Median;
  const shape::ElasticMean median = shape::elastic_mean(set, o);
  const double d_mean = align::align_dp(centre, mean.curve, o.alignment).distance;
  const double d_median = align::align_dp(centre, median.curve, o.alignment).distance;
  // The mean moves 1/5 of the way to the outlier; the median stays with the four (measured
  // 0.11 vs 0.84).
  EXPECT_LT(d_median, 0.5 * d_mean);
}

TEST(ElasticMean, DurationsSetTheCommonCountByTheResolutionPolicy) {
  // The noisy set as clips of 120 Hz (seconds = (samples - 1) / 120) compared at 30 samples per
  // second: the mean is the mean of the set resampled to the finest effective count, bit for bit.
  const ProductGroup g{GroupKind::SO3, 2};
  const std::vector<DiscreteCurve> set = noisy_set(g);
  shape::ElasticMeanOptions o;
  o.alignment = sum_of_norms();
  o.alignment.resolution.samples_per_second = 30.0;
  int m = 0;
  for (const auto& c : set) {
    o.seconds.push_back((c.size() - 1) / 120.0);
    m = std::max(m, static_cast<int>(std::lround(o.seconds.back() * 30.0)) + 1);
  }
  ASSERT_LT(m, set.front().size());
  const shape::ElasticMean timed = shape::elastic_mean(set, o);
  EXPECT_EQ(timed.curve.size(), m);
  std::vector<DiscreteCurve> resampled;
  for (const auto& c : set) resampled.push_back(curve::resample(c, curve::uniform_grid(m)));
  shape::ElasticMeanOptions plain = o;
  plain.seconds.clear();
  const shape::ElasticMean direct = shape::elastic_mean(resampled, plain);
  EXPECT_EQ(max_point_difference(timed.curve, direct.curve), 0.0);
  EXPECT_EQ(timed.frechet, direct.frechet);
  // Without durations the counts are the curves' own (the finest is 70).
  EXPECT_EQ(shape::elastic_mean(set, plain).curve.size(), 70);
  o.seconds.pop_back();
  EXPECT_THROW(shape::elastic_mean(set, o), InvalidArgument);
}

TEST(ElasticMean, AboveTheFullBandSizeEveryUpdateIsOnTheUniformGridSoLongCurvesAlignBanded) {
  // Centring by moving the grid to phibar(s_k) sends every alignment after the medoid search to
  // the full O(N^2) DP (the multi-resolution DP needs uniform grids): long recordings were refused
  // at the table limit (and aligned ~80x slower). Above the multi-resolution DP's full-band size
  // the centring is taken on the uniform grid instead; here that size is lowered below these
  // 801-sample curves, and the limit admits their multi-resolution DP but not the full DP of a
  // non-uniform pair (its 801^2 parents alone take 1.2 MiB).
  const ProductGroup g{GroupKind::SO3, 2};
  const Eigen::VectorXd grid = curve::uniform_grid(801);
  const std::vector<DiscreteCurve> set{sampled(g, grid, -0.3, warp_plus), sampled(g, grid, 0.3),
                                       sampled(g, grid, 0.1, warp_minus)};
  shape::ElasticMeanOptions o;
  o.alignment.multires.full_below = 512;
  o.alignment.dp.max_table_bytes = 1.0 * 1024 * 1024;
  Eigen::VectorXd bent = grid;
  for (Eigen::Index k = 0; k < bent.size(); ++k) bent[k] = warp_cubic(grid[k]);
  const DiscreteCurve non_uniform = curve::resample(set[1], bent);
  EXPECT_THROW(align::align_dp(non_uniform, set[0], o.alignment), ResourceLimit);
  const shape::ElasticMean mean = shape::elastic_mean(set, o);
  ASSERT_GE(mean.history.size(), 2u);
  ASSERT_TRUE(mean.history[1].accepted);
  EXPECT_GT(mean.history[1].warp_deviation, 1e-3);  // the centring did move the grid
  EXPECT_TRUE(align::is_uniform_grid(mean.curve.grid()));
  EXPECT_EQ(mean.curve.size(), 801);
  // F is measured on the curve returned: independent alignments give it again.
  EXPECT_NEAR(mean.frechet, frechet(mean.curve, set, o.alignment, shape::Statistic::Mean), 1e-12 * mean.frechet);
  EXPECT_LT(mean.frechet, mean.history.front().frechet);
}

TEST(ElasticMean, UpToTheFullBandSizeTheCentringMovesTheGridExactly) {
  // Below the full-band size the centring is exact: the mean's grid moves to phibar(s_k), and the
  // distances of the centred alignment equal the uncentred ones (every SRVT scales alike).
  const ProductGroup g{GroupKind::SO3, 2};
  const Eigen::VectorXd grid = curve::uniform_grid(101);
  const std::vector<DiscreteCurve> set{sampled(g, grid, -0.3, warp_plus), sampled(g, grid, 0.3),
                                       sampled(g, grid, 0.1, warp_minus)};
  const shape::ElasticMean mean = shape::elastic_mean(set);
  ASSERT_GE(mean.history.size(), 2u);
  ASSERT_TRUE(mean.history[1].accepted);
  EXPECT_FALSE(align::is_uniform_grid(mean.curve.grid()));
  EXPECT_EQ(mean.curve.size(), 101);
  EXPECT_NEAR(mean.frechet, frechet(mean.curve, set, shape::ElasticMeanOptions{}.alignment, shape::Statistic::Mean), 1e-12 * mean.frechet);
  EXPECT_LT(mean.frechet, mean.history.front().frechet);
}

TEST(ElasticMean, SingleCurveAndErrors) {
  const ProductGroup g{GroupKind::SO3, 2};
  const DiscreteCurve c = sampled(g, curve::uniform_grid(30), 0.0);
  const shape::ElasticMean one = shape::elastic_mean({c});
  EXPECT_LT(max_point_difference(one.curve, c), 1e-12);
  EXPECT_TRUE(one.converged);
  EXPECT_THROW(shape::elastic_mean({}), InvalidArgument);
  EXPECT_THROW(shape::elastic_mean({c, sampled(ProductGroup{GroupKind::SO3, 3}, curve::uniform_grid(30), 0.0)}),
               DimensionMismatch);
  shape::ElasticMeanOptions o;
  o.initial = 2;
  EXPECT_THROW(shape::elastic_mean({c, c}, o), InvalidArgument);
  o.initial.reset();
  o.relative_tolerance = NAN;
  EXPECT_THROW(shape::elastic_mean({c, c}, o), InvalidArgument);
  // Any sample counts are held at the set's common count (no length-ratio refusal) ...
  shape::ElasticMeanOptions shallow;
  shallow.alignment.dp.depth = 2;
  EXPECT_EQ(shape::elastic_mean({c, sampled(g, curve::uniform_grid(200), 0.0)}, shallow).curve.size(), 200);
  // ... and the DP's own errors reach the caller.
  shallow.alignment.dp.lambda = -1.0;
  EXPECT_THROW(shape::elastic_mean({c, sampled(g, curve::uniform_grid(200), 0.0)}, shallow), InvalidArgument);
}
