#pragma once
/// \file pca_cosine.hpp
/// The thesis's "PCA" post-processing of a distance matrix (5.3.1, and what its code did, see
/// ../shared/reference/README.md): each row of D is a sample; StandardScaler -> PCA(k) ->
/// cosine distances (5.1) between the k-dimensional score rows.
#include "core/types.hpp"

namespace lieshape::analysis {

/// Throws InvalidArgument for k < 1 or k > n, and for a D that validate_distance_matrix rejects.
RowMatrix pca_cosine_distances(const RowMatrix& D, int k);

}  // namespace lieshape::analysis
