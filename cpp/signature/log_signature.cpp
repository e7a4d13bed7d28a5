#include "signature/log_signature.hpp"

#include "core/error.hpp"

namespace lieshape::signature {

VectorXd log_signature_of_signature(const TruncatedTensor& S) {
  const auto basis = LyndonBasis::cached(S.shape().dim(), S.shape().level());
  VectorXd coordinates = basis->coordinates(tensor_log(S));
  // The series of log S (4.19) can overflow where S did not.
  if (!coordinates.allFinite())
    throw InvalidArgument("the log-signature at level " + std::to_string(S.shape().level()) +
                          " overflows a double: the path moves too far; rescale the path");
  return coordinates;
}

VectorXd log_signature(const RowMatrix& points, int level) {
  return log_signature_of_signature(path_signature(points, level));
}

VectorXd increments_log_signature(const RowMatrix& increments, int dim, int level) {
  return log_signature_of_signature(increments_signature(increments, dim, level));
}

}  // namespace lieshape::signature
