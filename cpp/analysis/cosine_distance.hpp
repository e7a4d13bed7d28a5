#pragma once
/// \file cosine_distance.hpp
/// Cosine distances between the rows of a matrix, thesis (5.1):
/// d(v1, v2) = 1 - v1.v2 / (||v1|| ||v2||), as sklearn.metrics.pairwise.cosine_distances computes
/// it (clipped to [0, 2], exact zeros on the diagonal).
#include "core/types.hpp"

namespace lieshape::analysis {

/// Throws InvalidArgument for non-finite entries or a zero row (whose direction is undefined;
/// the error names the row).
RowMatrix cosine_distance_matrix(const RowMatrix& rows);

}  // namespace lieshape::analysis
