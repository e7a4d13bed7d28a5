#include "analysis/combined_distance.hpp"

#include "analysis/distance_matrix.hpp"

namespace lieshape::analysis {

RowMatrix mean_scaled_sum(const RowMatrix& A, const RowMatrix& B, double w) {
  validate_distance_matrix(A, "mean_scaled_sum (first matrix)");
  validate_distance_matrix(B, "mean_scaled_sum (second matrix)");
  if (A.rows() != B.rows() || A.rows() < 2)
    throw InvalidArgument("mean_scaled_sum: matrices of sizes " + std::to_string(A.rows()) + " and " +
                          std::to_string(B.rows()) + " (expected equal sizes >= 2)");
  if (!(w >= 0.0 && w <= 1.0)) throw InvalidArgument("mean_scaled_sum: weight " + std::to_string(w) + " not in [0, 1]");
  const double pairs = static_cast<double>(A.rows() * (A.rows() - 1));
  const double ma = A.sum() / pairs, mb = B.sum() / pairs;
  if (!(ma > 0.0) || !(mb > 0.0)) throw InvalidArgument("mean_scaled_sum: a matrix has only zero distances");
  return (w / ma) * A + ((1.0 - w) / mb) * B;
}

}  // namespace lieshape::analysis
