#include "curve/discrete_curve.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace lieshape::curve {

namespace {
constexpr double kGridEndTolerance = 1e-12;
}  // namespace

void validate_grid(const VectorXd& grid, const std::string& what) {
  if (grid.size() < 2)
    throw InvalidArgument(what + " needs at least 2 samples, got " + std::to_string(grid.size()));
  for (Eigen::Index k = 0; k < grid.size(); ++k) {
    if (!std::isfinite(grid[k]))
      throw InvalidArgument(what + ": grid value " + std::to_string(k) + " is not finite");
    if (k > 0 && !(grid[k] > grid[k - 1]))
      throw InvalidArgument(what + ": grid is not strictly increasing at index " +
                            std::to_string(k) + " (" + format_number(grid[k - 1]) + " then " +
                            format_number(grid[k]) + ")");
  }
  if (std::abs(grid[0]) > kGridEndTolerance || std::abs(grid[grid.size() - 1] - 1.0) > kGridEndTolerance)
    throw InvalidArgument(what + ": grid must run from 0 to 1, got [" + format_number(grid[0]) +
                          ", " + format_number(grid[grid.size() - 1]) + "]");
}

DiscreteCurve::DiscreteCurve(ProductGroup group, VectorXd grid, std::vector<ProductElement> points,
                             double orthogonality_tolerance)
    : group_(group), grid_(std::move(grid)), points_(std::move(points)) {
  check_shape();
  for (size_t k = 0; k < points_.size(); ++k) {
    const std::string problem = points_[k].problem(orthogonality_tolerance);
    if (!problem.empty()) throw InvalidArgument("curve sample " + std::to_string(k) + ", " + problem);
  }
}

DiscreteCurve::DiscreteCurve(Trusted, ProductGroup group, VectorXd grid, std::vector<ProductElement> points)
    : group_(group), grid_(std::move(grid)), points_(std::move(points)) {
  check_shape();
}

DiscreteCurve DiscreteCurve::from_trusted(ProductGroup group, VectorXd grid, std::vector<ProductElement> points) {
  return DiscreteCurve(Trusted{}, group, std::move(grid), std::move(points));
}

void DiscreteCurve::check_shape() const {
  if (group_.factors < 1) throw InvalidArgument("a curve needs at least 1 factor");
  if (points_.size() < 2)
    throw InvalidArgument("a curve needs at least 2 samples, got " + std::to_string(points_.size()));
  if (static_cast<size_t>(grid_.size()) != points_.size())
    throw DimensionMismatch("curve has " + std::to_string(points_.size()) + " samples but " +
                            std::to_string(grid_.size()) + " grid values");
  validate_grid(grid_, "curve");
  for (size_t k = 0; k < points_.size(); ++k)
    if (points_[k].group() != group_)
      throw DimensionMismatch("curve sample " + std::to_string(k) + " is in " +
                              points_[k].group().name() + ", expected " + group_.name());
}

DiscreteCurve DiscreteCurve::uniform(ProductGroup group, std::vector<ProductElement> points,
                                     double orthogonality_tolerance) {
  const int n = static_cast<int>(points.size());
  if (n < 2) throw InvalidArgument("a curve needs at least 2 samples, got " + std::to_string(n));
  return DiscreteCurve(group, uniform_grid(n), std::move(points), orthogonality_tolerance);
}

VectorXd uniform_grid(int samples) {
  if (samples < 2) throw InvalidArgument("a grid needs at least 2 samples, got " + std::to_string(samples));
  VectorXd grid(samples);
  for (int k = 0; k < samples; ++k) grid[k] = static_cast<double>(k) / (samples - 1);
  return grid;
}

DiscreteCurve right_translate_to_identity(const DiscreteCurve& c) {
  const ProductElement start_inverse = c.point(0).inverse();
  std::vector<ProductElement> points;
  points.reserve(static_cast<size_t>(c.size()));
  for (const auto& p : c.points()) points.push_back(p * start_inverse);
  return DiscreteCurve::from_trusted(c.group(), c.grid(), std::move(points));
}

ProductElement evaluate(const DiscreteCurve& c, double t) { return CurveEvaluator(c)(t); }

CurvePosition locate(const DiscreteCurve& c, double t) {
  if (!(t >= 0.0 && t <= 1.0))
    throw InvalidArgument("curve evaluated at t = " + format_number(t) + ", outside [0, 1]");
  const VectorXd& s = c.grid();
  const int k = std::clamp(static_cast<int>(std::upper_bound(s.data(), s.data() + s.size(), t) - s.data()) - 1, 0,
                           c.segments() - 1);
  return {k, (t - s[k]) / (s[k + 1] - s[k])};
}

ProductElement CurveEvaluator::operator()(double t) { return at(locate(c_, t)); }

ProductElement CurveEvaluator::at(const CurvePosition& p) {
  const int k = p.segment;
  const double u = p.u;
  if (u == 0.0) return c_.point(k);
  if (u == 1.0) return c_.point(k + 1);
  if (logs_) return lie::geodesic_at(c_.point(k), logs_->row(k).transpose(), u);  // (3.3)
  if (k != segment_) {
    xi_.resize(c_.group().dim());
    segment_log(c_.point(k), c_.point(k + 1), xi_.data());
    segment_ = k;
  }
  return lie::geodesic_at(c_.point(k), xi_, u);
}

DiscreteCurve at_sample_count(const DiscreteCurve& c, int samples) {
  return c.size() == samples ? c : resample(c, uniform_grid(samples));
}

DiscreteCurve resample(const DiscreteCurve& c, const VectorXd& new_grid) {
  validate_grid(new_grid, "resampling grid");
  std::vector<ProductElement> points;
  points.reserve(static_cast<size_t>(new_grid.size()));
  CurveEvaluator at(c);
  for (Eigen::Index i = 0; i < new_grid.size(); ++i) points.push_back(at(new_grid[i]));
  return DiscreteCurve::from_trusted(c.group(), new_grid, std::move(points));
}

DiscreteCurve reparameterize(const DiscreteCurve& c, const VectorXd& phi) {
  if (phi.size() != c.size())
    throw DimensionMismatch("reparameterization has " + std::to_string(phi.size()) +
                            " values, the curve " + std::to_string(c.size()) + " samples");
  for (Eigen::Index i = 0; i < phi.size(); ++i) {
    if (!std::isfinite(phi[i]))
      throw InvalidArgument("reparameterization value " + std::to_string(i) + " is not finite");
    if (i > 0 && phi[i] < phi[i - 1])
      throw InvalidArgument("reparameterization decreases at index " + std::to_string(i));
  }
  if (std::abs(phi[0]) > kGridEndTolerance || std::abs(phi[phi.size() - 1] - 1.0) > kGridEndTolerance)
    throw InvalidArgument("reparameterization must satisfy phi(0) = 0 and phi(1) = 1");
  std::vector<ProductElement> points;
  points.reserve(static_cast<size_t>(c.size()));
  CurveEvaluator at(c);
  for (Eigen::Index i = 0; i < phi.size(); ++i) points.push_back(at(std::clamp(phi[i], 0.0, 1.0)));
  return DiscreteCurve::from_trusted(c.group(), c.grid(), std::move(points));
}

void segment_log(const ProductElement& a, const ProductElement& b, double* out) {
  const ProductGroup& g = a.group();
  const int d = g.factor_dim();
  for (int i = 0; i < g.factors; ++i) {
    // log(b a^{-1}) factor by factor, without forming the product element.
    const lie::Matrix3 dR = b.rotation(i) * a.rotation(i).transpose();
    if (g.kind == lie::GroupKind::SO3) {
      Eigen::Map<lie::Vector3>(out + d * i) = lie::so3_log(dR);
    } else {
      const lie::Vector3 dt = b.translation(i) - dR * a.translation(i);
      Eigen::Map<Eigen::Matrix<double, 6, 1>>(out + d * i) = lie::se3_log({dR, dt});
    }
  }
}

RowMatrix segment_logs(const DiscreteCurve& c) {
  RowMatrix xi(c.segments(), c.group().dim());
  for (int k = 0; k < c.segments(); ++k) segment_log(c.point(k), c.point(k + 1), xi.row(k).data());
  return xi;
}

RowMatrix right_log_derivative(const DiscreteCurve& c) { return velocities_from_logs(segment_logs(c), c.grid()); }

RowMatrix velocities_from_logs(RowMatrix xi, const VectorXd& grid) {
  for (Eigen::Index k = 0; k < xi.rows(); ++k) xi.row(k) *= 1.0 / (grid[k + 1] - grid[k]);  // (3.4)
  return xi;
}

}  // namespace lieshape::curve
