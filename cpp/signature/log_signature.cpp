#include "signature/log_signature.hpp"

namespace lieshape::signature {

VectorXd log_signature_of_signature(const TruncatedTensor& S) {
  const auto basis = LyndonBasis::cached(S.shape().dim(), S.shape().level());
  return basis->coordinates(tensor_log(S));
}

VectorXd log_signature(const RowMatrix& points, int level) {
  return log_signature_of_signature(path_signature(points, level));
}

VectorXd increments_log_signature(const RowMatrix& increments, int dim, int level) {
  return log_signature_of_signature(increments_signature(increments, dim, level));
}

}  // namespace lieshape::signature
