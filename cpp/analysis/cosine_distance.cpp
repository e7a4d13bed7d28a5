#include "analysis/cosine_distance.hpp"

#include <algorithm>
#include <string>

#include "core/error.hpp"

namespace lieshape::analysis {

RowMatrix cosine_distance_matrix(const RowMatrix& rows) {
  if (!rows.allFinite()) throw InvalidArgument("cosine distances: non-finite entries");
  const Eigen::Index n = rows.rows();
  RowMatrix unit = rows;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double norm = rows.row(i).norm();
    if (!(norm > 0.0))
      throw InvalidArgument("cosine distances: row " + std::to_string(i) +
                            " is zero, its cosine distance (5.1) is undefined");
    unit.row(i) /= norm;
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
