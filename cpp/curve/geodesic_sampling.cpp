#include "curve/geodesic_sampling.hpp"

#include <algorithm>
#include <string>

#include "core/error.hpp"

namespace lieshape::curve {

SampledCurve sample_with_logs(const DiscreteCurve& c, const RowMatrix& logs, const VectorXd& t, const VectorXd& grid) {
  if (logs.rows() != c.segments() || logs.cols() != c.group().dim())
    throw DimensionMismatch("segment logarithms are " + std::to_string(logs.rows()) + "x" + std::to_string(logs.cols()) +
                            ", expected " + std::to_string(c.segments()) + "x" + std::to_string(c.group().dim()));
  if (t.size() != grid.size())
    throw DimensionMismatch("sampling at " + std::to_string(t.size()) + " parameters onto a grid of " +
                            std::to_string(grid.size()));
  const VectorXd& s = c.grid();
  const int n = static_cast<int>(t.size());
  std::vector<ProductElement> points;
  points.reserve(static_cast<size_t>(n));
  RowMatrix out(std::max(0, n - 1), c.group().dim());
  CurveEvaluator at(c, &logs);
  int prev_k = 0;
  double prev_u = 0.0;
  for (int m = 0; m < n; ++m) {
    if (m > 0 && t[m] < t[m - 1])
      throw InvalidArgument("sampling parameters decrease at index " + std::to_string(m));
    points.push_back(at(t[m]));
    // The segment of c holding t[m] (as CurveEvaluator finds it) and the position u in it.
    const int k = std::clamp(static_cast<int>(std::upper_bound(s.data(), s.data() + s.size(), t[m]) - s.data()) - 1, 0,
                             c.segments() - 1);
    const double u = (t[m] - s[k]) / (s[k + 1] - s[k]);
    if (m > 0) {
      if (k == prev_k) out.row(m - 1) = (u - prev_u) * logs.row(k);
      else if (k == prev_k + 1 && u == 0.0) out.row(m - 1) = (1.0 - prev_u) * logs.row(prev_k);
      else segment_log(points[static_cast<size_t>(m) - 1], points.back(), out.row(m - 1).data());
    }
    prev_k = k;
    prev_u = u;
  }
  return {DiscreteCurve::from_trusted(c.group(), grid, std::move(points)), std::move(out)};
}

}  // namespace lieshape::curve
