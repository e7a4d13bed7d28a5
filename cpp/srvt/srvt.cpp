#include "srvt/srvt.hpp"

#include <cmath>

#include "core/error.hpp"

namespace lieshape::srvt {

namespace {
// Scales `block` to block / sqrt(||block||) in place (3.8).
template <typename Block>
void normalise(Block&& block, double zero_tolerance) {
  const double root = std::sqrt(block.norm());
  if (root > zero_tolerance) block /= root;
}
// Scales `block` to block * ||block|| in place (inverse of normalise for untouched blocks).
template <typename Block>
void denormalise(Block&& block, double zero_tolerance) {
  const double norm = block.norm();
  if (norm > zero_tolerance) block *= norm;
}
}  // namespace

Srvt srvt_from_velocities(const ProductGroup& group, const VectorXd& grid, const RowMatrix& eta,
                          const SrvtOptions& options) {
  options.metric.validate();
  if (!(options.zero_tolerance >= 0.0 && options.zero_tolerance < 1.0))
    throw InvalidArgument("SRVT zero_tolerance must be in [0, 1), got " +
                          std::to_string(options.zero_tolerance));
  if (eta.rows() != grid.size() - 1 || eta.cols() != group.dim())
    throw DimensionMismatch("SRVT input is " + std::to_string(eta.rows()) + "x" +
                            std::to_string(eta.cols()) + ", expected " +
                            std::to_string(grid.size() - 1) + "x" + std::to_string(group.dim()));
  if (!eta.allFinite()) throw InvalidArgument("SRVT input has a non-finite velocity");
  Srvt out{group, grid, eta, options};
  options.metric.apply(group, out.q);
  const int d = group.factor_dim();
  for (Eigen::Index k = 0; k < out.q.rows(); ++k) {
    if (options.normalization == SrvtNormalization::Product) {
      normalise(out.q.row(k), options.zero_tolerance);
    } else {
      for (int i = 0; i < group.factors; ++i)
        normalise(out.q.row(k).segment(d * i, d), options.zero_tolerance);
    }
  }
  return out;
}

Srvt srvt(const DiscreteCurve& c, const SrvtOptions& options) {
  return srvt_from_velocities(c.group(), c.grid(), curve::right_log_derivative(c), options);
}

RowMatrix velocities_from_srvt(const Srvt& q) {
  RowMatrix eta = q.q;
  const int d = q.group.factor_dim();
  // A scaled block has ||q|| = sqrt||eta|| > tol; an unscaled one ||q|| = ||eta|| <= tol^2 < tol.
  const double tol = q.options.zero_tolerance;
  for (Eigen::Index k = 0; k < eta.rows(); ++k) {
    if (q.options.normalization == SrvtNormalization::Product) {
      denormalise(eta.row(k), tol);
    } else {
      for (int i = 0; i < q.group.factors; ++i) denormalise(eta.row(k).segment(d * i, d), tol);
    }
  }
  q.options.metric.apply(q.group, eta, /*inverse=*/true);
  return eta;
}

DiscreteCurve inverse_srvt(const Srvt& q, const lie::ProductElement& start) {
  if (start.group() != q.group)
    throw DimensionMismatch("inverse SRVT start is in " + start.group().name() + ", expected " +
                            q.group.name());
  const RowMatrix eta = velocities_from_srvt(q);
  std::vector<lie::ProductElement> points;
  points.reserve(static_cast<size_t>(q.grid.size()));
  points.push_back(start);
  for (Eigen::Index k = 0; k < eta.rows(); ++k) {
    const double ds = q.grid[k + 1] - q.grid[k];
    const VectorXd step = ds * eta.row(k).transpose();
    points.push_back(lie::ProductElement::exp(q.group, step) * points.back());  // (3.11)
  }
  return DiscreteCurve::from_trusted(q.group, q.grid, std::move(points));
}

DiscreteCurve inverse_srvt(const Srvt& q) { return inverse_srvt(q, lie::ProductElement(q.group)); }

}  // namespace lieshape::srvt
