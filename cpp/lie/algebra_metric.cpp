#include "lie/algebra_metric.hpp"

#include <cmath>

#include "core/error.hpp"

namespace lieshape::lie {

void AlgebraMetric::validate() const {
  // Far outside [1e-6, 1e6] one part of the norm is rounding beside the other, and squares of
  // ordinary velocities overflow (1e308 |omega|^2).
  if (!(rotation_weight >= 1e-6 && rotation_weight <= 1e6))
    throw InvalidArgument("rotation_weight must be from 1e-6 to 1e6, got " + format_number(rotation_weight));
}

void AlgebraMetric::apply(const ProductGroup& group, RowMatrix& rows,
                          bool inverse) const {
  if (rotation_weight == 1.0) return;
  const double s = inverse ? 1.0 / std::sqrt(rotation_weight) : std::sqrt(rotation_weight);
  const int d = group.factor_dim();
  for (int i = 0; i < group.factors; ++i) rows.middleCols(d * i, 3) *= s;
}

double algebra_norm(const ProductGroup& group, const Eigen::Ref<const Eigen::VectorXd>& xi,
                    const AlgebraMetric& metric) {
  const int d = group.factor_dim();
  double sum = 0.0;
  for (int i = 0; i < group.factors; ++i) {
    sum += metric.rotation_weight * xi.segment<3>(d * i).squaredNorm();
    if (d == 6) sum += xi.segment<3>(d * i + 3).squaredNorm();
  }
  return std::sqrt(sum);
}

}  // namespace lieshape::lie
