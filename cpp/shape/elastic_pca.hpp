#pragma once
/// \file elastic_pca.hpp
/// Elastic (tangent) PCA at the elastic mean (Srivastava & Klassen 2016, sec. 9.5; fdasrsf's
/// curve_pca): principal components of the aligned SRVTs q_i = R(c_i o phi_i) of an ElasticMean's
/// multiple alignment, in the L2 inner product of piecewise-constant SRVTs.
///
/// Conventions (tested in tests/cpp/test_shape_pca.cpp):
///  - Centre: the SRVT q_mu of the mean returned (ElasticMean::q), so that the mode at 0 sigma is
///    the mean curve (the average qbar = (1/n) sum q_i, used before, is the next, possibly
///    rejected, candidate of the iteration, not the mean).
///  - Tangent vectors v_i = q_i - q_mu (Srivastava & Klassen 2016, 9.5); covariance K = (1/(n-1))
///    sum v_i v_i^T, so the total variance is n/(n-1) F(mu) for the mean; in the L2 inner
///    product <a, b> = sum_k (s_{k+1} - s_k) <a_k, b_k>; computed from the n x n Gram matrix, so
///    the cost is O(n^2 N d), not O((N d)^2).
///  - Component u_k: unit L2 norm, sign chosen so that its largest-magnitude entry is positive;
///    variance lambda_k (eigenvalue of K), sigma_k = sqrt(lambda_k); score_ik = <v_i, u_k>.
///  - Components: up to n (v_i are not centred: their average qbar - q_mu is small, not 0); a
///    variance below 1e-14 of the total or (1e-10 ||q_mu||)^2 is rounding noise, not a component.
///  - Mode curves: inverse SRVT (3.10-3.14) of q_mu + t sigma_k u_k from the mean's start point,
///    on the mean's grid, for each requested t (in units of sigma).
#include <vector>

#include "shape/elastic_mean.hpp"

namespace lieshape::shape {

struct ElasticPcaOptions {
  /// Number of components to keep (at most n; 0 = all above the noise floor).
  int components = 3;
  /// Multiples of sigma at which to build mode curves.
  std::vector<double> steps{-2.0, -1.0, 0.0, 1.0, 2.0};
  /// Build mode curves for the first `mode_components` components (<= components).
  int mode_components = 3;
};

struct ModeCurve {
  int component;  ///< zero-based
  double step;    ///< t: the curve is at q_mu + t sigma u
  curve::DiscreteCurve curve;
};

struct ElasticPca {
  VectorXd grid;
  /// lambda_k, and lambda_k / sum of all eigenvalues (the total variance).
  VectorXd variance, explained;
  double total_variance = 0.0;
  /// n x K scores.
  RowMatrix scores;
  /// The components as SRVTs on the grid (K entries) and the centre q_mu.
  std::vector<srvt::Srvt> components;
  srvt::Srvt centre;
  std::vector<ModeCurve> modes;
};

/// Tangent PCA of `mean`'s aligned SRVTs. Throws InvalidArgument for fewer than 2 curves or bad
/// options.
ElasticPca elastic_pca(const ElasticMean& mean, const ElasticPcaOptions& options = {});

}  // namespace lieshape::shape
