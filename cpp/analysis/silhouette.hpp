#pragma once
/// \file silhouette.hpp
/// Silhouette scores (Rousseeuw 1987, thesis 5.7) on a precomputed distance matrix, with the
/// semantics of sklearn.metrics.silhouette_samples / silhouette_score(metric='precomputed'):
/// a(i) = mean distance to the other members of i's cluster, b(i) = smallest mean distance to
/// the members of another cluster, s(i) = (b - a) / max(a, b), s(i) = 0 for a singleton cluster
/// (and where max(a, b) = 0). The score is the mean of s(i) over all points.
#include <vector>

#include "core/types.hpp"

namespace lieshape::analysis {

/// s(i) per point. Labels are arbitrary integers. Throws InvalidArgument for a label count other
/// than n, fewer than 2 or more than n - 1 distinct labels (as sklearn), or a D that
/// validate_distance_matrix rejects.
VectorXd silhouette_samples(const RowMatrix& D, const std::vector<int>& labels);

/// Mean of silhouette_samples.
double silhouette_score(const RowMatrix& D, const std::vector<int>& labels);

}  // namespace lieshape::analysis
