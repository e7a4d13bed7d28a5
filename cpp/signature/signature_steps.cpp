#include "signature/signature_steps.hpp"

#include <string>

#include "core/error.hpp"
#include "signature/log_signature.hpp"
#include "signature/path_signature.hpp"

namespace lieshape::signature {

SignatureSteps signature_steps(const RowMatrix& points, int level) {
  if (points.rows() < 2 || points.cols() < 1)
    throw InvalidArgument("a path needs at least 2 points of dimension >= 1, got " + std::to_string(points.rows()) +
                          " points");
  if (points.rows() > kMaxStepPoints)
    throw InvalidArgument("the step-by-step signature is for short paths: at most " + std::to_string(kMaxStepPoints) +
                          " points, got " + std::to_string(points.rows()));
  require_finite(points, "path");
  const TensorShape shape(static_cast<int>(points.cols()), level, kMaxStepCoefficients);
  SignatureSteps s(shape);
  s.dim = shape.dim();
  s.level = shape.level();
  s.increments = points.bottomRows(points.rows() - 1) - points.topRows(points.rows() - 1);
  TruncatedTensor S = TruncatedTensor::unit(shape);
  for (Eigen::Index k = 0; k < s.increments.rows(); ++k) {
    const VectorXd delta = s.increments.row(k).transpose();
    s.segments.push_back(tensor_exp(TruncatedTensor::from_vector(shape, delta)));  // (4.7)
    multiply_by_segment_exp(S, delta);                                              // (4.8)
    s.partial.push_back(S);
  }
  s.log = tensor_log(S);  // (4.19)
  s.lyndon = log_signature_of_signature(S);
  return s;
}

}  // namespace lieshape::signature
