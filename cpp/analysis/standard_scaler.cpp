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
    const double sd = std::sqrt(s.scaled.col(c).squaredNorm() / n);
    // sklearn (_handle_zeros_in_scale) also treats a std below 10 eps * |mean| as constant.
    const double scale = sd < 10.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(s.mean[c])) ? 1.0 : sd;
    s.scale[c] = scale;
    s.scaled.col(c) /= scale;
  }
  return s;
}

}  // namespace lieshape::analysis
