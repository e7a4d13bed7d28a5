#include "curve/input_curve.hpp"

#include "core/error.hpp"
#include "lie/so3.hpp"

namespace lieshape::curve {

std::string take_input_sample(lie::ProductElement& p) {
  for (int f = 0; f < p.group().factors; ++f) {
    double error = 0.0;  // one orthogonality error per factor decides both the check and the projection
    std::string problem = p.factor_problem(f, kInputRotationTolerance, &error);
    if (!problem.empty()) return problem;
    if (error > kExactRotationTolerance) p.rotation(f) = lie::project_to_so3(p.rotation(f));
  }
  return {};
}

DiscreteCurve curve_from_input(lie::ProductGroup group, VectorXd grid, std::vector<lie::ProductElement> points) {
  for (size_t k = 0; k < points.size(); ++k) {
    const std::string problem = take_input_sample(points[k]);
    if (!problem.empty())
      throw InvalidArgument("sample " + std::to_string(k) + ", " + problem +
                            " (expected a rotation matrix to within 1e-4, i.e. at least 5 significant digits)");
  }
  // Every sample is now finite and on SO(3)^n to rounding: the curve's own check would repeat it.
  return DiscreteCurve::from_trusted(group, std::move(grid), std::move(points));
}

}  // namespace lieshape::curve
