#pragma once
/// \file combined_distance.hpp
/// A weighted sum of two distance matrices on a common scale:
/// D = w A / mean(A) + (1 - w) B / mean(B), means over the off-diagonal entries, so that neither
/// method's units decide its share.
#include "core/types.hpp"

namespace lieshape::analysis {

/// Throws InvalidArgument for matrices validate_distance_matrix rejects, different sizes, fewer
/// than two objects, a matrix whose off-diagonal mean is 0, or w outside [0, 1].
RowMatrix mean_scaled_sum(const RowMatrix& A, const RowMatrix& B, double w);

}  // namespace lieshape::analysis
