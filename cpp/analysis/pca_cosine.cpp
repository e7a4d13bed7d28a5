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

}  // namespace lieshape::analysis
