#pragma once
/// \file standard_scaler.hpp
/// Column standardisation with sklearn.preprocessing.StandardScaler semantics (the first step of
/// the thesis's "PCA" post-processing, 5.3.1): x' = (x - mean) / std per column, std the
/// population standard deviation (ddof = 0); a constant column (variance var <= n eps var +
/// (n eps mean)^2: sklearn's _is_constant_feature, constant up to the rounding of its own mean and
/// variance, and so independent of the data's scale) is only centred: sklearn then uses the scale 1.
#include "core/types.hpp"

namespace lieshape::analysis {

struct StandardScaling {
  RowMatrix scaled;
  VectorXd mean;
  /// The divisor used per column (1 where the std is 0, as in sklearn's `scale_`).
  VectorXd scale;
};

/// Throws InvalidArgument for an empty matrix or non-finite entries.
StandardScaling standard_scale(const RowMatrix& X);

}  // namespace lieshape::analysis
