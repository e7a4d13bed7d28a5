#pragma once
/// \file cosine_distance.hpp
/// Cosine distances between the rows of a matrix, thesis (5.1):
/// d(v1, v2) = 1 - v1.v2 / (||v1|| ||v2||), as sklearn.metrics.pairwise.cosine_distances computes
/// it (clipped to [0, 2], exact zeros on the diagonal).
#include "core/types.hpp"

namespace lieshape::analysis {

/// A zero row has no direction. As sklearn (which normalises it to the zero vector), its cosine
/// similarity to every row is 0: distance 1 to every other row, 0 to itself. A row is zero when
/// its norm is at most kZeroRowTolerance times the largest row norm: a point at the centre of
/// the PCA scores gets scores of rounding size (1e-17 beside 1), whose direction is noise and
/// would put it at 0 from one side and 2 from the other.
inline constexpr double kZeroRowTolerance = 1e-12;

/// Throws InvalidArgument for non-finite entries.
RowMatrix cosine_distance_matrix(const RowMatrix& rows);

}  // namespace lieshape::analysis
