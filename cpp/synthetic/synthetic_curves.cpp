#include "synthetic/synthetic_curves.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/normal_sampler.hpp"

namespace lieshape::synthetic {

OdeSolution solve_shape(const lie::ProductGroup& group, int first, const Eigen::VectorXd& times,
                        const OdeOptions& ode, V1Reading v1_reading) {
  validate_shape_index(group, first);
  const VelocityField u = [group, first, v1_reading](double t) {
    return shape_velocity(group, first, t, v1_reading);
  };
  return solve_body_velocity_ode(group, u, times, ode);
}

curve::DiscreteCurve synthetic_curve_at(const lie::ProductGroup& group, int first, const Eigen::VectorXd& times,
                                        const SyntheticCurveOptions& options) {
  if (options.samples < 2)
    throw InvalidArgument("a synthetic curve needs at least 2 samples, got " + std::to_string(options.samples));
  if (times.size() != options.samples)
    throw DimensionMismatch("synthetic curve: " + std::to_string(times.size()) + " times for " +
                            std::to_string(options.samples) + " samples");
  OdeSolution sol = solve_shape(group, first, times, options.ode, options.v1_reading);
  return curve::DiscreteCurve(group, curve::uniform_grid(options.samples), std::move(sol.points));
}

curve::DiscreteCurve synthetic_curve(const lie::ProductGroup& group, int first, const SyntheticCurveOptions& options) {
  return synthetic_curve_at(group, first, curve::uniform_grid(options.samples), options);
}

curve::DiscreteCurve synthetic_curve(const lie::ProductGroup& group, int first, const SineDiffeomorphism& phi,
                                     const SyntheticCurveOptions& options) {
  return synthetic_curve_at(group, first, phi(curve::uniform_grid(options.samples)), options);
}

std::vector<int> chapter3_shapes(const lie::ProductGroup& group) {
  if (group.factors == 1) return {1, 2, 3};
  if (group.factors == 3) return {1, 4, 7};
  throw InvalidArgument("the thesis defines synthetic shape sets for 1 or 3 factors, not " + group.name());
}

namespace {
std::string shape_label(const lie::ProductGroup& g, int first) {
  if (g.factors == 1) return std::to_string(first);
  std::string s = "(";
  for (int f = 0; f < g.factors; ++f) s += (f ? "," : "") + std::to_string(first + f);
  return s + ")";
}
}  // namespace

CurveSet chapter3_curve_set(const lie::ProductGroup& group, const CurveSetOptions& options) {
  CurveSet set{group, chapter3_shapes(group), {}, {}, 0.0};
  for (std::uint64_t seed : options.warp_seeds) set.warps.push_back(SineDiffeomorphism::random(seed, options.warp));
  const Eigen::VectorXd grid = curve::uniform_grid(options.curve.samples);
  for (int shape : set.shapes) {
    for (int j = 0; j <= 3; ++j) {
      const int warp = j < 3 ? j : -1;
      const Eigen::VectorXd times = warp >= 0 ? set.warps[static_cast<size_t>(warp)](grid) : grid;
      OdeSolution sol = solve_shape(group, shape, times, options.curve.ode, options.curve.v1_reading);
      set.max_orthogonality_error = std::max(set.max_orthogonality_error, sol.max_orthogonality_error);
      const std::string label =
          "c_" + shape_label(group, shape) + "^" + (warp >= 0 ? std::to_string(warp + 1) : std::string("eq"));
      set.curves.push_back({shape, warp, label, curve::DiscreteCurve(group, grid, std::move(sol.points))});
    }
  }
  return set;
}

Eigen::VectorXd perturbed_times(const Eigen::VectorXd& grid, double epsilon, std::uint64_t seed) {
  curve::validate_grid(grid, "grid to perturb");
  if (!std::isfinite(epsilon) || epsilon < 0.0)
    throw InvalidArgument("perturbation epsilon must be finite and >= 0, got " + std::to_string(epsilon));
  NormalSampler normal(seed);
  Eigen::VectorXd t = grid;
  for (Eigen::Index k = 1; k + 1 < grid.size(); ++k) t[k] = grid[k] + epsilon * normal.standard();
  for (Eigen::Index k = 1; k < t.size(); ++k)
    if (!(t[k] > t[k - 1]))
      throw InvalidArgument("perturbation epsilon = " + std::to_string(epsilon) +
                            " makes the time grid non-increasing at index " + std::to_string(k) +
                            "; use a smaller epsilon");
  return t;
}

}  // namespace lieshape::synthetic
