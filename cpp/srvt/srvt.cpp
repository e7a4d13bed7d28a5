#include "srvt/srvt.hpp"

#include <cmath>

#include "core/error.hpp"

namespace lieshape::srvt {

namespace {
// Norm of one block (a factor's coordinates, or a whole row) of an unweighted tangent vector.
double block_norm(const ProductGroup& group, const AlgebraMetric& m, const double* v, int factors) {
  const int d = group.factor_dim();
  double sum = 0.0;
  for (int i = 0; i < factors; ++i, v += d) {
    sum += m.rotation_weight * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (d == 6) sum += v[3] * v[3] + v[4] * v[4] + v[5] * v[5];
  }
  return std::sqrt(sum);
}

// Calls f(offset, factors) for each normalisation block of a row.
template <typename F>
void for_each_block(const ProductGroup& group, SrvtNormalization normalization, F&& f) {
  if (normalization == SrvtNormalization::Product) {
    f(0, group.factors);
  } else {
    for (int i = 0; i < group.factors; ++i) f(i * group.factor_dim(), 1);
  }
}
}  // namespace

Srvt srvt_from_velocities(const ProductGroup& group, const VectorXd& grid, const RowMatrix& eta,
                          const SrvtOptions& options) {
  options.metric.validate();
  const AlgebraMetric& norm_metric = options.normalization_metric.value_or(options.metric);
  norm_metric.validate();
  if (!(options.zero_tolerance >= 0.0 && options.zero_tolerance < 1.0))
    throw InvalidArgument("SRVT zero_tolerance must be in [0, 1), got " +
                          format_number(options.zero_tolerance));
  if (eta.rows() != grid.size() - 1 || eta.cols() != group.dim())
    throw DimensionMismatch("SRVT input is " + std::to_string(eta.rows()) + "x" +
                            std::to_string(eta.cols()) + ", expected " +
                            std::to_string(grid.size() - 1) + "x" + std::to_string(group.dim()));
  if (!eta.allFinite()) throw InvalidArgument("SRVT input has a non-finite velocity");
  Srvt out{group, grid, eta, options};
  const int d = group.factor_dim();
  for (Eigen::Index k = 0; k < out.q.rows(); ++k) {
    for_each_block(group, options.normalization, [&](int offset, int factors) {
      const double root = std::sqrt(block_norm(group, norm_metric, &eta(k, offset), factors));
      if (!std::isfinite(root))  // |eta|^2 overflows past ~1.3e154: q would be 0, the distance silently 0
        throw InvalidArgument("the velocity between samples " + std::to_string(k) + " and " + std::to_string(k + 1) +
                              " has a norm beyond the range of a double (above about 1e154), so it has no SRVT; "
                              "rescale the curve");
      if (root > options.zero_tolerance) out.q.row(k).segment(offset, factors * d) /= root;  // (3.8)
    });
  }
  options.metric.apply(group, out.q);
  return out;
}

Srvt srvt_from_logs(const ProductGroup& group, const VectorXd& grid, RowMatrix logs, const SrvtOptions& options) {
  return srvt_from_velocities(group, grid, curve::velocities_from_logs(std::move(logs), grid), options);
}

Srvt srvt(const DiscreteCurve& c, const SrvtOptions& options) {
  return srvt_from_velocities(c.group(), c.grid(), curve::right_log_derivative(c), options);
}

RowMatrix velocities_from_srvt(const Srvt& q) {
  RowMatrix eta = q.q;
  q.options.metric.apply(q.group, eta, /*inverse=*/true);  // u = W^{-1} q
  const AlgebraMetric& norm_metric = q.options.normalization_metric.value_or(q.options.metric);
  const int d = q.group.factor_dim();
  // A scaled block has N(u) = sqrt N(eta) > tol; an unscaled one N(u) = N(eta) <= tol^2 < tol.
  for (Eigen::Index k = 0; k < eta.rows(); ++k) {
    for_each_block(q.group, q.options.normalization, [&](int offset, int factors) {
      const double n = block_norm(q.group, norm_metric, &eta(k, offset), factors);
      if (n > q.options.zero_tolerance) eta.row(k).segment(offset, factors * d) *= n;
    });
  }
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
