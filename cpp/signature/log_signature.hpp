#pragma once
/// \file log_signature.hpp
/// Log-signatures in the Lyndon basis (thesis 4.2.3, 4.3), identical to iisignature's
/// `logsig(path, prepare(d, L))` (default method 'S'): log_(x) (4.19) of the truncated signature,
/// expressed in the Lyndon basis (lyndon_basis.hpp), coordinates ordered by level, then
/// lexicographically. Length = Witt's formula (4.29).
#include "core/types.hpp"
#include "signature/lyndon_basis.hpp"
#include "signature/path_signature.hpp"

namespace lieshape::signature {

/// Lyndon coordinates of log_(x)(S) for a group-like S (e.g. a signature, scalar part 1).
/// Uses the cached basis for S's shape.
VectorXd log_signature_of_signature(const TruncatedTensor& S);

/// Log-signature of the piecewise-linear path through the rows of `points` (iisignature.logsig).
/// Errors as path_signature().
VectorXd log_signature(const RowMatrix& points, int level);

/// Log-signature of the path with the given increments (rows; dim columns, possibly no rows).
VectorXd increments_log_signature(const RowMatrix& increments, int dim, int level);

}  // namespace lieshape::signature
