#include "align/geodesic_lm_alignment.hpp"

#include <unsupported/Eigen/LevenbergMarquardt>
#include <unsupported/Eigen/NumericalDiff>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "core/normal_sampler.hpp"

namespace lieshape::align {

namespace {

constexpr double kTimeStep = 1e-7;  // central difference in t for dr_k/dphi

struct WarpState {
  VectorXd p;      // softmax increments, K
  VectorXd nodes;  // node values, K + 1
};

WarpState warp_state(const VectorXd& theta) {
  const Eigen::Index K = theta.size() + 1;
  VectorXd z(K);
  z[0] = 0.0;
  z.tail(K - 1) = theta;
  const double zmax = z.maxCoeff();
  VectorXd p = (z.array() - zmax).exp();
  p /= p.sum();
  VectorXd y(K + 1);
  y[0] = 0.0;
  for (Eigen::Index m = 0; m < K; ++m) y[m + 1] = y[m] + p[m];
  y[K] = 1.0;  // the sum of p is 1 up to rounding; pin the end exactly
  for (Eigen::Index m = 1; m < K; ++m) y[m] = std::min(y[m], 1.0);
  return {std::move(p), std::move(y)};
}

// Segment a of node grid m/K containing s, and the fraction lambda in [0, 1].
inline void locate(double s, Eigen::Index K, Eigen::Index& a, double& lambda) {
  const double x = s * static_cast<double>(K);
  a = std::min<Eigen::Index>(static_cast<Eigen::Index>(std::floor(x)), K - 1);
  a = std::max<Eigen::Index>(a, 0);
  lambda = std::clamp(x - static_cast<double>(a), 0.0, 1.0);
}

void validate_options(const GeodesicLmOptions& o) {
  if (o.pieces < 1) throw InvalidArgument("LM alignment needs pieces >= 1, got " + std::to_string(o.pieces));
  if (o.pieces > 10000)
    throw ResourceLimit("LM alignment with " + std::to_string(o.pieces) + " pieces is too large (limit 10000)");
  if (o.restarts < 1) throw InvalidArgument("LM alignment needs restarts >= 1, got " + std::to_string(o.restarts));
  if (o.restarts > 10000)
    throw ResourceLimit("LM alignment with " + std::to_string(o.restarts) + " restarts is too many (limit 10000)");
  if (!std::isfinite(o.initial_spread) || o.initial_spread < 0.0)
    throw InvalidArgument("LM initial_spread must be finite and >= 0, got " + format_number(o.initial_spread));
  if (o.max_evaluations < 1)
    throw InvalidArgument("LM max_evaluations must be >= 1, got " + std::to_string(o.max_evaluations));
  if (!std::isfinite(o.tolerance) || !(o.tolerance > 0.0))
    throw InvalidArgument("LM tolerance must be finite and > 0, got " + format_number(o.tolerance));
  o.metric.validate();
}

void check_pair(const curve::DiscreteCurve& g, const curve::DiscreteCurve& h) {
  if (g.group() != h.group())
    throw DimensionMismatch("cannot align a curve in " + g.group().name() + " with one in " + h.group().name());
}

}  // namespace

VectorXd softmax_node_values(const VectorXd& theta) {
  if (!theta.allFinite()) throw InvalidArgument("warp parameters are not finite");
  return warp_state(theta).nodes;
}

VectorXd piecewise_linear_warp(const VectorXd& node_values, const VectorXd& at) {
  const Eigen::Index K = node_values.size() - 1;
  if (K < 1) throw InvalidArgument("a piecewise-linear warp needs at least 2 node values");
  VectorXd out(at.size());
  for (Eigen::Index k = 0; k < at.size(); ++k) {
    if (!(at[k] >= 0.0 && at[k] <= 1.0))
      throw InvalidArgument("warp evaluated at " + std::to_string(at[k]) + " (index " + std::to_string(k) +
                            "), outside [0, 1]");
    Eigen::Index a;
    double lambda;
    locate(at[k], K, a, lambda);
    out[k] = std::clamp(node_values[a] + lambda * (node_values[a + 1] - node_values[a]), 0.0, 1.0);
  }
  return out;
}

GeodesicResidual::GeodesicResidual(const curve::DiscreteCurve& g, const curve::DiscreteCurve& h, int pieces,
                                   const lie::AlgebraMetric& metric)
    : g_(&g), h_(&h), pieces_(pieces), sqrt_weight_(std::sqrt(metric.rotation_weight)) {
  check_pair(g, h);
  metric.validate();
  if (pieces < 1) throw InvalidArgument("LM alignment needs pieces >= 1, got " + std::to_string(pieces));
}

Eigen::VectorXd GeodesicResidual::residual_at(int k, double t) const {
  const lie::ProductElement gk = curve::evaluate(*g_, t);
  Eigen::VectorXd r = (gk.inverse() * h_->point(k)).log();
  const int d = h_->group().factor_dim();
  for (int f = 0; f < h_->group().factors; ++f) r.segment<3>(d * f) *= sqrt_weight_;
  return r;
}

int GeodesicResidual::operator()(const InputType& theta, ValueType& residual) const {
  ++evaluations_;
  const WarpState w = warp_state(theta);
  const VectorXd phi = piecewise_linear_warp(w.nodes, h_->grid());
  const int dim = h_->group().dim();
  residual.resize(values());
  for (int k = 0; k < h_->size(); ++k) residual.segment(static_cast<Eigen::Index>(k) * dim, dim) = residual_at(k, phi[k]);
  return 0;
}

int GeodesicResidual::df(const InputType& theta, JacobianType& jacobian) const {
  const WarpState w = warp_state(theta);
  const Eigen::Index K = pieces_;
  const int dim = h_->group().dim();
  const VectorXd& s = h_->grid();
  jacobian.setZero(values(), inputs());
  for (int k = 0; k < h_->size(); ++k) {
    Eigen::Index a;
    double lambda;
    locate(s[k], K, a, lambda);
    const double phi_k = std::clamp(w.nodes[a] + lambda * w.p[a], 0.0, 1.0);
    // dr_k/dphi by a central difference, one-sided at the ends of [0, 1].
    const double up = std::min(kTimeStep, 1.0 - phi_k), down = std::min(kTimeStep, phi_k);
    if (up + down <= 0.0) continue;
    const Eigen::VectorXd dr = (residual_at(k, phi_k + up) - residual_at(k, phi_k - down)) / (up + down);
    for (Eigen::Index j = 1; j < K; ++j) {
      const double c = j < a ? 1.0 : (j == a ? lambda : 0.0);
      jacobian.block(static_cast<Eigen::Index>(k) * dim, j - 1, dim, 1) = dr * (w.p[j] * (c - phi_k));
    }
  }
  evaluations_ += 2;  // two residual sweeps' worth of curve evaluations
  return 0;
}

double geodesic_interpolation_cost(const curve::DiscreteCurve& g, const curve::DiscreteCurve& h,
                                   const VectorXd& phi_on_h_grid, const lie::AlgebraMetric& metric) {
  check_pair(g, h);
  if (phi_on_h_grid.size() != h.size())
    throw DimensionMismatch("warp has " + std::to_string(phi_on_h_grid.size()) + " values, the curve " +
                            std::to_string(h.size()) + " samples");
  const GeodesicResidual r(g, h, 1, metric);
  double cost = 0.0;
  for (int k = 0; k < h.size(); ++k) {
    if (!(phi_on_h_grid[k] >= 0.0 && phi_on_h_grid[k] <= 1.0))
      throw InvalidArgument("warp value " + std::to_string(k) + " = " + std::to_string(phi_on_h_grid[k]) +
                            " is outside [0, 1]");
    cost += r.residual_at(k, phi_on_h_grid[k]).squaredNorm();  // (3.44)
  }
  return cost;
}

GeodesicLmAlignment align_geodesic_lm(const curve::DiscreteCurve& g, const curve::DiscreteCurve& h,
                                      const GeodesicLmOptions& options) {
  check_pair(g, h);
  validate_options(options);
  GeodesicResidual residual(g, h, options.pieces, options.metric);
  const int n = residual.inputs();
  NormalSampler normal(options.seed);

  GeodesicLmAlignment out;
  out.grid = h.grid();
  out.identity_cost = geodesic_interpolation_cost(g, h, h.grid(), options.metric);
  double best = std::numeric_limits<double>::infinity();
  VectorXd best_theta = VectorXd::Zero(n);
  long evaluations = 0;
  for (int start = 0; start < options.restarts; ++start) {
    VectorXd theta = VectorXd::Zero(n);
    if (start > 0)
      for (int i = 0; i < n; ++i) theta[i] = options.initial_spread * normal.standard();
    if (n > 0) {
      if (options.jacobian == LmJacobian::ChainRule) {
        GeodesicResidual f(residual);
        Eigen::LevenbergMarquardt<GeodesicResidual> lm(f);
        lm.setMaxfev(options.max_evaluations);
        lm.setXtol(options.tolerance);
        lm.setFtol(options.tolerance);
        lm.minimize(theta);
        evaluations += f.evaluations();
      } else {
        Eigen::NumericalDiff<GeodesicResidual, Eigen::Central> f(residual);
        Eigen::LevenbergMarquardt<Eigen::NumericalDiff<GeodesicResidual, Eigen::Central>> lm(f);
        lm.setMaxfev(options.max_evaluations);
        lm.setXtol(options.tolerance);
        lm.setFtol(options.tolerance);
        lm.minimize(theta);
        evaluations += f.evaluations();
      }
    }
    if (!theta.allFinite()) theta.setZero();  // a diverged start falls back to the identity warp
    VectorXd r;
    residual(theta, r);
    const double cost = r.squaredNorm();
    out.start_costs.push_back(cost);
    if (cost < best) {
      best = cost;
      best_theta = theta;
      out.best_start = start;
    }
  }
  out.evaluations = evaluations;
  out.cost = best;
  out.node_values = softmax_node_values(best_theta);
  out.nodes = curve::uniform_grid(options.pieces + 1);
  out.phi = piecewise_linear_warp(out.node_values, h.grid());
  return out;
}

}  // namespace lieshape::align
