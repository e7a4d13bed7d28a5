// Classical MDS (5.3-5.6): exact recovery of Euclidean configurations, eigenvalues of a
// non-Euclidean matrix against numpy (test_analysis_oracles.hpp), a hand example.
#include <gtest/gtest.h>

#include "analysis/classical_mds.hpp"
#include "core/error.hpp"
#include "test_analysis_fixture.hpp"

using namespace lieshape;
using namespace lieshape::analysis;

TEST(ClassicalMds, TwoPointsHandExample) {
  RowMatrix D(2, 2);
  D << 0, 2, 2, 0;
  // G = -1/2 H D^2 H = [[1, -1], [-1, 1]]: eigenvalues 2, 0; Y = +-1.
  const ClassicalMds m = classical_mds(D, 1);
  EXPECT_NEAR(m.eigenvalues[0], 2.0, 1e-14);
  EXPECT_NEAR(m.eigenvalues[1], 0.0, 1e-14);
  EXPECT_NEAR(std::abs(m.coordinates(0, 0)), 1.0, 1e-14);
  EXPECT_NEAR(m.coordinates(0, 0) + m.coordinates(1, 0), 0.0, 1e-14);
}

TEST(ClassicalMds, RecoversEuclideanDistancesExactly) {
  const RowMatrix D = testana::euclidean_oracle_matrix();
  const ClassicalMds m = classical_mds(D, 3);  // the points live in R^3
  for (int i = 0; i < 14; ++i)
    for (int j = 0; j < 14; ++j)
      EXPECT_NEAR((m.coordinates.row(i) - m.coordinates.row(j)).norm(), D(i, j), 1e-10) << i << "," << j;
  // Rank 3: the remaining eigenvalues vanish, none is meaningfully negative.
  for (int e = 3; e < 14; ++e) EXPECT_NEAR(m.eigenvalues[e], 0.0, 1e-10);
  EXPECT_GT(m.most_negative_eigenvalue, -1e-10);
  // Configuration is centred (H removes the mean).
  EXPECT_LT(m.coordinates.colwise().sum().cwiseAbs().maxCoeff(), 1e-10);
}

TEST(ClassicalMds, NonEuclideanEigenvaluesMatchNumpy) {
  const ClassicalMds m = classical_mds(testana::l1_oracle_matrix(), 2);
  for (int e = 0; e < 14; ++e) EXPECT_NEAR(m.eigenvalues[e], oracle::kMdsEigenvaluesL1[e], 1e-9) << e;
  EXPECT_NEAR(m.most_negative_eigenvalue, oracle::kMdsEigenvaluesL1[13], 1e-9);
  double neg = 0.0, total = 0.0;
  for (double v : oracle::kMdsEigenvaluesL1) {
    total += std::abs(v);
    if (v < 0) neg -= v;
  }
  EXPECT_NEAR(m.negative_mass, neg / total, 1e-12);
  // Y^T Y = diag(lambda_1, lambda_2) (5.6 with orthonormal eigenvectors).
  const Eigen::MatrixXd YtY = m.coordinates.transpose() * m.coordinates;
  EXPECT_NEAR(YtY(0, 0), oracle::kMdsEigenvaluesL1[0], 1e-8);
  EXPECT_NEAR(YtY(1, 1), oracle::kMdsEigenvaluesL1[1], 1e-8);
  EXPECT_NEAR(YtY(0, 1), 0.0, 1e-8);
}

// cMDS is equivariant under scaling D: coordinates scale by s, eigenvalues by s^2, the negative
// mass not at all, also where the squared distances would underflow (1e-160) or overflow (1e160).
TEST(ClassicalMds, ScalesWithTheDistancesAtAnyMagnitude) {
  const RowMatrix D = testana::l1_oracle_matrix();
  const ClassicalMds ref = classical_mds(D, 2);
  for (const double s : {1e-160, 1e-20, 1e20, 1e150}) {
    const ClassicalMds m = classical_mds(D * s, 2);
    EXPECT_LT((m.coordinates / s - ref.coordinates).cwiseAbs().maxCoeff(), 1e-12) << s;
    if (s * s > 1e-300)  // else the eigenvalues themselves are subnormal
      for (int e = 0; e < 14; ++e) EXPECT_NEAR(m.eigenvalues[e] / (s * s), ref.eigenvalues[e], 1e-10) << s << " " << e;
    EXPECT_NEAR(m.negative_mass, ref.negative_mass, 1e-14) << s;
  }
}

TEST(ClassicalMds, RejectsBadInput) {
  const RowMatrix D = testana::euclidean_oracle_matrix();
  EXPECT_THROW(classical_mds(D, 0), InvalidArgument);
  EXPECT_THROW(classical_mds(D, 15), InvalidArgument);
  EXPECT_THROW(classical_mds(RowMatrix::Zero(2, 3), 1), InvalidArgument);
  RowMatrix bad = D;
  bad(3, 2) = std::nan("");
  EXPECT_THROW(classical_mds(bad, 2), InvalidArgument);
}
