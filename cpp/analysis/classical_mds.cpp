#include "analysis/classical_mds.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <string>

#include "analysis/distance_matrix.hpp"
#include "core/error.hpp"

namespace lieshape::analysis {

ClassicalMds classical_mds(const RowMatrix& D, int dimensions) {
  validate_distance_matrix(D, "classical_mds");
  const Eigen::Index n = D.rows();
  if (dimensions < 1 || dimensions > n)
    throw InvalidArgument("MDS: dimension " + std::to_string(dimensions) + " must be in [1, n = " +
                          std::to_string(n) + "]");
  // In units of the largest distance, so that the squares neither underflow nor overflow; the
  // eigenvalues scale back by unit^2, the coordinates by unit.
  const double largest = D.maxCoeff();
  const double unit = largest > 0.0 ? largest : 1.0;
  // G = -1/2 H D^2 H (5.4): double centring of the squared distances.
  Eigen::MatrixXd sq = (D / unit).cwiseAbs2();
  const VectorXd row_mean = sq.rowwise().mean();
  const VectorXd col_mean = sq.colwise().mean().transpose();
  const double mean = sq.mean();
  Eigen::MatrixXd G(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) G(i, j) = -0.5 * (sq(i, j) - row_mean[i] - col_mean[j] + mean);
  G = 0.5 * (G + G.transpose());  // exact symmetry for the solver

  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(G);  // ascending eigenvalues (5.5)
  if (eig.info() != Eigen::Success) throw InvalidArgument("MDS: eigendecomposition failed");
  ClassicalMds r;
  r.eigenvalues = eig.eigenvalues().reverse();
  r.coordinates.resize(n, dimensions);
  for (int c = 0; c < dimensions; ++c) {
    VectorXd u = eig.eigenvectors().col(n - 1 - c);
    Eigen::Index arg = 0;
    u.cwiseAbs().maxCoeff(&arg);
    if (u[arg] < 0.0) u = -u;
    r.coordinates.col(c) = u * (std::sqrt(std::max(r.eigenvalues[c], 0.0)) * unit);
  }
  const double total = r.eigenvalues.cwiseAbs().sum();
  double negative = 0.0;
  for (Eigen::Index i = 0; i < n; ++i)
    if (r.eigenvalues[i] < 0.0) negative -= r.eigenvalues[i];
  r.negative_mass = total > 0.0 ? negative / total : 0.0;
  r.eigenvalues *= unit * unit;
  r.most_negative_eigenvalue = std::min(0.0, r.eigenvalues.minCoeff());
  return r;
}

}  // namespace lieshape::analysis
