#include "curve/input_curve.hpp"

#include "core/error.hpp"
#include "lie/so3.hpp"

namespace lieshape::curve {

std::string input_sample_problem(const lie::ProductElement& p) { return p.problem(kInputRotationTolerance); }

void project_rotations(lie::ProductElement& p) {
  for (int f = 0; f < p.group().factors; ++f)
    if (lie::orthogonality_error(p.rotation(f)) > kExactRotationTolerance)
      p.rotation(f) = lie::project_to_so3(p.rotation(f));
}

DiscreteCurve curve_from_input(lie::ProductGroup group, VectorXd grid, std::vector<lie::ProductElement> points) {
  for (size_t k = 0; k < points.size(); ++k) {
    const std::string problem = input_sample_problem(points[k]);
    if (!problem.empty())
      throw InvalidArgument("sample " + std::to_string(k) + ", " + problem +
                            " (expected a rotation matrix to within 1e-4, i.e. at least 5 significant digits)");
    project_rotations(points[k]);
  }
  return DiscreteCurve(group, std::move(grid), std::move(points));
}

}  // namespace lieshape::curve
