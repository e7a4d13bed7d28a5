#include "signature/path_signature.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/user_text.hpp"

namespace lieshape::signature {

void require_finite(const RowMatrix& m, const char* what) {
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c)
      if (!std::isfinite(m(r, c)))
        throw InvalidArgument(std::string(what) + ": entry at row " + std::to_string(r) +
                              ", column " + std::to_string(c) + " is not finite");
}

namespace {
// Chen's products of finite increments can still overflow (|x|^L / L! beyond 1.8e308).
// `largest()` gives the largest increment coordinate for the message (computed only then).
template <typename Largest>
void require_finite_signature(const TruncatedTensor& S, Largest largest) {
  if (S.coefficients().allFinite()) return;
  throw InvalidArgument("the signature at level " + std::to_string(S.shape().level()) +
                        " overflows a double: the path moves too far (an increment of " + format_number(largest()) +
                        " in one coordinate); rescale the path");
}
}  // namespace

TruncatedTensor increments_signature(const RowMatrix& increments, int dim, int level,
                                     std::size_t max_coefficients) {
  const TensorShape shape(dim, level, max_coefficients);
  if (increments.rows() > 0 && increments.cols() != dim)
    throw DimensionMismatch("path increments have " + std::to_string(increments.cols()) +
                            " columns, expected dimension " + std::to_string(dim));
  require_finite(increments, "path increments");
  TruncatedTensor S = TruncatedTensor::unit(shape);
  for (Eigen::Index k = 0; k < increments.rows(); ++k)
    multiply_by_segment_exp(S, increments.row(k).transpose());  // Chen (4.8)-(4.9)
  require_finite_signature(S, [&] { return increments.cwiseAbs().maxCoeff(); });
  return S;
}

TruncatedTensor path_signature(const RowMatrix& points, int level, std::size_t max_coefficients) {
  if (points.rows() == 0 || points.cols() == 0)
    throw InvalidArgument("path has no points (" + std::to_string(points.rows()) + " rows, " +
                          std::to_string(points.cols()) + " columns)");
  const TensorShape shape(static_cast<int>(points.cols()), level, max_coefficients);
  require_finite(points, "path points");
  TruncatedTensor S = TruncatedTensor::unit(shape);
  for (Eigen::Index k = 0; k + 1 < points.rows(); ++k)
    multiply_by_segment_exp(S, (points.row(k + 1) - points.row(k)).transpose());
  require_finite_signature(S, [&] {
    return (points.bottomRows(points.rows() - 1) - points.topRows(points.rows() - 1)).cwiseAbs().maxCoeff();
  });
  return S;
}

}  // namespace lieshape::signature
