#include "synthetic/body_velocity_ode.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "core/error.hpp"

namespace lieshape::synthetic {

namespace {

constexpr double kMaxSteps = 1e8;

Eigen::VectorXd eval_velocity(const lie::ProductGroup& group, const VelocityField& u, double t) {
  Eigen::VectorXd x = u(t);
  if (x.size() != group.dim())
    throw DimensionMismatch("velocity field returned " + std::to_string(x.size()) + " numbers at t = " +
                            format_number(t) + ", " + group.name() + " needs " +
                            std::to_string(group.dim()));
  if (!x.allFinite())
    throw InvalidArgument("velocity field is not finite at t = " + format_number(t));
  return x;
}

// dexp^{-1}_{-Theta}(a) truncated after the double bracket (order 4 suffices).
Eigen::VectorXd dexpinv(const lie::ProductGroup& g, const Eigen::VectorXd& theta, const Eigen::VectorXd& a) {
  const Eigen::VectorXd ta = algebra_bracket(g, theta, a);
  return a + 0.5 * ta + (1.0 / 12.0) * algebra_bracket(g, theta, ta);
}

lie::ProductElement rkmk4_step(const lie::ProductGroup& g, const VelocityField& u,
                               const lie::ProductElement& y, double t, double h) {
  const Eigen::VectorXd k1 = eval_velocity(g, u, t);
  const Eigen::VectorXd u_mid = eval_velocity(g, u, t + 0.5 * h);
  const Eigen::VectorXd k2 = dexpinv(g, 0.5 * h * k1, u_mid);
  const Eigen::VectorXd k3 = dexpinv(g, 0.5 * h * k2, u_mid);
  const Eigen::VectorXd k4 = dexpinv(g, h * k3, eval_velocity(g, u, t + h));
  const Eigen::VectorXd theta = (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  return y * lie::ProductElement::exp(g, theta);
}

// One 4x4 matrix per factor (SO(3) factors keep a zero translation), so y' = y A factor-wise.
using Matrix4 = Eigen::Matrix4d;
std::vector<Matrix4> hat_all(const lie::ProductGroup& g, const Eigen::VectorXd& xi) {
  std::vector<Matrix4> out(static_cast<size_t>(g.factors));
  const int d = g.factor_dim();
  for (int f = 0; f < g.factors; ++f) {
    Matrix4 A = Matrix4::Zero();
    A.topLeftCorner<3, 3>() = lie::hat(xi.segment<3>(d * f));
    if (g.kind == lie::GroupKind::SE3) A.topRightCorner<3, 1>() = xi.segment<3>(d * f + 3);
    out[static_cast<size_t>(f)] = A;
  }
  return out;
}

void rk4_matrix_step(const lie::ProductGroup& g, const VelocityField& u, std::vector<Matrix4>& y,
                     double t, double h) {
  const auto A1 = hat_all(g, eval_velocity(g, u, t));
  const auto A2 = hat_all(g, eval_velocity(g, u, t + 0.5 * h));
  const auto A4 = hat_all(g, eval_velocity(g, u, t + h));
  for (size_t f = 0; f < y.size(); ++f) {
    const Matrix4& Y = y[f];
    const Matrix4 k1 = Y * A1[f];
    const Matrix4 k2 = (Y + 0.5 * h * k1) * A2[f];
    const Matrix4 k3 = (Y + 0.5 * h * k2) * A2[f];
    const Matrix4 k4 = (Y + h * k3) * A4[f];
    y[f] = Y + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
}

lie::ProductElement to_element(const lie::ProductGroup& g, const std::vector<Matrix4>& y) {
  lie::ProductElement p(g);
  for (int f = 0; f < g.factors; ++f) {
    p.rotation(f) = y[static_cast<size_t>(f)].topLeftCorner<3, 3>();
    if (g.kind == lie::GroupKind::SE3) p.translation(f) = y[static_cast<size_t>(f)].topRightCorner<3, 1>();
  }
  return p;
}

}  // namespace

Eigen::VectorXd algebra_bracket(const lie::ProductGroup& group, const Eigen::VectorXd& a,
                                const Eigen::VectorXd& b) {
  if (a.size() != group.dim() || b.size() != group.dim())
    throw DimensionMismatch("bracket needs two vectors of size " + std::to_string(group.dim()));
  Eigen::VectorXd c(group.dim());
  const int d = group.factor_dim();
  for (int f = 0; f < group.factors; ++f) {
    const Eigen::Vector3d w1 = a.segment<3>(d * f), w2 = b.segment<3>(d * f);
    c.segment<3>(d * f) = w1.cross(w2);
    if (group.kind == lie::GroupKind::SE3) {
      const Eigen::Vector3d v1 = a.segment<3>(d * f + 3), v2 = b.segment<3>(d * f + 3);
      c.segment<3>(d * f + 3) = w1.cross(v2) - w2.cross(v1);
    }
  }
  return c;
}

double orthogonality_drift(const lie::ProductElement& g) {
  double e = 0.0;
  for (int f = 0; f < g.group().factors; ++f) e = std::max(e, lie::orthogonality_error(g.rotation(f)));
  return e;
}

OdeSolution solve_body_velocity_ode(const lie::ProductGroup& group, const VelocityField& u,
                                    const Eigen::VectorXd& times, const OdeOptions& options) {
  if (group.factors < 1)
    throw InvalidArgument("group needs at least one factor, got " + std::to_string(group.factors));
  if (!u) throw InvalidArgument("velocity field is empty");
  if (std::isnan(options.max_step) || !(options.max_step > 0.0))
    throw InvalidArgument("ODE max_step must be > 0, got " + format_number(options.max_step));
  double steps_needed = 0.0, previous = 0.0;
  for (Eigen::Index k = 0; k < times.size(); ++k) {
    if (!std::isfinite(times[k]))
      throw InvalidArgument("ODE target time " + std::to_string(k) + " is not finite");
    if (times[k] < previous)
      throw InvalidArgument("ODE target times must be >= 0 and non-decreasing; time " + std::to_string(k) +
                            " = " + format_number(times[k]) + " follows " + format_number(previous));
    if (times[k] > previous) steps_needed += std::max(1.0, std::ceil((times[k] - previous) / options.max_step));
    previous = times[k];
  }
  if (steps_needed > kMaxSteps)
    throw ResourceLimit("ODE would need " + std::to_string(steps_needed) + " steps (limit 1e8); raise max_step");

  OdeSolution out;
  out.points.reserve(static_cast<size_t>(times.size()));
  double t = 0.0;
  lie::ProductElement y(group);
  std::vector<Matrix4> ym(static_cast<size_t>(group.factors), Matrix4::Identity());
  for (Eigen::Index k = 0; k < times.size(); ++k) {
    const double gap = times[k] - t;
    if (gap > 0.0) {
      const long n = std::max(1L, static_cast<long>(std::ceil(gap / options.max_step)));
      const double h = gap / static_cast<double>(n);
      for (long m = 0; m < n; ++m) {
        // Step from the exact start of this sub-step so rounding does not accumulate in t.
        const double tm = t + static_cast<double>(m) * h;
        const double hm = (m + 1 == n) ? times[k] - tm : h;
        if (options.method == OdeMethod::Rkmk4) y = rkmk4_step(group, u, y, tm, hm);
        else rk4_matrix_step(group, u, ym, tm, hm);
      }
      out.steps += n;
      t = times[k];
    }
    lie::ProductElement p = options.method == OdeMethod::Rkmk4 ? y : to_element(group, ym);
    out.max_orthogonality_error = std::max(out.max_orthogonality_error, orthogonality_drift(p));
    out.points.push_back(std::move(p));
  }
  return out;
}

}  // namespace lieshape::synthetic
