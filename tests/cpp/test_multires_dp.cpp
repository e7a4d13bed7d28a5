// The multi-resolution DP (align/multires_dp.hpp) against the exact DP, the banded recursion's
// exactness inside a band that holds the optimum, the resolution policy
// (align/resolution_policy.hpp), and the size limits checked before allocating.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <tuple>

#include "file_text.hpp"
#include "align/banded_dp.hpp"
#include "align/dp_alignment.hpp"
#include "align/multires_dp.hpp"
#include "align/resolution_policy.hpp"
#include "core/error.hpp"
#include "mocap/amc_parser.hpp"
#include "mocap/asf_parser.hpp"
#include "mocap/motion_curve.hpp"
#include "srvt/unit_length.hpp"
#include "study/motion_study.hpp"
#include "test_support.hpp"

using namespace lieshape;
using namespace lieshape::align;

namespace {

#ifdef LIESHAPE_UNDER_SANITIZER
constexpr int kSamples = 300;
#else
constexpr int kSamples = 700;
#endif

// The coarse-to-fine path at any size: no exact or full-band shortcut, and the pyramid of the
// defaults before 2026-12-23 (coarsest level 256, each level passing its path alone), on which
// these tests' figures were measured.
MultiresOptions coarse_to_fine() {
  MultiresOptions m;
  m.exact_below = m.full_below = 0;
  m.coarsest = 256;
  m.slack = 0.0;
  m.rough_below = 0.0;
  m.max_doublings = 0;
  return m;
}

// A random walk: c_k = c_{k-1} exp(step xi_k), xi_k standard normal, the SRVT white noise.
curve::DiscreteCurve random_walk(std::mt19937_64& rng, const lie::ProductGroup& g, int samples, double step) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<lie::ProductElement> pts{lie::ProductElement(g)};
  Eigen::VectorXd xi(g.dim());
  while (static_cast<int>(pts.size()) < samples) {
    for (Eigen::Index i = 0; i < xi.size(); ++i) xi[i] = step * n(rng);
    pts.push_back(pts.back() * lie::ProductElement::exp(g, xi));
  }
  return curve::DiscreteCurve::uniform(g, pts);
}

// A warped, perturbed copy of a smooth curve: c2(s) = c(gamma(s)) exp(noise).
curve::DiscreteCurve warped_copy(std::mt19937_64& rng, const curve::DiscreteCurve& c, int samples, double bend) {
  const VectorXd grid = curve::uniform_grid(samples);
  std::vector<lie::ProductElement> pts;
  std::normal_distribution<double> n(0.0, 0.002);
  for (Eigen::Index k = 0; k < grid.size(); ++k) {
    const double s = grid[k];
    const double g = std::clamp(s + bend * std::sin(M_PI * s) * std::sin(3.0 * M_PI * s) / (3.0 * M_PI), 0.0, 1.0);
    Eigen::VectorXd xi(c.group().dim());
    for (Eigen::Index i = 0; i < xi.size(); ++i) xi[i] = n(rng);
    pts.push_back(lie::ProductElement::exp(c.group(), xi) * curve::evaluate(c, g));
  }
  return curve::DiscreteCurve(c.group(), grid, std::move(pts));
}

curve::DiscreteCurve smooth_curve(std::mt19937_64& rng, const lie::ProductGroup& g, int samples) {
  return curve::resample(testutil::random_curve(rng, g, 40), curve::uniform_grid(samples));
}

double relative(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

using lieshape::testutil::slurp;

}  // namespace

TEST(MultiresDp, MatchesTheExactDpOnWarpedCurves) {
  std::mt19937_64 rng(10);
  const lie::ProductGroup g{lie::GroupKind::SO3, 4};
  int exact_matches = 0, corridor_matches = 0;
  for (auto energy : {DpEnergy::SquaredL2, DpEnergy::SumOfNorms}) {
    for (int trial = 0; trial < 3; ++trial) {
      const curve::DiscreteCurve c = smooth_curve(rng, g, kSamples);
      const curve::DiscreteCurve w = warped_copy(rng, c, kSamples - 37 * trial, 0.6 + 0.5 * trial);
      AlignmentOptions exact, multi, corridor;
      exact.dp.energy = multi.dp.energy = corridor.dp.energy = energy;
      exact.exact = true;
      multi.multires = coarse_to_fine();
      corridor.multires = coarse_to_fine();
      corridor.multires.slack = MultiresOptions{}.slack;
      const Alignment e = align_dp(c, w, exact), m = align_dp(c, w, multi);
      EXPECT_GT(last_multires_stats().levels, 1);
      // An upper bound of the exact optimum (the same DP, a restricted set of paths) ...
      EXPECT_GE(m.energy, e.energy * (1.0 - 1e-12));
      // ... equal to it when the exact optimum lies in the band (measured: 5 of these 6 pairs;
      // the sixth 1.8e-4 in energy, 1.9e-3 in distance).
      exact_matches += relative(m.energy, e.energy) < 1e-12;
      EXPECT_LT(relative(m.distance, e.distance), 1e-2) << "trial " << trial;
      // Passing each level's near-optimal corridor on (the default slack) never loses the
      // optimum the path alone finds here (measured: the same 5; the sixth's is not a near tie).
      const Alignment k = align_dp(c, w, corridor);
      EXPECT_GT(last_multires_stats().corridors, 0);
      EXPECT_GE(k.energy, e.energy * (1.0 - 1e-12));
      corridor_matches += relative(k.energy, e.energy) < 1e-12;
    }
  }
  EXPECT_GE(exact_matches, 4);
  EXPECT_GE(corridor_matches, exact_matches);
}

TEST(MultiresDp, RoughRandomCurvesStayClose) {
  // Independent rough random curves: the worst case for a coarse-to-fine search.
  std::mt19937_64 rng(11);
  const lie::ProductGroup g{lie::GroupKind::SO3, 3};
  for (int trial = 0; trial < 3; ++trial) {
    const curve::DiscreteCurve a = testutil::random_curve(rng, g, kSamples);
    const curve::DiscreteCurve b = testutil::random_curve(rng, g, kSamples);
    AlignmentOptions exact, multi;
    exact.exact = true;
    multi.multires = coarse_to_fine();
    const Alignment e = align_dp(a, b, exact), m = align_dp(a, b, multi);
    EXPECT_GT(last_multires_stats().levels, 1);
    EXPECT_GE(m.energy, e.energy * (1.0 - 1e-12));
    EXPECT_LT(relative(m.distance, e.distance), 1e-2) << "trial " << trial;
  }
}

// Rough curves lose half their SRVT energy to the pyramid's first halving (rough_below), and
// their coarse optimum misleads the fine search (random walks of 2,050 samples were 2e-3 to
// 3.5e-3 off in distance, piecewise-constant ones 2.4e-2): they are searched over the full band.
namespace {
// Two random walks of SO(3) just longer than full_below, and their exact alignment.
AlignmentOptions exact_dp() {
  AlignmentOptions o;
  o.exact = true;
  return o;
}
struct WalkPair {
  explicit WalkPair(std::uint64_t seed)
      : rng(seed), a(random_walk(rng, g, n, 0.1)), b(random_walk(rng, g, n - 40, 0.1)), exact(align_dp(a, b, exact_dp())) {}
  std::mt19937_64 rng;
  const lie::ProductGroup g{lie::GroupKind::SO3, 1};
  const int n = MultiresOptions{}.full_below + 60;
  curve::DiscreteCurve a, b;
  Alignment exact;
};
}  // namespace

TEST(MultiresDp, RoughPairsLongerThanFullBelowGetTheFullBand) {
  WalkPair w(12);
  const auto& [a, b, e, g, n] = std::tie(w.a, w.b, w.exact, w.g, w.n);
  AlignmentOptions multi, before;
  before.multires.rough_below = 0.0;
  before.multires.max_doublings = 0;
  const Alignment m = align_dp(a, b, multi);
  EXPECT_TRUE(last_multires_stats().rough_full_band);
  EXPECT_EQ(last_multires_stats().levels, 1);
  EXPECT_LT(relative(m.energy, e.energy), 1e-9);
  EXPECT_LT(relative(m.distance, e.distance), 1e-6);
  const Alignment o = align_dp(a, b, before);
  EXPECT_GT(last_multires_stats().levels, 1);
  EXPECT_GT(relative(o.energy, e.energy), 1e-4) << "this pair is no test of the rough case";
  // A smooth pair of that length still runs coarse to fine (a noisy copy at this sampling would
  // not: noise of 0.002 per sample is half its SRVT energy here).
  align_dp(smooth_curve(w.rng, g, n), smooth_curve(w.rng, g, n - 40), multi);
  EXPECT_FALSE(last_multires_stats().rough_full_band) << last_multires_stats().retained;
  EXPECT_GT(last_multires_stats().levels, 1);
}

// Where the full band does not fit the table limit, each level's band is doubled while that
// lowers its optimum (step 4b): the walks above, with a limit below their full band.
TEST(MultiresDp, TheBandIsDoubledWhileTheOptimumFalls) {
  WalkPair w(13);
  const auto& [a, b, e, n] = std::tie(w.a, w.b, w.exact, w.n);
  AlignmentOptions multi, once;
  multi.dp.max_table_bytes = once.dp.max_table_bytes = 6.0 * 1024 * 1024;  // the full band needs ~9 MB
  once.multires.max_doublings = 0;
  const Alignment o = align_dp(a, b, once);
  EXPECT_FALSE(last_multires_stats().rough_full_band);
  const Alignment m = align_dp(a, b, multi);
  EXPECT_FALSE(last_multires_stats().rough_full_band);
  EXPECT_GT(last_multires_stats().doublings, 0);
  EXPECT_GE(m.energy, e.energy * (1.0 - 1e-12));
  EXPECT_LE(m.energy, o.energy);
  std::printf("walks of %d samples within 6 MiB: energy %.3e above the exact optimum without doubling, %.3e with "
              "(%d re-solves)\n",
              n, relative(o.energy, e.energy), relative(m.energy, e.energy), last_multires_stats().doublings);
  EXPECT_LT(relative(m.energy, e.energy), 0.5 * relative(o.energy, e.energy));
}

TEST(MultiresDp, SmallPairsAreSolvedExactly) {
  // Up to exact_below segments, by default: the thesis's 130-frame windows among them, exactly;
  // up to full_below, one full-band search in single precision polished in double; above, coarse
  // to fine.
  std::mt19937_64 rng(12);
  const lie::ProductGroup g{lie::GroupKind::SO3, 3};
  const MultiresOptions defaults;
  ASSERT_LT(defaults.exact_below, defaults.full_below);
  int same_path = 0;
  for (const int n : {131, defaults.exact_below + 41, defaults.full_below + 1, defaults.full_below + 41}) {
    // Samples; the DP counts segments (n - 1). A warped copy: the optimum is well defined.
    const curve::DiscreteCurve a = smooth_curve(rng, g, n), b = warped_copy(rng, a, n - 20, 0.7);
    AlignmentOptions exact;
    exact.exact = true;
    const Alignment e = align_dp(a, b, exact), m = align_dp(a, b);
    const int segments = n - 1;
    if (segments <= defaults.exact_below) {
      EXPECT_EQ(last_multires_stats().levels, 1);
      EXPECT_EQ(m.distance, e.distance);
      EXPECT_EQ(m.path, e.path);
    } else if (segments <= defaults.full_below) {
      EXPECT_EQ(last_multires_stats().levels, 1) << n;
      EXPECT_GE(m.energy, e.energy * (1.0 - 1e-12));
      EXPECT_LT(relative(m.energy, e.energy), 1e-6) << n;  // the single-precision search's bound
      same_path += m.path == e.path;
    } else {
      // Above full_below: the warped copy's noise (0.002 per sample) is most of its SRVT's energy
      // at this sampling, so the pair is rough and searched over the full band (rough_below).
      EXPECT_LT(last_multires_stats().retained, defaults.rough_below);
      EXPECT_TRUE(last_multires_stats().rough_full_band);
      EXPECT_EQ(last_multires_stats().levels, 1) << n;
      EXPECT_GE(m.energy, e.energy * (1.0 - 1e-12));
      EXPECT_LT(relative(m.energy, e.energy), 1e-6) << n;  // the exact optimum lies in the band
    }
  }
  EXPECT_EQ(same_path, 2) << "both full-band pairs should find the exact DP's path";
}

TEST(BandedDp, ExactInsideABandHoldingTheOptimum) {
  std::mt19937_64 rng(13);
  const lie::ProductGroup g{lie::GroupKind::SO3, 2};
  const srvt::Srvt q1 = srvt::srvt(testutil::random_curve(rng, g, 200));
  const srvt::Srvt q2 = srvt::srvt(testutil::random_curve(rng, g, 170));
  for (bool quirks : {false, true}) {
    DpOptions o{6, DpEnergy::SumOfNorms, quirks ? 1e-3 : 0.0, false};
    const DpSolution full = solve_dp(q1, q2, o);
    const DpBand band = DpBand::around(full.path, 3, 199, 169);  // +-3 columns around the exact path
    const BandedSolution b = solve_banded(q1.q, q2.q, o, dp_steps(6), band, "test");
    EXPECT_EQ(b.energy, full.energy);
    EXPECT_EQ(b.path, full.path);
    EXPECT_LT(band.nodes(), 0.2 * 200 * 170);
  }
}

// The widening re-solves: each BandedResolver solve equals a fresh solve_banded on the same band,
// bit for bit, and recomputes only the rows from the first changed one.
TEST(BandedDp, ResolverEqualsAFreshSolveAndResumesAtTheFirstChangedRow) {
  std::mt19937_64 rng(17);
  const lie::ProductGroup g{lie::GroupKind::SO3, 2};
  const int n1 = 160, n2 = 120;
  const srvt::Srvt q1 = srvt::srvt(testutil::random_curve(rng, g, n1 + 1));
  const srvt::Srvt q2 = srvt::srvt(testutil::random_curve(rng, g, n2 + 1));
  // A band of +-r(i) columns around the diagonal j = i n2 / n1, made monotone.
  const auto band_of = [&](const std::vector<int>& r) {
    DpBand b;
    for (int i = 0; i <= n1; ++i) {
      const int c = i * n2 / n1;
      b.lo.push_back(std::clamp(c - r[static_cast<size_t>(i)], 0, n2));
      b.hi.push_back(std::clamp(c + r[static_cast<size_t>(i)], 0, n2));
    }
    b.lo[0] = 0;
    b.hi[static_cast<size_t>(n1)] = n2;
    for (int i = n1; i-- > 0;) b.lo[static_cast<size_t>(i)] = std::min(b.lo[static_cast<size_t>(i)], b.lo[static_cast<size_t>(i) + 1]);
    for (int i = 1; i <= n1; ++i) b.hi[static_cast<size_t>(i)] = std::max(b.hi[static_cast<size_t>(i)], b.hi[static_cast<size_t>(i) - 1]);
    return b;
  };
  const auto first_changed = [&](const DpBand& a, const DpBand& b) {
    int i = 0;
    while (i <= n1 && a.lo[static_cast<size_t>(i)] == b.lo[static_cast<size_t>(i)] && a.hi[static_cast<size_t>(i)] == b.hi[static_cast<size_t>(i)]) ++i;
    return std::min(i, n1);
  };
  for (const auto& [quirks, precision] : {std::pair{false, DpPrecision::Double}, std::pair{true, DpPrecision::Double},
                                          std::pair{false, DpPrecision::Single}, std::pair{true, DpPrecision::Single}}) {
    SCOPED_TRACE(std::string(quirks ? "thesis quirks, lambda" : "squared") +
                 (precision == DpPrecision::Single ? ", single" : ", double"));
    const DpOptions o = quirks ? DpOptions{5, DpEnergy::SumOfNorms, 1e-3, true} : DpOptions{5, DpEnergy::SquaredL2, 0.0, false};
    const std::vector<DpStep> steps = dp_steps(o.depth);
    BandedResolver resolver(q1.q, q2.q, o, steps, "test", precision);
    std::vector<int> r(static_cast<size_t>(n1) + 1, 1);
    DpBand previous;
    std::vector<std::pair<int, int>> widen = {{0, 0}, {120, 161}, {60, 90}, {5, 10}, {0, 161}};
    for (size_t round = 0; round < widen.size(); ++round) {
      for (int i = widen[round].first; i < widen[round].second; ++i) r[static_cast<size_t>(i)] *= 4;
      const DpBand band = band_of(r);
      const BandedSolution fresh = solve_banded(q1.q, q2.q, o, steps, band, "test", nullptr, precision);
      const BandedSolution resumed = resolver.solve(band);
      EXPECT_EQ(resumed.energy, fresh.energy) << "round " << round;
      EXPECT_EQ(resumed.path, fresh.path) << "round " << round;
      EXPECT_EQ(resolver.resumed_from(), round == 0 ? 0 : first_changed(previous, band)) << "round " << round;
      if (round + 1 == widen.size()) EXPECT_TRUE(std::isfinite(fresh.energy));
      previous = band;
    }
    // A limit that the kept rows exceed but rolling rows meet: full solves, same results.
    DpOptions tight = o;
    tight.max_table_bytes = dp_table_bytes(previous, n2, o.depth, q1.q.cols(), false, precision);
    ASSERT_GT(dp_table_bytes(previous, n2, o.depth, q1.q.cols(), true, precision), tight.max_table_bytes);
    BandedResolver small(q1.q, q2.q, tight, steps, "test", precision);
    small.solve(band_of(std::vector<int>(static_cast<size_t>(n1) + 1, 4)));
    const BandedSolution again = small.solve(previous);
    EXPECT_EQ(small.resumed_from(), 0);
    EXPECT_EQ(again.path, solve_banded(q1.q, q2.q, tight, steps, previous, "test", nullptr, precision).path);
  }
}

// The step kernels at every register width this CPU runs (AVX-512, AVX2, SSE2 on x86-64) give the
// same bits: each lane sums in the same order whatever the width. Both energies, both precisions,
// narrow rows (cells addressed in the kernel) and wide ones (the cell table), a partial last block,
// and the observer's path.
TEST(BandedDp, EveryKernelWidthGivesTheSameBits) {
  const std::vector<std::string> kernels = dp_kernels_supported();
  ASSERT_FALSE(kernels.empty());
  EXPECT_EQ(dp_kernel(), kernels.front());  // the widest by default
  std::mt19937_64 rng(23);
  const lie::ProductGroup g{lie::GroupKind::SO3, 3};
  const int n1 = 151, n2 = 203;  // 203 + 1 columns: wide rows and a partial block
  const srvt::Srvt q1 = srvt::srvt(testutil::random_curve(rng, g, n1 + 1));
  const srvt::Srvt q2 = srvt::srvt(testutil::random_curve(rng, g, n2 + 1));
  const std::vector<int> diagonal = [&] {
    std::vector<int> p;
    for (int i = 0; i <= n1; ++i) p.push_back(i * n2 / n1);
    return p;
  }();
  std::vector<std::array<int, 2>> path;
  for (int i = 0; i <= n1; ++i) path.push_back({i, diagonal[static_cast<size_t>(i)]});
  const DpBand bands[] = {DpBand::full(n1, n2), DpBand::around(path, 5, n1, n2)};
  std::vector<std::tuple<double, std::vector<std::array<int, 2>>, double>> first;
  for (const std::string& kernel : kernels) {
    SCOPED_TRACE("kernel " + kernel);
    set_dp_kernel(kernel);
    EXPECT_EQ(dp_kernel(), kernel);
    size_t at = 0;
    for (const DpBand& band : bands)
      for (bool quirks : {false, true})
        for (DpPrecision precision : {DpPrecision::Double, DpPrecision::Single})
          for (bool observed : {false, true}) {
            if (observed && precision == DpPrecision::Single) continue;  // the observer sees doubles only
            const DpOptions o = quirks ? DpOptions{6, DpEnergy::SumOfNorms, 1e-3, true} : DpOptions{6, DpEnergy::SquaredL2, 0.0, false};
            double sum = 0.0;  // of the observed energies
            const DpObserver observer = [&](int, int, int, int len, const double* e, const double*) {
              for (int t = 0; t < len; ++t) sum += e[t];
            };
            const BandedSolution s = solve_banded(q1.q, q2.q, o, dp_steps(o.depth), band, "test",
                                                  observed ? &observer : nullptr, precision);
            ASSERT_TRUE(std::isfinite(s.energy));
            if (kernel == kernels.front()) {
              first.emplace_back(s.energy, s.path, sum);
            } else {
              EXPECT_EQ(s.energy, std::get<0>(first[at])) << "case " << at;
              EXPECT_EQ(s.path, std::get<1>(first[at])) << "case " << at;
              EXPECT_EQ(sum, std::get<2>(first[at])) << "case " << at;
            }
            ++at;
          }
  }
  set_dp_kernel(kernels.front());
  EXPECT_THROW(set_dp_kernel("avx1024"), InvalidArgument);
  EXPECT_EQ(dp_kernel(), kernels.front());
}

// DpPrecision::Single against the double recursion on the full band: the energy within the bound
// stated in banded_dp.hpp, and the double optimum around the single path within rounding of the
// exact optimum. Half the table bytes per node.
TEST(BandedDp, SinglePrecisionFindsANearOptimalPath) {
  std::mt19937_64 rng(19);
  const lie::ProductGroup g{lie::GroupKind::SO3, 4};
  const int n1 = 300, n2 = 260;
  const srvt::Srvt q1 = srvt::srvt(testutil::random_curve(rng, g, n1 + 1));
  const srvt::Srvt q2 = srvt::srvt(testutil::random_curve(rng, g, n2 + 1));
  const DpBand full = DpBand::full(n1, n2);
  for (bool quirks : {false, true}) {
    SCOPED_TRACE(quirks ? "thesis quirks, lambda" : "squared");
    const DpOptions o = quirks ? DpOptions{6, DpEnergy::SumOfNorms, 1e-3, true} : DpOptions{6, DpEnergy::SquaredL2, 0.0, false};
    const std::vector<DpStep> steps = dp_steps(o.depth);
    const BandedSolution d = solve_banded(q1.q, q2.q, o, steps, full, "test");
    const BandedSolution f = solve_banded(q1.q, q2.q, o, steps, full, "test", nullptr, DpPrecision::Single);
    ASSERT_FALSE(f.path.empty());
    EXPECT_NE(f.energy, d.energy);  // float arithmetic did run
    // |E_single - E_double| <= about 1.2e-7 (path steps) E (banded_dp.hpp).
    EXPECT_LT(relative(f.energy, d.energy), 1.2e-7 * static_cast<double>(f.path.size()) + 1e-6);
    // The double recursion in a band of +-1 column around the single path.
    const DpBand around = DpBand::around(f.path, 1, n1, n2);
    const BandedSolution polished = solve_banded(q1.q, q2.q, o, steps, around, "test");
    EXPECT_GE(polished.energy, d.energy);
    EXPECT_LT(relative(polished.energy, d.energy), 1e-6);
    EXPECT_LT(dp_table_bytes(full, n2, o.depth, q1.q.cols(), true, DpPrecision::Single),
              0.75 * dp_table_bytes(full, n2, o.depth, q1.q.cols(), true));
  }
  // The observer sees double energies only.
  const DpObserver observer = [](int, int, int, int, const double*, const double*) {};
  EXPECT_THROW(solve_banded(q1.q, q2.q, DpOptions{}, dp_steps(10), full, "test", &observer, DpPrecision::Single),
               InvalidArgument);
}

// The multi-resolution DP searches in single precision and reports a double energy: the same
// result as searching in double wherever both find the same band's path, never below the exact DP.
TEST(MultiresDp, SinglePrecisionSearchReportsDoubleEnergies) {
  std::mt19937_64 rng(20);
  const lie::ProductGroup g{lie::GroupKind::SO3, 4};
  const curve::DiscreteCurve c = smooth_curve(rng, g, kSamples);
  const srvt::Srvt q1 = srvt::srvt(c), q2 = srvt::srvt(warped_copy(rng, c, kSamples - 50, 0.8));
  const DpOptions o;
  MultiresOptions single = coarse_to_fine(), twice = coarse_to_fine();
  twice.precision = DpPrecision::Double;
  const DpSolution exact = solve_dp(q1, q2, o);
  const DpSolution s = solve_dp_multires(q1, q2, o, single), d = solve_dp_multires(q1, q2, o, twice);
  EXPECT_GE(s.energy, exact.energy * (1.0 - 1e-12));
  EXPECT_LT(relative(s.energy, d.energy), 1e-9);
  MultiresOptions bad;
  bad.polish_radius = -1;
  EXPECT_THROW(solve_dp_multires(q1, q2, o, bad), InvalidArgument);
  for (double slack : {-1e-3, 1.5, std::nan("")}) {
    MultiresOptions off;
    off.slack = slack;
    EXPECT_THROW(solve_dp_multires(q1, q2, o, off), InvalidArgument) << slack;
  }
}

TEST(ResolutionPolicy, CommonSampleCount) {
  const ResolutionPolicy p;
  EXPECT_EQ(common_samples({131}, {131}, p), 131);
  EXPECT_EQ(common_samples({5}, {4000}, p), 4000);
  EXPECT_EQ(common_samples({50000}, {60000}, p), p.max_samples);
  // Durations make the count rate-independent: 1.0 s at 30 Hz (31 samples) ~ at 120 Hz (121).
  EXPECT_EQ(common_samples({31, 1.0}, {31, 1.0}, p), 121);
  EXPECT_EQ(common_samples({31, 1.0}, {121, 1.0}, p), 121);
  EXPECT_THROW(common_samples({100001}, {10}, p), ResourceLimit);
  // A recording of known duration may have more samples of its own: it counts its effective
  // samples (15 minutes at 120 Hz: 108,001 frames, 27,001 at 30 per second), capped.
  ResolutionPolicy at30 = p;
  at30.samples_per_second = 30.0;
  EXPECT_EQ(effective_samples({108001, 900.0}, at30), 27001);
  EXPECT_EQ(common_samples({108001, 900.0}, {10}, at30), at30.max_samples);
  EXPECT_EQ(common_samples({500000, 100.0}, {10}, at30), 3001);
  EXPECT_THROW(common_samples({kMaxRecordingSamples + 1, 10000.0}, {10}, at30), ResourceLimit);
  // Halves round up, also when a duration computed another way lands an ulp below: a 171-frame
  // window of a 5,000-frame recording at 120 Hz (43.5 samples at 30 per second) counts 44 both
  // as (frames - 1) / 120 and as its share of the recording's duration (43 before the tolerance).
  const double share = (4999.0 / 120.0) * 170.0 / 4999.0, own = 170.0 / 120.0;
  EXPECT_NE(share * 30.0, own * 30.0);  // the two ways differ in the last bit
  EXPECT_EQ(effective_samples({171, own}, at30), 44);
  EXPECT_EQ(effective_samples({171, share}, at30), 44);
  EXPECT_EQ(effective_samples({170, 169.0 / 120.0}, at30), 43);  // 43.25: no half
  EXPECT_THROW(common_samples({1}, {10}, p), InvalidArgument);
  EXPECT_THROW(common_samples({10, -1.0}, {10}, p), InvalidArgument);
  EXPECT_THROW(common_samples({10}, {10}, ResolutionPolicy{0.0, 100}), InvalidArgument);
  EXPECT_THROW(common_samples({10}, {10}, ResolutionPolicy{120.0, 1}), InvalidArgument);
}

// core/frame_rate.hpp: rates and frame intervals outside one a minute .. 100 kHz are refused
// rather than silently comparing a clip at 2 samples or at the cap.
TEST(ResolutionPolicy, AbsurdRatesAndDurationsAreRefused) {
  const auto message = [](const CurveExtent& a, const ResolutionPolicy& p) {
    try {
      common_samples(a, {10}, p);
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  const ResolutionPolicy p;
  EXPECT_EQ(common_samples({10}, {10}, ResolutionPolicy{1.0 / 60.0, 100}), 10);
  EXPECT_EQ(common_samples({11, 1.0}, {10}, ResolutionPolicy{1e5, 20000}), 20000);
  for (double rate : {1e-9, 0.01, 1e5 * 1.001, 1e9}) {
    const std::string m = message({10}, ResolutionPolicy{rate, 100});
    EXPECT_NE(m.find("samples_per_second must be from 1/60 (one sample a minute) to 100000"), std::string::npos) << m;
  }
  // A 20-frame BVH with `Frame Time: 1e300` (or 100 s) used to be compared at the 20,000 cap.
  EXPECT_EQ(common_samples({20, 19 * 60.0}, {10}, p), 20000);
  EXPECT_EQ(common_samples({1001, 1000 * 1e-5}, {10}, p), 10);
  for (double seconds : {1e300, 19 * 200.0, 1000 * 1e-9}) {
    CurveExtent a{seconds < 1.0 ? 1001 : 20, seconds, "clip.bvh"};
    const std::string m = message(a, p);
    EXPECT_NE(m.find("clip.bvh: a duration of "), std::string::npos) << m;
    EXPECT_NE(m.find("outside 1e-5 to 60 s a frame"), std::string::npos) << m;
  }
}

TEST(ResolutionPolicy, AnyLengthRatioAligns) {
  std::mt19937_64 rng(14);
  const lie::ProductGroup g{lie::GroupKind::SO3, 2};
  const curve::DiscreteCurve c = smooth_curve(rng, g, 3);
  const curve::DiscreteCurve fine = curve::resample(c, curve::uniform_grid(1201));  // ratio 600
  const Alignment a = align_dp(c, fine), b = align_dp(fine, c);
  EXPECT_LT(a.distance, 1e-9);  // the same curve, exactly refined
  EXPECT_LT(b.distance, 1e-9);
  EXPECT_EQ(a.grid.size(), 1201);
  // Two samples against many also aligns.
  const curve::DiscreteCurve two = curve::resample(c, curve::uniform_grid(2));
  EXPECT_NO_THROW(align_dp(two, fine));
}

TEST(ResolutionPolicy, FrameRateBarelyChangesDistances) {
  // One motion recorded at 120 Hz and at 30 Hz (every 4th frame), compared with another.
  std::mt19937_64 rng(15);
  const lie::ProductGroup g{lie::GroupKind::SO3, 3};
  const curve::DiscreteCurve c120 = smooth_curve(rng, g, 481);  // 4 s
  std::vector<lie::ProductElement> sub;
  for (int k = 0; k < 481; k += 4) sub.push_back(c120.point(k));
  const curve::DiscreteCurve c30 = curve::DiscreteCurve::uniform(g, sub);
  const curve::DiscreteCurve other = warped_copy(rng, c120, 361, 0.8);  // 3 s at 120 Hz
  AlignmentOptions o;
  const auto p120 = prepare_curve(c120, o.srvt, 4.0), p30 = prepare_curve(c30, o.srvt, 4.0);
  const auto po = prepare_curve(other, o.srvt, 3.0);
  const double d120 = align_prepared(p120, po, o).distance, d30 = align_prepared(p30, po, o).distance;
  EXPECT_LT(relative(d30, d120), 0.05) << d30 << " vs " << d120;
  // Without durations the 30 Hz clip would count as 121 samples: same M = 361 here, but a
  // duration-free comparison of two 30 Hz clips keeps their own counts.
  EXPECT_EQ(common_samples({121, 4.0}, {361, 3.0}, o.resolution), 481);
}

TEST(DpLimits, CheckedBeforeAllocating) {
  std::mt19937_64 rng(16);
  const lie::ProductGroup g{lie::GroupKind::SO3, 1};
  const srvt::Srvt q1 = srvt::srvt(testutil::random_curve(rng, g, 3001));
  const srvt::Srvt q2 = srvt::srvt(testutil::random_curve(rng, g, 2001));
  DpOptions o;
  o.max_table_bytes = 1e6;
  try {
    solve_dp(q1, q2, o);
    FAIL() << "expected ResourceLimit";
  } catch (const ResourceLimit& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("3001 and 2001 samples"), std::string::npos) << m;
    EXPECT_NE(m.find("limit of 976.6 KiB"), std::string::npos) << m;
    // What to do instead, in the user's words (CLI flags and npm options).
    EXPECT_NE(m.find("the exact DP (--exact, npm exact: true) needs far more"), std::string::npos) << m;
    EXPECT_NE(m.find("--max-table-mib"), std::string::npos) << m;
  }
  // The banded DP needs far less: the same pair fits. Its coarsest level is searched over the
  // full band, so the pyramid goes down to a level whose full band fits the limit (3000 x 2000
  // segments: 750 x 500, the third level), and no level's tables exceed it.
  EXPECT_NO_THROW(solve_dp_multires(q1, q2, o));
  EXPECT_EQ(last_multires_stats().levels, 3);
  EXPECT_LE(last_multires_stats().peak_table_bytes, o.max_table_bytes);
  // So does a pair within full_below whose full band alone would exceed the limit.
  const srvt::Srvt r1 = srvt::srvt(testutil::random_curve(rng, g, 1001));
  const srvt::Srvt r2 = srvt::srvt(testutil::random_curve(rng, g, 801));
  ASSERT_LE(1000, MultiresOptions{}.full_below);
  ASSERT_GT(dp_table_bytes(DpBand::full(1000, 800), 800, o.depth, 3, false, DpPrecision::Single), o.max_table_bytes);
  EXPECT_NO_THROW(solve_dp_multires(r1, r2, o));
  EXPECT_EQ(last_multires_stats().levels, 2);
  EXPECT_LE(last_multires_stats().peak_table_bytes, o.max_table_bytes);
  // A limit that no level fits ends in the same clear error, not in halving forever.
  DpOptions tiny = o;
  tiny.max_table_bytes = 1;
  EXPECT_THROW(solve_dp_multires(r1, r2, tiny), ResourceLimit);
  // An oversized curve is refused by name before its SRVT is computed.
  std::vector<lie::ProductElement> pts(100001, lie::ProductElement(g));
  const curve::DiscreteCurve huge = curve::DiscreteCurve::uniform(g, pts);
  try {
    align_dp(huge, testutil::random_curve(rng, g, 10));
    FAIL() << "expected ResourceLimit";
  } catch (const ResourceLimit& e) {
    EXPECT_NE(std::string(e.what()).find("100001 samples; at most 100000"), std::string::npos) << e.what();
  }
  // The same curve with a known duration is a recording: compared at its effective count (here
  // 100,001 samples over 1,000 s at 5 per second: 5,001), as if resampled to it first.
  AlignmentOptions at5;
  at5.resolution.samples_per_second = 5.0;
  const curve::DiscreteCurve long_curve = smooth_curve(rng, g, 100001), short_curve = smooth_curve(rng, g, 300);
  const Alignment direct = align_prepared(prepare_curve(long_curve, at5.srvt, 1000.0),
                                          prepare_curve(short_curve, at5.srvt, 10.0), at5);
  const Alignment resampled = align_prepared(prepare_curve(curve::at_sample_count(long_curve, 5001), at5.srvt, 1000.0),
                                             prepare_curve(short_curve, at5.srvt, 10.0), at5);
  EXPECT_EQ(direct.path.size(), resampled.path.size());
  EXPECT_LT(relative(direct.distance, resampled.distance), 1e-9) << direct.distance << " vs " << resampled.distance;
}

// A near tie: 14_23 against subject 14's clips joined end to end (the last of them 14_23 itself),
// at the default preset's 30 samples per second: 331 against 2,295 samples, so one halving. The
// coarsest level's optimum is a different basin than the exact one, whose objective is within
// 6e-4 (docs/benchmarks.md, "Recordings over 68 s"); the corridor of near-optimal nodes lets the
// finer level decide. Without it (slack 0) the distance was 2.3e-2 off.
TEST(MultiresDp, ANearTieInALongRecordingIsDecidedAtTheFinerLevel) {
  LIESHAPE_SHARED_FILE(asf_path, "data/cmu/subjects/14/14.asf");
  const auto skeleton = mocap::parse_asf(slurp(asf_path), asf_path);
  const study::StudyOptions o = study::preset("default", study::Method::Dp);
  // The clips' frames one after another, renumbered (as bench/joined_recordings.sh joins them).
  std::string joined, last;
  int frame = 0;
  for (const char* name : {"14_02.amc", "14_21.amc", "14_22.amc", "14_23.amc"}) {
    last = std::string(LIESHAPE_SHARED_DIR) + "/data/cmu/subjects/14/" + name;
    std::istringstream in(slurp(last));
    for (std::string line; std::getline(in, line);) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (!line.empty() && (line[0] == '#' || line[0] == ':')) {
        if (frame == 0) joined += line + "\n";
      } else if (!line.empty() && line.find_first_not_of("0123456789") == std::string::npos) {
        joined += std::to_string(++frame) + "\n";
      } else {
        joined += line + "\n";
      }
    }
  }
  const auto prepared = [&](const std::string& text, const std::string& path) {
    const auto motion = mocap::parse_amc(text, path, skeleton);
    curve::DiscreteCurve c = mocap::joint_rotation_curve(skeleton, motion, mocap::all_frames(motion), {o.joints});
    if (o.unit_length) c = srvt::unit_length_curve(c, o.dp.srvt);
    return prepare_curve(c, o.dp.srvt, (c.size() - 1) / 120.0);  // CMU's 120 frames per second
  };
  const PreparedCurve query = prepared(slurp(last), last), recording = prepared(joined, "14_all.amc");
  ASSERT_EQ(frame, 9178);
  AlignmentOptions exact = o.dp, multi = o.dp, path_only = o.dp, doubled = o.dp;
  exact.exact = true;
  path_only.multires.slack = doubled.multires.slack = 0.0;
  path_only.multires.max_doublings = 0;
  const Alignment e = align_prepared(query, recording, exact);
  const Alignment m = align_prepared(query, recording, multi);
  EXPECT_EQ(last_multires_stats().levels, 2);  // 331 x 2,295 samples: one halving
  EXPECT_EQ(last_multires_stats().corridors, 1);
  const Alignment p = align_prepared(query, recording, path_only);
  EXPECT_LT(relative(m.distance, e.distance), 1e-3) << m.distance << " vs " << e.distance;
  EXPECT_GE(m.energy, e.energy * (1.0 - 1e-12));
  EXPECT_LT(m.energy, e.energy * (1.0 + 1e-6));
  // The path alone misses the exact basin here (so this pair tests the corridor) ...
  EXPECT_GT(relative(p.distance, e.distance), 1e-2) << p.distance << " vs " << e.distance;
  // ... and so does its band, until it is doubled while the optimum falls (step 4b).
  const Alignment d = align_prepared(query, recording, doubled);
  EXPECT_GT(last_multires_stats().doublings, 0);
  EXPECT_LT(relative(d.distance, e.distance), 1e-3) << d.distance << " vs " << e.distance;
}

TEST(MultiresDp, WholeCmuClipsMatchTheExactDp) {
  // Two whole jumps of subject 16 with the default preset's curves, multires vs exact.
  LIESHAPE_SHARED_FILE(asf_path, "data/cmu/subjects/16/16.asf");
  const auto skeleton = mocap::parse_asf(slurp(asf_path), asf_path);
  const study::StudyOptions o = study::preset("default", study::Method::Dp);
  std::vector<curve::DiscreteCurve> curves;
  for (const char* name : {"16_05.amc", "16_06.amc"}) {
    const std::string path = std::string(LIESHAPE_SHARED_DIR) + "/data/cmu/subjects/16/" + name;
    const auto motion = mocap::parse_amc(slurp(path), path, skeleton);
    mocap::FrameRange range = mocap::all_frames(motion);
#ifdef LIESHAPE_UNDER_SANITIZER
    range.end = std::min(range.end, 300);
#endif
    curves.push_back(mocap::joint_rotation_curve(skeleton, motion, range, {o.joints}));
  }
  AlignmentOptions exact = o.dp, multi = o.dp;
  exact.exact = true;
  multi.multires = coarse_to_fine();
  const Alignment e = align_dp(curves[0], curves[1], exact), m = align_dp(curves[0], curves[1], multi);
  EXPECT_GT(last_multires_stats().levels, 1);
  // Measured on whole CMU clips: median 0, maximum 5.7e-3 over 24 pairs (this pair cut to 300
  // frames); not a guaranteed bound (docs/benchmarks.md has a 2.8e-2 counterexample).
  EXPECT_LT(relative(m.distance, e.distance), 1e-2) << m.distance << " vs " << e.distance;
  EXPECT_GE(m.energy, e.energy * (1.0 - 1e-12));
}
