// The fast DP (align/elastic_dp.cpp) against slow oracles (dp_oracles.hpp), for both energies,
// both SRVT normalisations, uniform and non-uniform grids, different sample counts, and the
// thesis's quirks; plus alignment of a curve with a known reparameterisation of itself.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <random>

#include "align/banded_dp.hpp"
#include "align/dp_alignment.hpp"
#include "align/dp_neighbourhood.hpp"
#include "align/dp_trace.hpp"
#include "align/elastic_dp.hpp"
#include "core/error.hpp"
#include "dp_oracles.hpp"
#include "srvt/l2_distance.hpp"
#include "test_support.hpp"

using namespace lieshape;
using namespace lieshape::align;
using curve::DiscreteCurve;
using lie::GroupKind;
using lie::ProductGroup;
using lie::ProductElement;
using srvt::SrvtNormalization;

namespace {

void expect_same(const DpSolution& fast, const testutil::OracleSolution& slow, const std::string& what) {
  EXPECT_NEAR(fast.energy, slow.energy, 1e-11 * std::max(1.0, std::abs(slow.energy))) << what;
  ASSERT_EQ(fast.path.size(), slow.path.size()) << what;
  for (size_t p = 0; p < fast.path.size(); ++p) EXPECT_EQ(fast.path[p], slow.path[p]) << what << " node " << p;
}

struct Case {
  int n1, n2;
  bool uniform1, uniform2;
};

}  // namespace

TEST(DpNeighbourhood, CoprimeStepsInThesisOrder) {
  EXPECT_EQ(dp_step_count(1), 1);
  EXPECT_EQ(dp_step_count(2), 3);
  EXPECT_EQ(dp_step_count(10), 63);  // fdasrsf's 63-neighbour set
  const auto steps = dp_steps(3);
  ASSERT_EQ(steps.size(), 7u);
  EXPECT_EQ(steps.front().di, 3);
  EXPECT_EQ(steps.front().dj, 2);
  EXPECT_EQ(steps.back().di, 1);
  EXPECT_EQ(steps.back().dj, 1);
  for (const auto& st : dp_steps(10)) {
    EXPECT_EQ(st.cells.size(), static_cast<size_t>(st.di + st.dj - 1));
    double total = 0.0;
    for (const auto& c : st.cells) total += c.length;
    EXPECT_NEAR(total, st.di, 1e-12);
  }
  EXPECT_THROW(dp_steps(0), InvalidArgument);
}

TEST(DpNeighbourhood, StepBytesCountTheCrossedCellsAndAreCheckedBeforeTheStepsAreBuilt) {
  for (int depth : {1, 3, 10, 17}) {
    double cells = 0.0;
    const auto steps = dp_steps(depth);
    for (const auto& st : steps) cells += static_cast<double>(st.cells.size());
    EXPECT_DOUBLE_EQ(dp_step_bytes(depth), 72.0 * cells + 128.0 * static_cast<double>(steps.size())) << depth;
  }
  // ~0.6 depth^3 cells: a depth the limit cannot hold is refused by name before anything is built
  // (depth 1000 would need 41 GiB).
  try {
    checked_steps_of_depth(1000, 512.0 * 1024 * 1024);
    ADD_FAILURE() << "no error";
  } catch (const ResourceLimit& e) {
    EXPECT_NE(std::string(e.what()).find("DP depth 1000 needs " + format_bytes(dp_step_bytes(1000)) +
                                         " for its steps alone, above the limit of 512.0 MiB"),
              std::string::npos)
        << e.what();
    EXPECT_GT(dp_step_bytes(1000), 40.0 * 1024 * 1024 * 1024);  // 0.6 depth^3 cells of 72 bytes
  }
  std::mt19937_64 rng(5);
  const srvt::Srvt q = srvt::srvt(testutil::random_curve(rng, ProductGroup{GroupKind::SO3, 1}, 12));
  DpOptions o{400};
  EXPECT_THROW(solve_dp(q, q, o), ResourceLimit);
  o.max_table_bytes = 1e12;  // allowed when the caller raises the limit (checked on a tiny depth only)
  EXPECT_EQ(checked_steps_of_depth(20, o.max_table_bytes).size(), static_cast<size_t>(dp_step_count(20)));
  // A lowered table limit bounds the n1 x n2 tables, not the default's depths (depth 10: 49 KiB).
  EXPECT_GT(dp_step_bytes(10), 10e3);
  EXPECT_EQ(checked_steps_of_depth(10, 10e3).size(), static_cast<size_t>(dp_step_count(10)));
  EXPECT_THROW(checked_steps_of_depth(250, 10e3), ResourceLimit);  // 0.64 GiB > the 512 MiB floor
}

TEST(ElasticDp, MatchesBruteForce) {
  std::mt19937_64 rng(51);
  const std::vector<Case> cases = {{10, 10, true, true}, {9, 13, true, true}, {12, 8, false, true},
                                   {11, 11, false, false}};
  for (GroupKind kind : {GroupKind::SO3, GroupKind::SE3}) {
    const ProductGroup g{kind, 2};
    for (const Case& cs : cases) {
      const Eigen::VectorXd g1 = cs.uniform1 ? curve::uniform_grid(cs.n1 + 1) : testutil::random_grid(rng, cs.n1 + 1);
      const Eigen::VectorXd g2 = cs.uniform2 ? curve::uniform_grid(cs.n2 + 1) : testutil::random_grid(rng, cs.n2 + 1);
      const DiscreteCurve c1 = testutil::random_curve(rng, g, cs.n1 + 1, &g1);
      const DiscreteCurve c2 = testutil::random_curve(rng, g, cs.n2 + 1, &g2);
      for (auto norm : {SrvtNormalization::Product, SrvtNormalization::PerFactor})
        for (auto energy : {DpEnergy::SquaredL2, DpEnergy::SumOfNorms})
          for (int depth : {1, 3, 5})
            for (double lambda : {0.0, 0.05}) {
              if (depth == 1 && cs.n1 != cs.n2) continue;
              const srvt::SrvtOptions so{norm, lie::AlgebraMetric{kind == GroupKind::SE3 ? 2.0 : 1.0}, 0.0};
              const srvt::Srvt q1 = srvt::srvt(c1, so), q2 = srvt::srvt(c2, so);
              const DpOptions opt{depth, energy, lambda, false};
              const std::string what = g.name() + " n=" + std::to_string(cs.n1) + "," + std::to_string(cs.n2) +
                                       " depth " + std::to_string(depth) + " lambda " + std::to_string(lambda) +
                                       (energy == DpEnergy::SumOfNorms ? " sum-of-norms" : " squared") +
                                       (norm == SrvtNormalization::PerFactor ? " per-factor" : " product");
              expect_same(solve_dp(q1, q2, opt), testutil::brute_force_dp(q1, q2, opt), what);
            }
    }
  }
}

// The teaching trace: every node's candidates are N(i, j) of (3.30), their edges the local
// energies (3.26) integrated independently, their totals A(k, l) + E, A(i, j) the minimum
// (3.29), and A(N1, N2) and the path those of solve_dp, bit for bit.
TEST(DpTrace, RecordsTheRecursionItself) {
  std::mt19937_64 rng(53);
  const ProductGroup g{GroupKind::SO3, 2};
  const DiscreteCurve c1 = testutil::random_curve(rng, g, 10), c2 = testutil::random_curve(rng, g, 13);
  const srvt::Srvt q1 = srvt::srvt(c1), q2 = srvt::srvt(c2);
  for (auto energy : {DpEnergy::SquaredL2, DpEnergy::SumOfNorms})
    for (int depth : {2, 3, 5})
      for (double lambda : {0.0, 0.05}) {
        const DpOptions opt{depth, energy, lambda, false};
        SCOPED_TRACE("depth " + std::to_string(depth) + " lambda " + std::to_string(lambda));
        const DpTrace t = trace_dp(q1, q2, opt);
        const DpSolution sol = solve_dp(q1, q2, opt);
        ASSERT_EQ(t.n1, 9);
        ASSERT_EQ(t.n2, 12);
        EXPECT_EQ(t.energy, sol.energy);
        EXPECT_EQ(t.at(9, 12).value, sol.energy);
        EXPECT_EQ(t.path, sol.path);
        for (int i = 0; i <= 9; ++i)
          for (int j = 0; j <= 12; ++j) {
            const DpTraceNode& node = t.at(i, j);
            std::set<std::array<int, 2>> expected, got;
            for (int k = std::max(0, i - depth); k < i; ++k)
              for (int l = std::max(0, j - depth); l < j; ++l)
                if (std::gcd(i - k, j - l) == 1) expected.insert({k, l});
            double best = std::numeric_limits<double>::infinity();
            for (const DpCandidate& c : node.candidates) {
              got.insert({c.k, c.l});
              EXPECT_NEAR(c.edge, testutil::brute_force_edge(q1, q2, opt, c.k, c.l, i, j), 1e-12 * std::max(1.0, c.edge));
              EXPECT_EQ(c.total, t.at(c.k, c.l).value + c.edge);
              best = std::min(best, c.total);
            }
            EXPECT_EQ(got, expected) << "node " << i << "," << j;
            EXPECT_EQ(node.candidates.size(), expected.size());
            if (i > 0 && j > 0) {
              EXPECT_EQ(node.value, best);
              ASSERT_GE(node.chosen, 0);
              EXPECT_EQ(node.candidates[static_cast<size_t>(node.chosen)].total, best);
            }
          }
        EXPECT_EQ(t.at(0, 0).value, 0.0);
        EXPECT_TRUE(std::isinf(t.at(0, 5).value));  // row 0 beyond (0, 0): every step has di >= 1
        // Backtracking through `chosen` reads the path back.
        std::vector<std::array<int, 2>> back{{9, 12}};
        while (back.back() != std::array<int, 2>{0, 0}) {
          const DpTraceNode& n = t.at(back.back()[0], back.back()[1]);
          const DpCandidate& c = n.candidates[static_cast<size_t>(n.chosen)];
          back.push_back({c.k, c.l});
        }
        std::reverse(back.begin(), back.end());
        EXPECT_EQ(back, sol.path);
      }
  // Too large for a trace: named limit.
  const srvt::Srvt big = srvt::srvt(testutil::random_curve(rng, g, 66));
  try {
    trace_dp(big, big, DpOptions{});
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("at most 64 segments per curve, got 65 and 65"), std::string::npos) << e.what();
  }
}

TEST(ElasticDp, ThesisQuirksMatchLiteralPortOfThesisCode) {
  std::mt19937_64 rng(52);
  const ProductGroup g{GroupKind::SO3, 3};
  const srvt::SrvtOptions so{SrvtNormalization::PerFactor, lie::AlgebraMetric::euclidean(), 1e-6, lie::AlgebraMetric::frobenius()};
  for (int n : {8, 14}) {
    const DiscreteCurve c1 = testutil::random_curve(rng, g, n + 1), c2 = testutil::random_curve(rng, g, n + 1);
    const srvt::Srvt q1 = srvt::srvt(c1, so), q2 = srvt::srvt(c2, so);
    for (int depth : {1, 2, 4, 6})
      for (double lambda : {1e-9, 1e-3}) {
        const DpOptions opt{depth, DpEnergy::SumOfNorms, lambda, true};
        expect_same(solve_dp(q1, q2, opt), testutil::thesis_literal_dp(q1.q, q2.q, q1.grid, depth, lambda),
                    "n " + std::to_string(n) + " depth " + std::to_string(depth));
      }
  }
}

TEST(ElasticDp, RejectsBadInput) {
  std::mt19937_64 rng(53);
  const ProductGroup g{GroupKind::SO3, 2};
  const srvt::Srvt q1 = srvt::srvt(testutil::random_curve(rng, g, 10));
  const srvt::Srvt q2 = srvt::srvt(testutil::random_curve(rng, g, 40));
  EXPECT_THROW(solve_dp(q1, q1, DpOptions{0}), InvalidArgument);
  EXPECT_THROW(solve_dp(q1, q1, DpOptions{-3}), InvalidArgument);
  EXPECT_THROW(solve_dp(q1, q1, DpOptions{100000}), InvalidArgument);
  EXPECT_THROW(solve_dp(q1, q1, DpOptions{4, DpEnergy::SquaredL2, std::nan("")}), InvalidArgument);
  EXPECT_THROW(solve_dp(q1, q2, DpOptions{2}), InvalidArgument);  // 39 > 2 * 9 segments
  const srvt::Srvt q3 = srvt::srvt(testutil::random_curve(rng, ProductGroup{GroupKind::SO3, 3}, 10));
  EXPECT_THROW(solve_dp(q1, q3, DpOptions{4}), DimensionMismatch);
  srvt::Srvt bad = q1;
  bad.q(2, 1) = std::nan("");
  EXPECT_THROW(solve_dp(q1, bad, DpOptions{4}), InvalidArgument);
  // The thesis's quirks merge grids that differ in their last bits: a limit reached there says so.
  srvt::Srvt shifted = q1;
  shifted.grid[3] = std::nextafter(shifted.grid[3], 1.0);
  DpOptions quirks{4};
  quirks.thesis_quirks = true;
  quirks.max_table_bytes = 1000;
  try {
    solve_dp(q1, shifted, quirks);
    ADD_FAILURE() << "no error";
  } catch (const ResourceLimit& e) {
    EXPECT_NE(std::string(e.what()).find("on the union of their grids (the thesis's quirks merge grids that differ, even "
                                         "in their last bits: 20 samples)"),
              std::string::npos) << e.what();
  }
}

// A closed-form curve in G^n and the same curve traced with a known warp.
namespace {
ProductElement closed_form(const ProductGroup& g, double t) {
  ProductElement p(g);
  for (int i = 0; i < g.factors; ++i) {
    lie::Vector6 a, b;
    a << 1.0 + i, -0.5 * i, 2.0, 0.5, -1.0, 0.3 * i;
    b << 0.3, 0.8 - 0.2 * i, -0.4 * i, 1.0, 0.2, -0.7;
    const lie::SE3 x = lie::se3_exp(t * a) * lie::se3_exp(std::sin(2 * M_PI * t) * b);
    p.rotation(i) = x.R;
    if (g.kind == GroupKind::SE3) p.translation(i) = x.t;
  }
  return p;
}
double known_warp(double t) { return t + 0.9 * std::sin(2 * M_PI * t) / (2 * M_PI); }
}  // namespace

TEST(DpAlignment, RecoversKnownReparameterization) {
  for (GroupKind kind : {GroupKind::SO3, GroupKind::SE3}) {
    const ProductGroup g{kind, 3};
    const Eigen::VectorXd grid = curve::uniform_grid(101);
    std::vector<ProductElement> plain, warped;
    for (Eigen::Index k = 0; k < grid.size(); ++k) {
      plain.push_back(closed_form(g, grid[k]));
      warped.push_back(closed_form(g, known_warp(grid[k])));
    }
    const DiscreteCurve c(g, grid, plain), cw(g, grid, warped);  // cw = c o warp
    for (auto energy : {DpEnergy::SquaredL2, DpEnergy::SumOfNorms}) {
      AlignmentOptions opt;
      opt.dp = {10, energy, 0.0, false};
      const Alignment a = align_dp(cw, c, opt);  // phi_hat(s) ~ warp(s): c o phi_hat ~ cw
      double max_err = 0.0, mean_err = 0.0;
      for (Eigen::Index k = 0; k < grid.size(); ++k) {
        const double e = std::abs(a.phi[k] - known_warp(grid[k]));
        max_err = std::max(max_err, e);
        mean_err += e / grid.size();
      }
      // Measured (100 segments, depth 10): mean ~0.0015, max ~0.005 for both groups and energies.
      EXPECT_LT(mean_err, 0.004) << g.name();
      EXPECT_LT(max_err, 0.012) << g.name();
      EXPECT_LT(a.distance, 0.1 * a.unaligned_distance) << g.name();  // d_S* << d_P*
      EXPECT_GT(a.unaligned_distance, 1.0);
      EXPECT_NEAR(a.unaligned_distance, srvt::d_P_star(cw, c, opt.srvt), 1e-12);
      // phi is a valid warp.
      EXPECT_EQ(a.phi[0], 0.0);
      EXPECT_EQ(a.phi[grid.size() - 1], 1.0);
      for (Eigen::Index k = 1; k < grid.size(); ++k) EXPECT_GE(a.phi[k], a.phi[k - 1]);
    }
  }
}

TEST(DpAlignment, IdentityAndDifferentSampleCounts) {
  std::mt19937_64 rng(54);
  const ProductGroup g{GroupKind::SO3, 4};
  const DiscreteCurve c = testutil::random_curve(rng, g, 40);
  const Alignment self = align_dp(c, c);
  EXPECT_NEAR(self.distance, 0.0, 1e-12);
  for (Eigen::Index k = 0; k < c.size(); ++k) EXPECT_NEAR(self.phi[k], c.grid()[k], 1e-15);
  // The same curve with twice the samples (exact geodesic refinement) aligns to ~0.
  const DiscreteCurve fine = curve::resample(c, curve::uniform_grid(79));
  const Alignment a = align_dp(c, fine);
  EXPECT_LT(a.distance, 1e-10);
  EXPECT_EQ(a.aligned.size(), fine.size());  // the resolution policy's common count: the finer
  EXPECT_EQ(a.grid.size(), fine.size());
  const Alignment b = align_dp(fine, c);
  EXPECT_LT(b.distance, 1e-10);
}

// Translations so large that |eta|^2 overflows would give q = eta / sqrt(inf) = 0, and so a
// distance of 0 between different curves: refused, naming the curve and the step (3.8).
TEST(DpAlignment, OverflowingVelocitiesAreRefusedNotZero) {
  std::mt19937_64 rng(57);
  const ProductGroup g{GroupKind::SE3, 1};
  const DiscreteCurve c = testutil::random_curve(rng, g, 20);
  for (const double scale : {1e150, 1e160, 1e300}) {
    std::vector<ProductElement> big;
    for (int k = 0; k < c.size(); ++k) {
      ProductElement p = c.point(k);
      p.translation(0) *= scale;
      big.push_back(p);
    }
    const DiscreteCurve b = DiscreteCurve::uniform(g, big);
    if (scale < 1e154) {  // still finite: a positive distance, not 0
      EXPECT_GT(align_dp(c, b).distance, 1.0);
      continue;
    }
    for (const bool first : {true, false}) {
      try {
        first ? align_dp(b, c) : align_dp(c, b);
        ADD_FAILURE() << "no error at scale " << scale;
      } catch (const InvalidArgument& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.rfind(first ? "the first curve: " : "the second curve: ", 0), 0u) << what;
        EXPECT_NE(what.find("the velocity between samples 0 and 1 has a norm beyond the range of a double"),
                  std::string::npos) << what;
      }
    }
  }
}

TEST(DpAlignment, DepthOneIsTheIdentityWarp) {
  std::mt19937_64 rng(55);
  const ProductGroup g{GroupKind::SE3, 2};
  const DiscreteCurve c1 = testutil::random_curve(rng, g, 30), c2 = testutil::random_curve(rng, g, 30);
  AlignmentOptions opt;
  opt.dp.depth = 1;
  const Alignment a = align_dp(c1, c2, opt);
  EXPECT_NEAR(a.distance, srvt::d_P_star(c1, c2), 1e-12);
  EXPECT_NEAR(std::sqrt(a.energy), a.distance, 1e-12);  // squared energy, identity warp
}

// ReportedDistance::Objective: the square root of the DP objective, with the warp, grid and
// energy of the d_S* alignment; it does not jump when the input changes in its last bits (d_S*
// may: another warp of nearly the same objective wins); refused for an energy it is no distance of.
TEST(DpAlignment, ObjectiveDistanceIsTheRootOfTheDpObjective) {
  std::mt19937_64 rng(56);
  const ProductGroup g{GroupKind::SO3, 3};
  AlignmentOptions warped, objective;
  objective.distance = ReportedDistance::Objective;
  double worst_jump = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const DiscreteCurve c1 = testutil::random_curve(rng, g, 35), c2 = testutil::random_curve(rng, g, 29);
    const Alignment w = align_dp(c1, c2, warped), o = align_dp(c1, c2, objective);
    EXPECT_EQ(o.distance, std::sqrt(w.energy)) << trial;
    EXPECT_EQ(o.energy, w.energy);
    EXPECT_TRUE(o.phi.isApprox(w.phi, 0.0));
    EXPECT_GT(o.distance, 0.0);
    // c2 changed in its last bits: the objective moves by about as much (it is a minimum of
    // continuous functions of the curves).
    std::vector<lie::ProductElement> pts = c2.points();
    for (auto& p : pts) p.rotation(1) = p.rotation(1) * Eigen::AngleAxisd(1e-13, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const DiscreteCurve nudged(g, c2.grid(), std::move(pts));
    worst_jump = std::max(worst_jump, std::abs(align_dp(c1, nudged, objective).distance - o.distance));
  }
  EXPECT_LT(worst_jump, 1e-9);
  AlignmentOptions bad = objective;
  bad.dp.energy = DpEnergy::SumOfNorms;
  const DiscreteCurve c = testutil::random_curve(rng, g, 20);
  EXPECT_THROW(align_dp(c, c, bad), InvalidArgument);
  bad = objective;
  bad.dp.lambda = 1e-3;
  EXPECT_THROW(align_dp(c, c, bad), InvalidArgument);
  // Its floor: the objective is a difference of squared norms (3.26), so a curve is about
  // sqrt(eps) |q| from itself (7e-8 here), where d_S* gives 0.
  EXPECT_LT(align_dp(c, c, objective).distance, 1e-6);
  EXPECT_LT(align_dp(c, c, warped).distance, 1e-12);
}

// The elastic mean's moved grid (s_k = phibar(k / N), shape/elastic_mean.hpp) and a rough one
// against a uniform grid: the banded recursion with q1's cell crossings found per row
// (banded_dp.hpp) gives the brute-force DP's energy and path at the thesis's depth, in rows
// narrow enough to address their cells directly and in wider ones, which use a table of them.
TEST(ElasticDp, NonUniformFirstGridRunsTheBandedRecursionAsTheBruteForceDp) {
  std::mt19937_64 rng(57);
  const ProductGroup g{GroupKind::SO3, 3};
  for (const auto& [n1, n2] : {std::pair{40, 31}, std::pair{96, 131}}) {
    Eigen::VectorXd moved(n1 + 1);
    for (int k = 0; k <= n1; ++k) {
      const double t = static_cast<double>(k) / n1;
      moved[k] = t + 0.12 * std::sin(2.0 * M_PI * t) / (2.0 * M_PI) + 0.05 * t * (1.0 - t);
    }
    moved[n1] = 1.0;
    for (const Eigen::VectorXd& grid : {moved, testutil::random_grid(rng, n1 + 1)}) {
      ASSERT_FALSE(is_uniform_grid(grid));
      const DiscreteCurve c1 = testutil::random_curve(rng, g, n1 + 1, &grid);
      const DiscreteCurve c2 = testutil::random_curve(rng, g, n2 + 1);
      for (auto norm : {SrvtNormalization::Product, SrvtNormalization::PerFactor})
        for (auto energy : {DpEnergy::SquaredL2, DpEnergy::SumOfNorms}) {
          const srvt::SrvtOptions so{norm, lie::AlgebraMetric{1.0}, 0.0};
          const srvt::Srvt q1 = srvt::srvt(c1, so), q2 = srvt::srvt(c2, so);
          const DpOptions opt{10, energy, 0.0, false};
          const DpSolution fast = solve_dp(q1, q2, opt);
          EXPECT_EQ(fast.grid1, grid);
          expect_same(fast, testutil::brute_force_dp(q1, q2, opt),
                      std::to_string(n1) + " x " + std::to_string(n2) +
                          (energy == DpEnergy::SumOfNorms ? " sum-of-norms" : " squared") +
                          (norm == SrvtNormalization::PerFactor ? " per-factor" : " product"));
        }
    }
  }
}
