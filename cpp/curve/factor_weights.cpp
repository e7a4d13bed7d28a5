#include "curve/factor_weights.hpp"

#include <cmath>

#include "core/error.hpp"

namespace lieshape::curve {

DiscreteCurve weight_factors(const DiscreteCurve& c, const VectorXd& weights) {
  const ProductGroup& g = c.group();
  if (weights.size() != g.factors)
    throw DimensionMismatch("factor weights: " + std::to_string(weights.size()) + " weights for a curve with " +
                            std::to_string(g.factors) + " factors");
  for (Eigen::Index i = 0; i < weights.size(); ++i)
    if (!std::isfinite(weights[i]) || weights[i] < 0.0)
      throw InvalidArgument("factor weights: weight " + std::to_string(i) + " is " + std::to_string(weights[i]) +
                            " (expected a finite number >= 0)");
  RowMatrix eta = right_log_derivative(c);
  const int d = g.factor_dim();
  for (int i = 0; i < g.factors; ++i) eta.middleCols(i * d, d) *= weights[i];
  std::vector<ProductElement> points{c.point(0)};
  points.reserve(static_cast<size_t>(c.size()));
  for (Eigen::Index k = 0; k < eta.rows(); ++k)
    points.push_back(ProductElement::exp(g, (c.grid()[k + 1] - c.grid()[k]) * eta.row(k).transpose()) *
                     points.back());
  return DiscreteCurve::from_trusted(g, c.grid(), std::move(points));
}

}  // namespace lieshape::curve
