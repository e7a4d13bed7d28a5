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

TEST(CosineDistance, ZeroRowIsAnError) {
  RowMatrix V(3, 2);
  V << 1, 0, 0, 0, 1, 1;
  try {
    cosine_distance_matrix(V);
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("row 1"), std::string::npos) << e.what();
  }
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
