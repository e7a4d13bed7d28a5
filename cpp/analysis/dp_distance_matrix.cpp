#include "analysis/dp_distance_matrix.hpp"

#include "core/error.hpp"

namespace lieshape::analysis {

DpPreparedCurve prepare_for_dp(const curve::DiscreteCurve& c, const srvt::SrvtOptions& options) {
  return align::prepare_curve(c, options);
}

double dp_pair_distance(const DpPreparedCurve& c1, const DpPreparedCurve& c2,
                        const align::AlignmentOptions& options) {
  return align::align_prepared(c1, c2, options).distance;
}

RowMatrix dp_distance_matrix(const std::vector<curve::DiscreteCurve>& curves,
                             const align::AlignmentOptions& alignment,
                             const DistanceMatrixOptions& matrix) {
  std::vector<DpPreparedCurve> prepared;
  prepared.reserve(curves.size());
  for (size_t i = 0; i < curves.size(); ++i) {
    if (curves[i].group() != curves.front().group())
      throw DimensionMismatch("distance matrix: curve " + std::to_string(i) + " is in " +
                              curves[i].group().name() + ", curve 0 in " + curves.front().group().name());
    prepared.push_back(prepare_for_dp(curves[i], alignment.srvt));
  }
  return distance_matrix(
      static_cast<int>(curves.size()),
      [&](int i, int j) { return dp_pair_distance(prepared[static_cast<size_t>(i)],
                                                  prepared[static_cast<size_t>(j)], alignment); },
      matrix);
}

}  // namespace lieshape::analysis
