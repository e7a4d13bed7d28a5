#include "analysis/standard_scaler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"

namespace lieshape::analysis {

StandardScaling standard_scale(const RowMatrix& X) {
  if (X.rows() == 0 || X.cols() == 0) throw InvalidArgument("standardising features: empty matrix");
  if (!X.allFinite()) throw InvalidArgument("standardising features: matrix has non-finite entries");
  StandardScaling s;
  s.mean = X.colwise().mean().transpose();
  s.scaled = X.rowwise() - s.mean.transpose();
  s.scale.resize(X.cols());
  const double n = static_cast<double>(X.rows());
  for (Eigen::Index c = 0; c < X.cols(); ++c) {
    // In units of the column's largest |x|, so that squares neither underflow nor overflow.
    const double unit = X.col(c).cwiseAbs().maxCoeff();
    const double var = unit > 0.0 ? (s.scaled.col(c) / unit).squaredNorm() / n : 0.0;
    // A constant column keeps scale 1: sklearn's test (_is_constant_feature), var within the
    // rounding of its own computation, n eps var + (n eps mean)^2. It is relative, so a column of
    // values around 1e-15 is not taken for a constant one.
    constexpr double eps = std::numeric_limits<double>::epsilon();
    const double mean_term = unit > 0.0 ? n * eps * s.mean[c] / unit : 0.0;
    const bool constant = var <= n * eps * var + mean_term * mean_term;
    const double scale = constant ? 1.0 : unit * std::sqrt(var);
    s.scale[c] = scale;
    s.scaled.col(c) /= scale;
  }
  return s;
}

}  // namespace lieshape::analysis
