#include "srvt/unit_length.hpp"

#include "core/error.hpp"

namespace lieshape::srvt {

DiscreteCurve unit_length_curve(const DiscreteCurve& c, const SrvtOptions& options) {
  const Srvt q = srvt(c, options);
  double length = 0.0;  // ||q||_L2^2
  for (Eigen::Index k = 0; k < q.q.rows(); ++k) length += (q.grid[k + 1] - q.grid[k]) * q.q.row(k).squaredNorm();
  if (!(length > 0.0)) throw InvalidArgument("unit-length rescaling: the curve does not move");
  const RowMatrix eta = curve::right_log_derivative(c);
  std::vector<lie::ProductElement> points{c.point(0)};
  points.reserve(static_cast<size_t>(c.size()));
  for (Eigen::Index k = 0; k < eta.rows(); ++k) {
    const VectorXd step = ((c.grid()[k + 1] - c.grid()[k]) / length) * eta.row(k).transpose();
    points.push_back(lie::ProductElement::exp(c.group(), step) * points.back());
  }
  return DiscreteCurve::from_trusted(c.group(), c.grid(), std::move(points));
}

}  // namespace lieshape::srvt
