// The near-optimal corridor (align/dp_corridor.hpp) against a brute-force through-energy built
// from every relaxation of the exact DP, and the reversal symmetry it relies on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>

#include "align/banded_dp.hpp"
#include "align/dp_corridor.hpp"
#include "align/elastic_dp.hpp"
#include "srvt/srvt.hpp"
#include "test_support.hpp"

using namespace lieshape;
using namespace lieshape::align;

namespace {

struct Edge {
  int k, l;
  double e;
};

// A(i, j) forward and B(i, j) (least energy from (i, j) to (n1, n2)) from the local energies the
// exact DP relaxes, recorded by a DpObserver: an independent reading of the recursion (3.29).
struct BruteForce {
  int n1, n2;
  std::vector<std::vector<double>> a, b;
};

BruteForce brute_force(const RowMatrix& q1, const RowMatrix& q2, const DpOptions& o) {
  const int n1 = static_cast<int>(q1.rows()), n2 = static_cast<int>(q2.rows());
  const std::vector<DpStep> steps = dp_steps(o.depth);
  std::map<std::pair<int, int>, std::vector<Edge>> into;  // node -> edges arriving
  const DpObserver observer = [&](int i, int step, int jlo, int len, const double* energy, const double*) {
    for (int t = 0; t < len; ++t)
      into[{i, jlo + t}].push_back({i - steps[static_cast<size_t>(step)].di, jlo + t - steps[static_cast<size_t>(step)].dj, energy[t]});
  };
  solve_banded(q1, q2, o, steps, DpBand::full(n1, n2), "test", &observer);
  const double inf = std::numeric_limits<double>::infinity();
  BruteForce f{n1, n2, std::vector<std::vector<double>>(n1 + 1, std::vector<double>(n2 + 1, inf)), {}};
  f.b = f.a;
  f.a[0][0] = 0.0;
  for (int i = 0; i <= n1; ++i)
    for (int j = 0; j <= n2; ++j)
      for (const Edge& e : into[{i, j}]) f.a[i][j] = std::min(f.a[i][j], f.a[e.k][e.l] + e.e);
  f.b[n1][n2] = 0.0;
  for (int i = n1; i >= 0; --i)
    for (int j = n2; j >= 0; --j)
      for (const Edge& e : into[{i, j}]) f.b[e.k][e.l] = std::min(f.b[e.k][e.l], e.e + f.b[i][j]);
  return f;
}

}  // namespace

TEST(DpCorridor, ReversingBothCurvesKeepsTheOptimum) {
  std::mt19937_64 rng(41);
  const lie::ProductGroup g{lie::GroupKind::SO3, 2};
  const srvt::Srvt q1 = srvt::srvt(testutil::random_curve(rng, g, 90));
  const srvt::Srvt q2 = srvt::srvt(testutil::random_curve(rng, g, 70));
  for (DpEnergy energy : {DpEnergy::SquaredL2, DpEnergy::SumOfNorms}) {
    const DpOptions o{5, energy, 0.0, false};
    const std::vector<DpStep> steps = dp_steps(o.depth);
    const BandedSolution f = solve_banded(q1.q, q2.q, o, steps, DpBand::full(89, 69), "test");
    const RowMatrix r1 = q1.q.colwise().reverse(), r2 = q2.q.colwise().reverse();
    const BandedSolution r = solve_banded(r1, r2, o, steps, DpBand::full(89, 69), "test");
    EXPECT_NEAR(r.energy, f.energy, 1e-12 * f.energy);
    // The reversed optimum is the optimum's mirror image (n1 - i, n2 - j).
    ASSERT_EQ(r.path.size(), f.path.size());
    for (size_t p = 0; p < f.path.size(); ++p) {
      EXPECT_EQ(r.path[p][0], 89 - f.path[f.path.size() - 1 - p][0]);
      EXPECT_EQ(r.path[p][1], 69 - f.path[f.path.size() - 1 - p][1]);
    }
  }
}

TEST(DpCorridor, HoldsExactlyTheNodesWithinTheSlack) {
  std::mt19937_64 rng(43);
  const lie::ProductGroup g{lie::GroupKind::SO3, 2};
  const srvt::Srvt q1 = srvt::srvt(testutil::random_curve(rng, g, 41));
  const srvt::Srvt q2 = srvt::srvt(testutil::random_curve(rng, g, 33));
  const int n1 = 40, n2 = 32;
  const DpOptions o{4, DpEnergy::SquaredL2, 0.0, false};
  const std::vector<DpStep> steps = dp_steps(o.depth);
  const BruteForce bf = brute_force(q1.q, q2.q, o);
  const double optimum = bf.a[n1][n2];
  const DpBand full = DpBand::full(n1, n2);
  BandedResolver forward(q1.q, q2.q, o, steps, "test");
  EXPECT_NEAR(forward.solve(full).energy, optimum, 1e-12 * optimum);
  int previous = 0;
  for (double slack : {1e-9, 0.01, 0.05, 0.2}) {
    const std::optional<DpCorridor> c = near_optimal_corridor(q1.q, q2.q, o, steps, full, forward, slack, "test",
                                                              DpPrecision::Double);
    ASSERT_TRUE(c.has_value());
    int nodes = 0;
    for (int i = 0; i <= n1; ++i) {
      int lo = std::numeric_limits<int>::max(), hi = std::numeric_limits<int>::min();
      for (int j = 0; j <= n2; ++j)
        if (bf.a[i][j] + bf.b[i][j] <= optimum * (1.0 + slack)) lo = std::min(lo, j), hi = std::max(hi, j);
      EXPECT_EQ(c->jmin[static_cast<size_t>(i)], lo) << "row " << i << " slack " << slack;
      EXPECT_EQ(c->jmax[static_cast<size_t>(i)], hi) << "row " << i << " slack " << slack;
      if (lo <= hi) nodes += hi - lo + 1;
    }
    EXPECT_GE(nodes, previous);  // a larger slack admits more nodes
    previous = nodes;
  }
  // At (almost) no slack the corridor is the optimal path: one node in each row it visits.
  const std::optional<DpCorridor> tight = near_optimal_corridor(q1.q, q2.q, o, steps, full, forward, 1e-9, "test",
                                                                DpPrecision::Double);
  for (const auto& node : forward.solve(full).path) {
    EXPECT_EQ(tight->jmin[static_cast<size_t>(node[0])], node[1]);
    EXPECT_EQ(tight->jmax[static_cast<size_t>(node[0])], node[1]);
  }
  EXPECT_GT(previous, 3 * (n1 + 1));  // slack 0.2 reaches well beyond the path
}

TEST(DpCorridor, InsideANarrowBandAndUnderTheLimit) {
  std::mt19937_64 rng(47);
  const lie::ProductGroup g{lie::GroupKind::SO3, 2};
  const srvt::Srvt q1 = srvt::srvt(testutil::random_curve(rng, g, 121));
  const srvt::Srvt q2 = srvt::srvt(testutil::random_curve(rng, g, 101));
  DpOptions o{5, DpEnergy::SquaredL2, 0.0, false};
  const std::vector<DpStep> steps = dp_steps(o.depth);
  const DpSolution exact = solve_dp(q1, q2, o);
  const DpBand band = DpBand::around(exact.path, 4, 120, 100);
  BandedResolver forward(q1.q, q2.q, o, steps, "test");
  forward.solve(band);
  const std::optional<DpCorridor> c = near_optimal_corridor(q1.q, q2.q, o, steps, band, forward, 0.05, "test",
                                                            DpPrecision::Double);
  ASSERT_TRUE(c.has_value());
  for (int i = 0; i <= 120; ++i) {  // never outside the band; every row of the path is in it
    if (c->jmin[static_cast<size_t>(i)] > c->jmax[static_cast<size_t>(i)]) continue;
    EXPECT_GE(c->jmin[static_cast<size_t>(i)], band.lo[static_cast<size_t>(i)]);
    EXPECT_LE(c->jmax[static_cast<size_t>(i)], band.hi[static_cast<size_t>(i)]);
  }
  for (const auto& node : exact.path) {
    EXPECT_LE(c->jmin[static_cast<size_t>(node[0])], node[1]);
    EXPECT_GE(c->jmax[static_cast<size_t>(node[0])], node[1]);
  }
  // A limit below both solves' tables together: no corridor (the caller keeps the path alone).
  const double both = forward.table_bytes(band) + corridor_bytes(band, 100, o, q1.q.cols(), DpPrecision::Double);
  o.max_table_bytes = 0.98 * both;
  EXPECT_FALSE(near_optimal_corridor(q1.q, q2.q, o, steps, band, forward, 0.05, "test", DpPrecision::Double));
  o.max_table_bytes = 1.02 * both;
  EXPECT_TRUE(near_optimal_corridor(q1.q, q2.q, o, steps, band, forward, 0.05, "test", DpPrecision::Double));
}
