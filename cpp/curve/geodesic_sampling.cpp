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
  const int n = static_cast<int>(t.size());
  std::vector<ProductElement> points;
  points.reserve(static_cast<size_t>(n));
  RowMatrix out(std::max(0, n - 1), c.group().dim());
  CurveEvaluator at(c, &logs);
  CurvePosition prev{0, 0.0};
  for (int m = 0; m < n; ++m) {
    if (m > 0 && t[m] < t[m - 1])
      throw InvalidArgument("sampling parameters decrease at index " + std::to_string(m));
    const CurvePosition p = locate(c, t[m]);
    points.push_back(at.at(p));
    if (m > 0) {
      if (p.segment == prev.segment) out.row(m - 1) = (p.u - prev.u) * logs.row(p.segment);
      else if (p.segment == prev.segment + 1 && p.u == 0.0) out.row(m - 1) = (1.0 - prev.u) * logs.row(prev.segment);
      else segment_log(points[static_cast<size_t>(m) - 1], points.back(), out.row(m - 1).data());
    }
    prev = p;
  }
  return {DiscreteCurve::from_trusted(c.group(), grid, std::move(points)), std::move(out)};
}

}  // namespace lieshape::curve
