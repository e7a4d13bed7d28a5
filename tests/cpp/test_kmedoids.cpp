// k-medoids: exhaustive PAM against a brute force run in Python (test_analysis_oracles.hpp),
// FasterPAM's local optimality checked by trying every single swap here, determinism, and
// hand-checkable examples.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "analysis/kmedoids.hpp"
#include "core/error.hpp"
#include "test_analysis_fixture.hpp"

using namespace lieshape;
using namespace lieshape::analysis;

namespace {

double td(const RowMatrix& D, const std::vector<int>& medoids) {
  double loss = 0.0;
  for (Eigen::Index o = 0; o < D.rows(); ++o) {
    double best = 1e300;
    for (int m : medoids) best = std::min(best, D(o, m));
    loss += best;
  }
  return loss;
}

// True if no swap of one medoid with one non-medoid lowers the loss by more than `tol`.
bool is_swap_optimal(const RowMatrix& D, const std::vector<int>& medoids, double tol = 1e-12) {
  const double base = td(D, medoids);
  for (size_t s = 0; s < medoids.size(); ++s)
    for (int x = 0; x < D.rows(); ++x) {
      if (std::find(medoids.begin(), medoids.end(), x) != medoids.end()) continue;
      std::vector<int> m = medoids;
      m[s] = x;
      if (td(D, m) < base - tol) return false;
    }
  return true;
}

std::vector<int> sorted(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  return v;
}

RowMatrix random_metric(std::mt19937_64& rng, int n, int dim) {
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::MatrixXd P(n, dim);
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < dim; ++c) P(i, c) = g(rng) + (i % 4) * 1.5;
  RowMatrix D(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) D(i, j) = (P.row(i) - P.row(j)).lpNorm<1>();
  return D;
}

}  // namespace

TEST(ExhaustivePam, MatchesPythonBruteForce) {
  const RowMatrix D = testana::euclidean_oracle_matrix(), C = testana::l1_oracle_matrix();
  struct Case { const RowMatrix* M; int k; const int* medoids; double loss; };
  const Case cases[] = {{&D, 3, oracle::kPamDk3Medoids, oracle::kPamDk3Loss[0]},
                        {&D, 4, oracle::kPamDk4Medoids, oracle::kPamDk4Loss[0]},
                        {&C, 3, oracle::kPamL1k3Medoids, oracle::kPamL1k3Loss[0]},
                        {&C, 4, oracle::kPamL1k4Medoids, oracle::kPamL1k4Loss[0]}};
  for (const Case& c : cases) {
    const KMedoidsResult r = exhaustive_pam(*c.M, c.k);
    EXPECT_EQ(sorted(r.medoids), std::vector<int>(c.medoids, c.medoids + c.k)) << "k=" << c.k;
    EXPECT_NEAR(r.loss, c.loss, 1e-12);
    EXPECT_NEAR(r.loss, td(*c.M, r.medoids), 1e-12);
  }
}

// Every subset of every size on random metrics whose n is not a multiple of the search's eight
// running sums, against td() of each subset: the search's prefix minima and its summation order.
TEST(ExhaustivePam, EqualsTheMinimumOverAllSubsets) {
  std::mt19937_64 rng(7);
  for (int n : {1, 2, 7, 9, 13, 17}) {
    const RowMatrix D = random_metric(rng, n, 3);
    for (int k = 1; k <= std::min(n, 5); ++k) {
      double best = 1e300;
      for (unsigned mask = 0; mask < (1u << n); ++mask) {
        if (__builtin_popcount(mask) != k) continue;
        std::vector<int> subset;
        for (int i = 0; i < n; ++i)
          if (mask >> i & 1u) subset.push_back(i);
        best = std::min(best, td(D, subset));
      }
      // Near ties (L1 distances have some) may pick another subset of the same loss.
      const KMedoidsResult r = exhaustive_pam(D, k);
      EXPECT_NEAR(td(D, r.medoids), best, 1e-12 * best) << "n=" << n << " k=" << k;
      EXPECT_NEAR(r.loss, best, 1e-12 * best) << "n=" << n << " k=" << k;
    }
  }
}

// Medoids 0 and 3 have the same loss, 0.1 + 0.2 + 0.3 and 0.3 + 0.2 + 0.1, which differ in the
// last bit as summed: a tie, so the lexicographically first subset (0) is kept.
TEST(ExhaustivePam, RoundingTiesKeepTheFirstSubset) {
  RowMatrix D(4, 4);
  D << 0, 0.1, 0.2, 0.3,  //
      0.1, 0, 1, 0.2,     //
      0.2, 1, 0, 0.1,     //
      0.3, 0.2, 0.1, 0;
  ASSERT_NE(0.0 + 0.1 + 0.2 + 0.3, 0.3 + 0.2 + 0.1 + 0.0);
  const KMedoidsResult r = exhaustive_pam(D, 1);
  EXPECT_EQ(r.medoids, std::vector<int>{0});
  D(2, 3) = D(3, 2) = 0.0999;  // a real difference still decides
  EXPECT_EQ(exhaustive_pam(D, 1).medoids, std::vector<int>{3});
}

TEST(FasterPam, HandExampleOnALine) {
  // Points 0, 1, 2, 10, 11, 12: the optimal 2 medoids are 1 and 11 with TD = 4.
  const double x[6] = {0, 1, 2, 10, 11, 12};
  RowMatrix D(6, 6);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) D(i, j) = std::abs(x[i] - x[j]);
  // BUILD: first the least total distance (point 2 has 2+1+0+8+9+10 = 30, as has point 3; the
  // first index wins), then the point that lowers TD most: point 4 (x = 11) gains 7+9+9 = 25,
  // points 3 and 5 gain 24. TD({2, 4}) = 2+1+0+1+0+1 = 5; one swap 2 -> 1 then gives 4.
  EXPECT_EQ(pam_build(D, 1), std::vector<int>{2});
  EXPECT_EQ(pam_build(D, 2), (std::vector<int>{2, 4}));
  for (KMedoidsInit init : {KMedoidsInit::Build, KMedoidsInit::Random}) {
    KMedoidsOptions o;
    o.k = 2;
    o.init = init;
    o.seed = 3;
    const KMedoidsResult r = fasterpam(D, o);
    EXPECT_EQ(sorted(r.medoids), (std::vector<int>{1, 4}));
    EXPECT_DOUBLE_EQ(r.loss, 4.0);
    EXPECT_EQ(r.labels[0], r.labels[2]);
    EXPECT_NE(r.labels[0], r.labels[3]);
    EXPECT_EQ(r.labels[3], r.labels[5]);
  }
}

TEST(FasterPam, ReachesTheExhaustiveOptimumOnClusteredOracleData) {
  const RowMatrix D = testana::euclidean_oracle_matrix();
  for (int k : {3, 4}) {
    KMedoidsOptions o;
    o.k = k;
    const KMedoidsResult r = fasterpam(D, o);
    EXPECT_NEAR(r.loss, exhaustive_pam(D, k).loss, 1e-12) << "k=" << k;
  }
}

TEST(FasterPam, ResultIsSwapOptimalAndConsistent) {
  std::mt19937_64 rng(42);
  for (int trial = 0; trial < 12; ++trial) {
    const int n = 10 + 5 * (trial % 4), k = 2 + trial % 5;
    const RowMatrix D = random_metric(rng, n, 3);
    for (KMedoidsInit init : {KMedoidsInit::Build, KMedoidsInit::Random}) {
      KMedoidsOptions o;
      o.k = k;
      o.init = init;
      o.seed = static_cast<std::uint64_t>(trial);
      const KMedoidsResult r = fasterpam(D, o);
      ASSERT_EQ(static_cast<int>(r.medoids.size()), k);
      EXPECT_EQ(std::set<int>(r.medoids.begin(), r.medoids.end()).size(), static_cast<size_t>(k));
      EXPECT_TRUE(is_swap_optimal(D, r.medoids)) << "trial " << trial;
      EXPECT_NEAR(r.loss, td(D, r.medoids), 1e-9);
      // Labels name the nearest medoid.
      for (int p = 0; p < n; ++p) {
        const int m = r.medoids[static_cast<size_t>(r.labels[static_cast<size_t>(p)])];
        for (int q : r.medoids) EXPECT_LE(D(p, m), D(p, q));
      }
      // Never worse than its starting point.
      const std::vector<int> start = init == KMedoidsInit::Build ? pam_build(D, k) : std::vector<int>{};
      if (!start.empty()) EXPECT_LE(r.loss, td(D, start) + 1e-12);
      // The exact optimum is a lower bound.
      EXPECT_GE(r.loss, exhaustive_pam(D, k).loss - 1e-9);
    }
  }
}

TEST(FasterPam, DeterministicGivenSeed) {
  std::mt19937_64 rng(7);
  const RowMatrix D = random_metric(rng, 40, 2);
  KMedoidsOptions o;
  o.k = 6;
  o.init = KMedoidsInit::Random;
  o.seed = 123;
  const KMedoidsResult a = fasterpam(D, o), b = fasterpam(D, o);
  EXPECT_EQ(a.medoids, b.medoids);
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.loss, b.loss);
  // Different seeds start elsewhere; all of them end swap-optimal.
  std::set<std::vector<int>> starts;
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    o.seed = seed;
    o.max_iterations = 0;  // no swaps: the random initialisation itself
    starts.insert(sorted(fasterpam(D, o).medoids));
  }
  EXPECT_GT(starts.size(), 1u);
}

TEST(FasterPam, EdgeCasesKOneAndKN) {
  const RowMatrix D = testana::l1_oracle_matrix();
  KMedoidsOptions o;
  o.k = 1;
  o.init = KMedoidsInit::Random;
  const KMedoidsResult one = fasterpam(D, o);
  EXPECT_EQ(one.medoids, exhaustive_pam(D, 1).medoids);
  o.k = 14;
  const KMedoidsResult all = fasterpam(D, o);
  EXPECT_EQ(all.loss, 0.0);
  EXPECT_EQ(sorted(all.medoids).size(), 14u);
}

TEST(FasterPam, RejectsBadInput) {
  const RowMatrix D = testana::euclidean_oracle_matrix();
  KMedoidsOptions o;
  o.k = 0;
  EXPECT_THROW(fasterpam(D, o), InvalidArgument);
  o.k = 15;
  EXPECT_THROW(fasterpam(D, o), InvalidArgument);
  o.k = 3;
  o.max_iterations = -1;
  EXPECT_THROW(fasterpam(D, o), InvalidArgument);
  o.max_iterations = 100;
  EXPECT_THROW(fasterpam(RowMatrix::Zero(3, 4), o), InvalidArgument);
  RowMatrix bad = D;
  bad(4, 5) = std::nan("");
  EXPECT_THROW(fasterpam(bad, o), InvalidArgument);
  bad = D;
  bad(0, 0) = 1.0;
  EXPECT_THROW(fasterpam(bad, o), InvalidArgument);
  bad = D;
  bad(1, 2) = -1.0;
  bad(2, 1) = -1.0;
  EXPECT_THROW(fasterpam(bad, o), InvalidArgument);
  EXPECT_THROW(exhaustive_pam(D, 0), InvalidArgument);
  EXPECT_THROW(exhaustive_pam(D, 7, 1000), ResourceLimit);  // C(14, 7) = 3432
  EXPECT_THROW(assign_to_medoids(D, {1, 1}), InvalidArgument);
  EXPECT_THROW(assign_to_medoids(D, {14}), InvalidArgument);
  try {
    o.k = 20;
    fasterpam(D, o);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("k = 20"), std::string::npos) << e.what();
  }
}
