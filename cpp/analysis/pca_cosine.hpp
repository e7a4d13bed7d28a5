#pragma once
/// \file pca_cosine.hpp
/// The thesis's "PCA" post-processing of a distance matrix (5.3.1, and what its code did, see
/// ../shared/reference/README.md): each row of D is a sample; StandardScaler -> PCA(k) ->
/// cosine distances (5.1) between the k-dimensional score rows.
#include <vector>

#include "core/types.hpp"

namespace lieshape::analysis {

/// Throws InvalidArgument for k < 1 or k > n, and for a D that validate_distance_matrix rejects.
RowMatrix pca_cosine_distances(const RowMatrix& D, int k);

/// The same post-processing fitted on the objects `fit` only, for scoring the others out of
/// sample: each object's sample is its row of distances to the `fit` objects; StandardScaler and
/// PCA(k) are fitted on the `fit` rows and applied to every row; the result is the n x n cosine
/// matrix of all objects. With `fit` = all objects (in order) it equals pca_cosine_distances.
/// Throws InvalidArgument for an index outside [0, n), a repeated index, or k outside [1, |fit|].
RowMatrix pca_cosine_distances_fitted_on(const RowMatrix& D, int k, const std::vector<int>& fit);

}  // namespace lieshape::analysis
