#include "analysis/cosine_distance.hpp"

#include <algorithm>
#include <string>

#include "core/error.hpp"

namespace lieshape::analysis {

RowMatrix cosine_distance_matrix(const RowMatrix& rows) {
  if (!rows.allFinite()) throw InvalidArgument("cosine distances: non-finite entries");
  const Eigen::Index n = rows.rows();
  RowMatrix unit = rows;
  const VectorXd norms = n > 0 ? VectorXd(rows.rowwise().stableNorm()) : VectorXd();
  const double zero = n > 0 ? kZeroRowTolerance * norms.maxCoeff() : 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (norms[i] > zero) unit.row(i) /= norms[i];
    else unit.row(i).setZero();  // similarity 0 to every row (see the header)
  }
  RowMatrix D(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    D(i, i) = 0.0;
    for (Eigen::Index j = i + 1; j < n; ++j) {
      const double d = std::clamp(1.0 - unit.row(i).dot(unit.row(j)), 0.0, 2.0);
      D(i, j) = d;
      D(j, i) = d;
    }
  }
  return D;
}

}  // namespace lieshape::analysis
