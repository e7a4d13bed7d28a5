#pragma once
/// \file classical_mds.hpp
/// Classical multidimensional scaling (thesis 5.3-5.6): G = -1/2 H D^2 H with H = I - 11^T/n
/// (5.4), eigendecomposition G = U Sigma U^T (5.5, Eigen::SelfAdjointEigenSolver), eigenvalues in
/// descending order, Y = U_d Sigma_d^{1/2} (5.6).
///
/// A non-Euclidean D gives negative eigenvalues; `most_negative_eigenvalue` (min(0, lambda_min))
/// and `negative_mass` = sum |lambda < 0| / sum |lambda| measure how far from Euclidean D is.
/// A selected eigenvalue <= 0 contributes a zero coordinate column. Each eigenvector's sign is
/// fixed so that its entry of largest absolute value is positive (the first such on ties).
#include "core/types.hpp"

namespace lieshape::analysis {

struct ClassicalMds {
  /// n x d configuration Y (5.6).
  RowMatrix coordinates;
  /// All n eigenvalues of G, descending.
  VectorXd eigenvalues;
  double most_negative_eigenvalue = 0.0;
  double negative_mass = 0.0;
};

/// Throws InvalidArgument for a D that validate_distance_matrix rejects or d outside [1, n].
ClassicalMds classical_mds(const RowMatrix& D, int dimensions);

}  // namespace lieshape::analysis
