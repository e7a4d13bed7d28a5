#include "analysis/pca_cosine.hpp"

#include "analysis/cosine_distance.hpp"
#include "analysis/distance_matrix.hpp"
#include "analysis/pca.hpp"
#include "analysis/standard_scaler.hpp"

namespace lieshape::analysis {

RowMatrix pca_cosine_distances(const RowMatrix& D, int k) {
  validate_distance_matrix(D, "pca_cosine_distances");
  if (k < 1 || k > D.rows())
    throw InvalidArgument("PCA-cosine distances: PCA component count " + std::to_string(k) +
                          " must be in [1, " + std::to_string(D.rows()) + "]");
  return cosine_distance_matrix(pca(standard_scale(D).scaled, k).scores);
}

RowMatrix pca_cosine_distances_fitted_on(const RowMatrix& D, int k, const std::vector<int>& fit) {
  validate_distance_matrix(D, "pca_cosine_distances_fitted_on");
  const auto n = D.rows();
  const auto m = static_cast<Eigen::Index>(fit.size());
  std::vector<bool> seen(static_cast<size_t>(n), false);
  for (int i : fit) {
    if (i < 0 || i >= n || seen[static_cast<size_t>(i)])
      throw InvalidArgument("pca_cosine_distances_fitted_on: fit index " + std::to_string(i) +
                            " is outside [0, " + std::to_string(n) + ") or repeated");
    seen[static_cast<size_t>(i)] = true;
  }
  if (k < 1 || k > m)
    throw InvalidArgument("pca_cosine_distances_fitted_on: PCA component count " + std::to_string(k) +
                          " must be in [1, " + std::to_string(m) + "]");
  RowMatrix X(n, m);  // every object's distances to the fit objects
  for (Eigen::Index c = 0; c < m; ++c) X.col(c) = D.col(fit[static_cast<size_t>(c)]);
  RowMatrix train(m, m);
  for (Eigen::Index r = 0; r < m; ++r) train.row(r) = X.row(fit[static_cast<size_t>(r)]);
  const StandardScaling scaling = standard_scale(train);
  const PcaResult p = pca(scaling.scaled, k);
  RowMatrix Z = X;
  for (Eigen::Index r = 0; r < n; ++r)
    Z.row(r) = (X.row(r) - scaling.mean.transpose()).cwiseQuotient(scaling.scale.transpose()) - p.mean.transpose();
  return cosine_distance_matrix(Z * p.components.transpose());
}

}  // namespace lieshape::analysis
