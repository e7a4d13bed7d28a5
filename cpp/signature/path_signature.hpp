#pragma once
/// \file path_signature.hpp
/// Signatures of piecewise-linear paths in R^d (thesis 4.2-4.9).
///
/// A path is given by its points x_0, ..., x_N (one per row) and is linear between them; its
/// signature is exp(x_1 - x_0) (x) ... (x) exp(x_N - x_{N-1}) by (4.7) and Chen's identity (4.8),
/// i.e. (4.9). Equivalently it can be given by its increments (one per row). A path with a single
/// point (no increments) has signature 1. The result is a TruncatedTensor (tensor_algebra.hpp);
/// `without_unit()` gives iisignature's `sig` layout.
#include "core/types.hpp"
#include "signature/tensor_algebra.hpp"

namespace lieshape::signature {

/// Signature truncated at `level` of the piecewise-linear path through the rows of `points`.
/// Throws InvalidArgument for an empty path (no rows or no columns), a non-finite entry (naming
/// its row and column) or level < 1; ResourceLimit if the tensor algebra is too large.
TruncatedTensor path_signature(const RowMatrix& points, int level,
                               std::size_t max_coefficients = kDefaultMaxTensorCoefficients);

/// Signature of the path whose consecutive increments are the rows of `increments` (which may
/// have zero rows: signature 1); `dim` is required so that an empty increment list has a shape.
TruncatedTensor increments_signature(const RowMatrix& increments, int dim, int level,
                                     std::size_t max_coefficients = kDefaultMaxTensorCoefficients);

/// Throws InvalidArgument naming `what`, the row and the column of the first non-finite entry.
void require_finite(const RowMatrix& m, const char* what);

}  // namespace lieshape::signature
