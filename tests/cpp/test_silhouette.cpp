// Silhouette (5.7) and adjusted Rand index against sklearn (test_analysis_oracles.hpp) and
// hand-computed examples.
#include <gtest/gtest.h>

#include "analysis/adjusted_rand_index.hpp"
#include "analysis/silhouette.hpp"
#include "core/error.hpp"
#include "test_analysis_fixture.hpp"

using namespace lieshape;
using namespace lieshape::analysis;

TEST(Silhouette, MatchesSklearnSamplesAndScore) {
  const RowMatrix D = testana::euclidean_oracle_matrix();
  const VectorXd s = silhouette_samples(D, testana::labels(oracle::kTrue));
  for (int i = 0; i < 14; ++i) EXPECT_NEAR(s[i], oracle::kSilSamplesTrue[i], 1e-12) << "point " << i;
  EXPECT_NEAR(silhouette_score(D, testana::labels(oracle::kTrue)), oracle::kSilTrue[0], 1e-12);
  EXPECT_NEAR(silhouette_score(D, testana::labels(oracle::kMixed)), oracle::kSilMixed[0], 1e-12);
  EXPECT_NEAR(silhouette_score(testana::l1_oracle_matrix(), testana::labels(oracle::kMixed)),
              oracle::kSilMixedL1[0], 1e-12);
}

TEST(Silhouette, SingletonClusterScoresZero) {
  const VectorXd s = silhouette_samples(testana::euclidean_oracle_matrix(), testana::labels(oracle::kTrue));
  EXPECT_EQ(s[13], 0.0);  // point 13 is alone in its cluster
}

TEST(Silhouette, HandComputedLine) {
  // Points 0, 1, 10, 11 on a line, clusters {0,1} and {10,11}:
  // point 0: a = 1, b = (10 + 11)/2 = 10.5, s = 9.5/10.5; point 1: a = 1, b = (9 + 10)/2 = 9.5,
  // s = 8.5/9.5; symmetric for the other two.
  const double x[4] = {0, 1, 10, 11};
  RowMatrix D(4, 4);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) D(i, j) = std::abs(x[i] - x[j]);
  const VectorXd s = silhouette_samples(D, {7, 7, -2, -2});  // arbitrary label values
  EXPECT_NEAR(s[0], 9.5 / 10.5, 1e-15);
  EXPECT_NEAR(s[1], 8.5 / 9.5, 1e-15);
  EXPECT_NEAR(s[2], 8.5 / 9.5, 1e-15);
  EXPECT_NEAR(s[3], 9.5 / 10.5, 1e-15);
  EXPECT_NEAR(silhouette_score(D, {7, 7, -2, -2}), (9.5 / 10.5 + 8.5 / 9.5) / 2, 1e-15);
  // A bad clustering is negative: {0, 10} and {1, 11}.
  EXPECT_LT(silhouette_score(D, {0, 1, 0, 1}), 0.0);
}

TEST(Silhouette, InvariantUnderRelabelling) {
  const RowMatrix D = testana::l1_oracle_matrix();
  std::vector<int> a = testana::labels(oracle::kMixed), b = a;
  for (int& l : b) l = 100 - 3 * l;
  EXPECT_DOUBLE_EQ(silhouette_score(D, a), silhouette_score(D, b));
}

TEST(Silhouette, RejectsBadInput) {
  const RowMatrix D = testana::euclidean_oracle_matrix();
  EXPECT_THROW(silhouette_score(D, std::vector<int>(13, 0)), InvalidArgument);  // label count
  EXPECT_THROW(silhouette_score(D, std::vector<int>(14, 3)), InvalidArgument);  // one cluster
  std::vector<int> all(14);
  for (int i = 0; i < 14; ++i) all[static_cast<size_t>(i)] = i;
  EXPECT_THROW(silhouette_score(D, all), InvalidArgument);  // n clusters
  RowMatrix bad = D;
  bad(2, 3) = std::nan("");
  EXPECT_THROW(silhouette_score(bad, testana::labels(oracle::kTrue)), InvalidArgument);
  bad = D;
  bad(2, 3) += 0.5;  // asymmetric
  EXPECT_THROW(silhouette_score(bad, testana::labels(oracle::kTrue)), InvalidArgument);
  EXPECT_THROW(silhouette_score(RowMatrix::Zero(3, 4), {0, 1, 1}), InvalidArgument);
  try {
    silhouette_score(D, std::vector<int>(13, 0));
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("13 labels for 14 points"), std::string::npos) << e.what();
  }
}

TEST(AdjustedRandIndex, MatchesSklearn) {
  EXPECT_NEAR(adjusted_rand_index(testana::labels(oracle::kTrue), testana::labels(oracle::kMixed)),
              oracle::kAriTrueMixed[0], 1e-15);
  EXPECT_NEAR(adjusted_rand_index(testana::labels(oracle::kMixed), testana::labels(oracle::kTrue)),
              oracle::kAriTrueMixed[0], 1e-15);
}

TEST(AdjustedRandIndex, HandComputed) {
  // a = {0,0,1,1}, b = {0,0,0,1}: contingency [[2,0],[1,1]], sum C(n_ij,2) = 1, sum C(a_i,2) = 2,
  // sum C(b_j,2) = 3 + 0 = 3, C(4,2) = 6: expected = 2*3/6 = 1, max = (2+3)/2 = 2.5,
  // ARI = (1 - 1)/(2.5 - 1) = 0.
  EXPECT_NEAR(adjusted_rand_index({0, 0, 1, 1}, {0, 0, 0, 1}), 0.0, 1e-15);
  // a = {0,0,0,1,1,1}, b = {0,0,1,1,2,2}: sum C(n_ij,2) = 1+0+0+1 = 2 (cells 2,1,1,2),
  // sum C(a,2) = 3+3 = 6, sum C(b,2) = 1+1+1 = 3, C(6,2) = 15, expected = 18/15 = 1.2,
  // max = 4.5, ARI = (2 - 1.2)/(4.5 - 1.2) = 0.8/3.3.
  EXPECT_NEAR(adjusted_rand_index({0, 0, 0, 1, 1, 1}, {0, 0, 1, 1, 2, 2}), 0.8 / 3.3, 1e-15);
}

TEST(AdjustedRandIndex, IdenticalPartitionsAndRenaming) {
  const std::vector<int> a = testana::labels(oracle::kMixed);
  std::vector<int> renamed = a;
  for (int& l : renamed) l = (l + 2) % 3 + 10;
  EXPECT_DOUBLE_EQ(adjusted_rand_index(a, renamed), 1.0);
  EXPECT_DOUBLE_EQ(adjusted_rand_index(std::vector<int>(5, 0), std::vector<int>(5, 4)), 1.0);
  EXPECT_DOUBLE_EQ(adjusted_rand_index({0, 1, 2}, {2, 0, 1}), 1.0);
}

TEST(AdjustedRandIndex, RejectsBadInput) {
  EXPECT_THROW(adjusted_rand_index({0, 1}, {0, 1, 1}), InvalidArgument);
  EXPECT_THROW(adjusted_rand_index({}, {}), InvalidArgument);
}
