#include "analysis/dp_distance_matrix.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "srvt/l2_distance.hpp"

namespace lieshape::analysis {

DpPreparedCurve prepare_for_dp(const curve::DiscreteCurve& c, const srvt::SrvtOptions& options) {
  curve::DiscreteCurve translated = curve::right_translate_to_identity(c);
  srvt::Srvt q = srvt::srvt(translated, options);
  return {std::move(translated), std::move(q)};
}

double dp_pair_distance(const DpPreparedCurve& c1, const DpPreparedCurve& c2,
                        const align::AlignmentOptions& options) {
  const curve::DiscreteCurve& e1 = c1.translated;
  const curve::DiscreteCurve& e2 = c2.translated;
  if (e1.group() != e2.group())
    throw DimensionMismatch("cannot align a curve in " + e1.group().name() + " with one in " +
                            e2.group().name());
  const align::DpSolution sol = align::solve_dp(c1.q, c2.q, options.dp);

  // The same steps, in the same order, as align::align_dp (cpp/align/dp_alignment.cpp). The grid
  // of c c(0)^{-1} is c's grid.
  VectorXd phi = align::warp_from_path(sol, e1.grid());
  phi[0] = 0.0;
  phi[phi.size() - 1] = 1.0;
  for (Eigen::Index m = 1; m < phi.size(); ++m) phi[m] = std::clamp(phi[m], phi[m - 1], 1.0);

  std::vector<lie::ProductElement> warped;
  warped.reserve(static_cast<size_t>(e1.size()));
  for (Eigen::Index m = 0; m < phi.size(); ++m) warped.push_back(curve::evaluate(e2, phi[m]));
  const curve::DiscreteCurve aligned = curve::right_translate_to_identity(
      curve::DiscreteCurve(e1.group(), e1.grid(), std::move(warped)));
  return srvt::l2_distance(c1.q, srvt::srvt(aligned, options.srvt));
}

RowMatrix dp_distance_matrix(const std::vector<curve::DiscreteCurve>& curves,
                             const align::AlignmentOptions& alignment,
                             const DistanceMatrixOptions& matrix) {
  std::vector<DpPreparedCurve> prepared;
  prepared.reserve(curves.size());
  for (size_t i = 0; i < curves.size(); ++i) {
    if (curves[i].group() != curves.front().group())
      throw DimensionMismatch("dp_distance_matrix: curve " + std::to_string(i) + " is in " +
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
