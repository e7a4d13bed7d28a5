#include "shape/elastic_pca.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/user_text.hpp"

namespace lieshape::shape {

namespace {
// ||R^T R - I|| above which a mode's sample is not a rotation (inverse_srvt composes exponentials,
// which stay orthogonal to about 1e-15 per sample at any reasonable step).
constexpr double kModeRotationTolerance = 1e-6;
}  // namespace

ElasticPca elastic_pca(const ElasticMean& mean, const ElasticPcaOptions& options) {
  const auto& members = mean.alignment.curves;
  const int n = static_cast<int>(members.size());
  if (n < 2) throw InvalidArgument("elastic PCA needs at least 2 curves, got " + std::to_string(n));
  if (options.components < 0) throw InvalidArgument("elastic PCA: components must be >= 0");
  if (options.mode_components < 0) throw InvalidArgument("elastic PCA: mode_components must be >= 0");
  for (double t : options.steps)
    if (!std::isfinite(t)) throw InvalidArgument("elastic PCA: mode steps must be finite");

  const VectorXd& grid = mean.alignment.grid;
  const Eigen::Index segments = grid.size() - 1;
  const Eigen::Index dim = members.front().q.q.cols();
  const VectorXd sqrt_ds = (grid.tail(segments) - grid.head(segments)).cwiseSqrt();

  // Rows: sqrt(ds_k)-weighted, flattened v_i = q_i - q_mu (the tangent vectors at the mean
  // returned, the SRVT space being flat), so that Euclidean products are L2 products.
  const RowMatrix& qbar = mean.q.q;
  if (mean.q.grid.size() != grid.size() || mean.q.grid != grid)
    throw InvalidArgument("elastic PCA: the mean's SRVT is not on its alignment's grid");
  Eigen::MatrixXd V(n, segments * dim);
  for (int i = 0; i < n; ++i) {
    const RowMatrix w = sqrt_ds.asDiagonal() * (members[static_cast<std::size_t>(i)].q.q - qbar);
    V.row(i) = Eigen::Map<const Eigen::RowVectorXd>(w.data(), w.size());
  }
  const Eigen::MatrixXd gram = V * V.transpose() / static_cast<double>(n - 1);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(gram);
  // Eigen sorts ascending; the covariance's nonzero eigenvalues are the Gram matrix's.
  const VectorXd values = eig.eigenvalues().reverse().cwiseMax(0.0);
  const Eigen::MatrixXd vectors = eig.eigenvectors().rowwise().reverse();
  const double total = values.sum();
  // A variance at the rounding noise of the SRVTs is no component: below 1e-14 of the total, or
  // below (1e-10 ||q_mu||)^2 -- identical inputs give variances of ~1e-33 that would otherwise
  // "explain" 100% of a total that is itself noise.
  double q_norm2 = 0.0;
  for (Eigen::Index k = 0; k < segments; ++k) q_norm2 += (grid[k + 1] - grid[k]) * qbar.row(k).squaredNorm();
  const double floor = std::max({1e-14 * total, 1e-20 * q_norm2, 1e-300});
  int available = 0;
  while (available < n && values[available] > floor) ++available;
  const int K = options.components == 0 ? available : std::min(options.components, available);

  ElasticPca out;
  out.grid = grid;
  out.variance = values.head(K);
  out.total_variance = total;
  out.explained = total > 0.0 ? VectorXd(out.variance / total) : VectorXd::Zero(K);
  out.scores = RowMatrix(n, K);
  out.centre = srvt::Srvt{mean.q.group, grid, qbar, mean.q.options};
  for (int k = 0; k < K; ++k) {
    // u = V^T a / ||V^T a||; ||V^T a||^2 = (n-1) lambda for a unit eigenvector a.
    Eigen::RowVectorXd u = (V.transpose() * vectors.col(k)).transpose();
    u /= u.norm();
    Eigen::Index largest = 0;
    u.cwiseAbs().maxCoeff(&largest);
    if (u[largest] < 0) u = -u;
    out.scores.col(k) = V * u.transpose();
    RowMatrix component = Eigen::Map<const RowMatrix>(u.data(), segments, dim);
    component = sqrt_ds.cwiseInverse().asDiagonal() * component;
    out.components.push_back(srvt::Srvt{mean.q.group, grid, std::move(component), mean.q.options});
  }
  const int modes = std::min(options.mode_components, K);
  for (int k = 0; k < modes; ++k) {
    const double sigma = std::sqrt(out.variance[k]);
    for (double t : options.steps) {
      const srvt::Srvt q{mean.q.group, grid, qbar + t * sigma * out.components[static_cast<std::size_t>(k)].q,
                         mean.q.options};
      curve::DiscreteCurve mode = srvt::inverse_srvt(q, mean.start);
      // A step far outside the data (e.g. 1e20 sigma) integrates to rotations that are not
      // rotations any more (NaN or not orthogonal): refuse it rather than write them.
      for (const lie::ProductElement& p : mode.points())
        if (!p.problem(kModeRotationTolerance).empty())
          throw InvalidArgument("elastic PCA: the mode of component " + std::to_string(k + 1) + " at " + format_number(t) +
                                " sigma does not give a curve of rotations (" + p.problem(kModeRotationTolerance) +
                                "): the step is too far from the mean; steps are multiples of sigma, e.g. -2,-1,0,1,2");
      out.modes.push_back({k, t, std::move(mode)});
    }
  }
  return out;
}

}  // namespace lieshape::shape
