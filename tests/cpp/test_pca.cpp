// StandardScaler, PCA, cosine distances (5.1) and the PCA-cosine post-processing (5.3.1) against
// sklearn (test_analysis_oracles.hpp) and hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/cosine_distance.hpp"
#include "analysis/pca.hpp"
#include "analysis/pca_cosine.hpp"
#include "analysis/standard_scaler.hpp"
#include "core/error.hpp"
#include "test_analysis_fixture.hpp"

using namespace lieshape;
using namespace lieshape::analysis;

TEST(StandardScaler, HandComputedPopulationStd) {
  RowMatrix X(3, 2);
  X << 1, 5, 2, 5, 3, 5;  // column 0: mean 2, population std sqrt(2/3); column 1 constant
  const StandardScaling s = standard_scale(X);
  EXPECT_DOUBLE_EQ(s.mean[0], 2.0);
  EXPECT_NEAR(s.scale[0], std::sqrt(2.0 / 3.0), 1e-15);
  EXPECT_NEAR(s.scaled(0, 0), -1.0 / std::sqrt(2.0 / 3.0), 1e-15);
  EXPECT_NEAR(s.scaled(2, 0), 1.0 / std::sqrt(2.0 / 3.0), 1e-15);
  // The constant column is centred and left unscaled (sklearn's scale_ = 1).
  EXPECT_EQ(s.scale[1], 1.0);
  for (int r = 0; r < 3; ++r) EXPECT_EQ(s.scaled(r, 1), 0.0);
}

// sklearn's constant-feature test is relative: a column constant up to rounding (0.1 + 0.2 and
// 0.3) keeps scale 1 at any magnitude, and data of any scale standardise alike (distances around
// 1e-15 were taken for constants by an absolute floor; squares of 1e-300 underflow).
TEST(StandardScaler, ConstantColumnsAreFoundAtAnyScale) {
  RowMatrix X(4, 3);
  X << 1, 0.1 + 0.2, 7, 2, 0.3, 7, 4, 0.1 + 0.2, 7, 8, 0.3, 7;
  ASSERT_NE(X(0, 1), X(1, 1));
  for (const double scale : {1.0, 1e-15, 1e-100, 1e-300, 1e100, 1e300}) {
    const StandardScaling s = standard_scale(X * scale);
    EXPECT_NEAR(s.scale[0], scale * std::sqrt(7.1875), 1e-14 * scale) << scale;
    EXPECT_EQ(s.scale[1], 1.0) << scale;
    EXPECT_EQ(s.scale[2], 1.0) << scale;
    const StandardScaling unit = standard_scale(X);
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(s.scaled(r, 0), unit.scaled(r, 0), 1e-14) << scale;
  }
}

TEST(StandardScaler, MatchesSklearn) {
  const StandardScaling s = standard_scale(testana::euclidean_oracle_matrix());
  for (int c = 0; c < 14; ++c) EXPECT_NEAR(s.scaled(0, c), oracle::kScaledRow0[c], 1e-13) << c;
  // Every column then has mean 0 and population std 1.
  for (int c = 0; c < 14; ++c) {
    EXPECT_NEAR(s.scaled.col(c).mean(), 0.0, 1e-14);
    EXPECT_NEAR(s.scaled.col(c).squaredNorm() / 14.0, 1.0, 1e-13);
  }
}

TEST(Pca, MatchesSklearnUpToComponentSign) {
  const PcaResult p = pca(standard_scale(testana::euclidean_oracle_matrix()).scaled, 3);
  ASSERT_EQ(p.scores.rows(), 14);
  ASSERT_EQ(p.scores.cols(), 3);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(p.explained_variance[c], oracle::kPcaExplainedVariance[c], 1e-11);
  for (int r = 0; r < 14; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(std::abs(p.scores(r, c)), oracle::kPcaScoresAbs[r * 3 + c], 1e-11);
}

TEST(Pca, ComponentsOrthonormalSignConventionAndVariance) {
  const RowMatrix X = testana::l1_oracle_matrix();
  const PcaResult p = pca(X, 5);
  const Eigen::MatrixXd gram = p.components * p.components.transpose();
  EXPECT_LT((gram - Eigen::MatrixXd::Identity(5, 5)).cwiseAbs().maxCoeff(), 1e-12);
  for (int c = 0; c < 5; ++c) {
    Eigen::Index arg;
    p.components.row(c).cwiseAbs().maxCoeff(&arg);
    EXPECT_GT(p.components(c, arg), 0.0) << "component " << c;
    // Variance of the score column = explained variance (ddof = 1), decreasing.
    EXPECT_NEAR(p.scores.col(c).squaredNorm() / 13.0, p.explained_variance[c], 1e-9);
    EXPECT_NEAR(p.scores.col(c).mean(), 0.0, 1e-12);
    if (c > 0) EXPECT_LE(p.explained_variance[c], p.explained_variance[c - 1]);
  }
  // With all components the scores reconstruct the centred data exactly.
  const PcaResult full = pca(X, 14);
  const Eigen::MatrixXd centred = X.rowwise() - X.colwise().mean();
  EXPECT_LT((full.scores * full.components - centred).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(Pca, RejectsBadInput) {
  const RowMatrix X = testana::euclidean_oracle_matrix();
  EXPECT_THROW(pca(X, 0), InvalidArgument);
  EXPECT_THROW(pca(X, 15), InvalidArgument);
  EXPECT_THROW(pca(RowMatrix(3, 2), 3), InvalidArgument);  // k > min(n, p)
  RowMatrix bad = X;
  bad(1, 1) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(pca(bad, 2), InvalidArgument);
  EXPECT_THROW(standard_scale(bad), InvalidArgument);
  EXPECT_THROW(standard_scale(RowMatrix(0, 3)), InvalidArgument);
}

TEST(CosineDistance, HandComputed) {
  RowMatrix V(4, 2);
  V << 1, 0, 0, 3, -2, 0, 1, 1;
  const RowMatrix D = cosine_distance_matrix(V);
  EXPECT_NEAR(D(0, 1), 1.0, 1e-15);                     // orthogonal
  EXPECT_NEAR(D(0, 2), 2.0, 1e-15);                     // opposite
  EXPECT_NEAR(D(0, 3), 1.0 - 1.0 / std::sqrt(2.0), 1e-15);  // 45 degrees
  EXPECT_NEAR(D(1, 3), 1.0 - 1.0 / std::sqrt(2.0), 1e-15);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(D(i, i), 0.0);
  EXPECT_EQ(D, D.transpose());
  // Scale invariance: scaling a row changes nothing.
  RowMatrix W = V;
  W.row(3) *= 7.5;
  EXPECT_LT((cosine_distance_matrix(W) - D).cwiseAbs().maxCoeff(), 1e-15);
}

// sklearn's convention: a zero row (also one of rounding size beside the others) has similarity
// 0 to every row, so distance 1 to every other row.
TEST(CosineDistance, ZeroRowsAreAtOneFromEveryOtherRow) {
  RowMatrix V(4, 2);
  V << 1, 0, 0, 0, 1, 1, 3e-17, -2e-17;
  const RowMatrix D = cosine_distance_matrix(V);
  for (const int zero : {1, 3})
    for (int j = 0; j < 4; ++j) {
      EXPECT_EQ(D(zero, j), j == zero ? 0.0 : 1.0) << zero << " " << j;
      EXPECT_EQ(D(j, zero), D(zero, j));
    }
  EXPECT_NEAR(D(0, 2), 1.0 - 1.0 / std::sqrt(2.0), 1e-15);
  // A small row that is not rounding beside the others keeps its direction, at any overall scale.
  V.row(3) << 1e-9, -1e-9;
  EXPECT_NEAR(cosine_distance_matrix(V)(3, 0), 1.0 - 1.0 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(cosine_distance_matrix(V * 1e-200)(3, 0), 1.0 - 1.0 / std::sqrt(2.0), 1e-15);
  EXPECT_EQ(cosine_distance_matrix(RowMatrix::Zero(2, 3))(0, 1), 1.0);
}

// Three points on a line with one PCA component: the middle one scores 0 (up to rounding), so it
// is at 1 from both ends, which are at 2 from each other (sklearn's pipeline gives the same).
TEST(PcaCosine, TheCentreOfOneComponentIsAtOneFromEveryPoint) {
  const RowMatrix D = (RowMatrix(3, 3) << 0, 1, 2, 1, 0, 1, 2, 1, 0).finished();
  const RowMatrix P = pca_cosine_distances(D, 1);
  EXPECT_NEAR(P(0, 2), 2.0, 1e-12);
  EXPECT_EQ(P(0, 1), 1.0);
  EXPECT_EQ(P(1, 2), 1.0);
}

TEST(PcaCosine, MatchesSklearnPipeline) {
  const RowMatrix P = pca_cosine_distances(testana::euclidean_oracle_matrix(), 3);
  const RowMatrix expected = testana::square(oracle::kPcaCosine, 14);
  EXPECT_LT((P - expected).cwiseAbs().maxCoeff(), 1e-12);
  const RowMatrix P1 = pca_cosine_distances(testana::l1_oracle_matrix(), 4);
  EXPECT_LT((P1 - testana::square(oracle::kPcaCosineL1k4, 14)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(PcaCosine, RejectsBadInput) {
  const RowMatrix D = testana::euclidean_oracle_matrix();
  EXPECT_THROW(pca_cosine_distances(D, 0), InvalidArgument);
  EXPECT_THROW(pca_cosine_distances(D, 15), InvalidArgument);
  EXPECT_THROW(pca_cosine_distances(RowMatrix::Zero(3, 2), 1), InvalidArgument);
  RowMatrix asym = D;
  asym(0, 1) = 100.0;
  EXPECT_THROW(pca_cosine_distances(asym, 2), InvalidArgument);
}
