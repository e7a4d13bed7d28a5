#include "analysis/pca.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <string>

#include "core/error.hpp"

namespace lieshape::analysis {

PcaResult pca(const RowMatrix& X, int k) {
  const Eigen::Index n = X.rows(), p = X.cols();
  if (n == 0 || p == 0) throw InvalidArgument("pca: empty matrix");
  if (k < 1) throw InvalidArgument("pca: component count " + std::to_string(k) + " < 1");
  if (k > std::min(n, p))
    throw InvalidArgument("pca: component count " + std::to_string(k) + " exceeds min(samples, features) = " +
                          std::to_string(std::min(n, p)));
  if (!X.allFinite()) throw InvalidArgument("pca: matrix has non-finite entries");

  PcaResult r;
  r.mean = X.colwise().mean().transpose();
  const Eigen::MatrixXd centred = X.rowwise() - r.mean.transpose();
  Eigen::BDCSVD<Eigen::MatrixXd> svd(centred, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::MatrixXd V = svd.matrixV().leftCols(k);  // p x k, columns = axes
  r.components = V.transpose();
  for (int c = 0; c < k; ++c) {
    Eigen::Index arg = 0;
    r.components.row(c).cwiseAbs().maxCoeff(&arg);
    if (r.components(c, arg) < 0.0) r.components.row(c) *= -1.0;
  }
  r.scores = centred * r.components.transpose();
  const VectorXd s = svd.singularValues().head(k);
  r.explained_variance = s.cwiseAbs2() / std::max<double>(1.0, static_cast<double>(n - 1));
  return r;
}

}  // namespace lieshape::analysis
