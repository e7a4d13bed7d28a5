#include "srvt/l2_distance.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace lieshape::srvt {

double l2_distance(const Srvt& a, const Srvt& b) {
  if (a.group != b.group)
    throw DimensionMismatch("L2 distance between SRVTs in " + a.group.name() + " and " + b.group.name());
  if (a.q.cols() != b.q.cols())
    throw DimensionMismatch("L2 distance between SRVTs of dimension " + std::to_string(a.q.cols()) +
                            " and " + std::to_string(b.q.cols()));
  if (a.options.metric.rotation_weight != b.options.metric.rotation_weight)
    throw DimensionMismatch("L2 distance between SRVTs built with different metrics");
  const Eigen::Index na = a.q.rows(), nb = b.q.rows();
  double sum = 0.0, pos = 0.0;
  Eigen::Index i = 0, j = 0;
  while (i < na && j < nb) {
    const double next_a = a.grid[i + 1], next_b = b.grid[j + 1];
    const double next = std::min(next_a, next_b);
    sum += (next - pos) * (a.q.row(i) - b.q.row(j)).squaredNorm();
    pos = next;
    if (next_a <= next) ++i;
    if (next_b <= next) ++j;
  }
  return std::sqrt(sum);
}

double d_P(const DiscreteCurve& c0, const DiscreteCurve& c1, const SrvtOptions& options) {
  return l2_distance(srvt(c0, options), srvt(c1, options));
}

double d_P_star(const DiscreteCurve& c0, const DiscreteCurve& c1, const SrvtOptions& options) {
  return d_P(curve::right_translate_to_identity(c0), curve::right_translate_to_identity(c1), options);
}

}  // namespace lieshape::srvt
