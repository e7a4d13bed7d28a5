#include "align/dp_alignment.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "srvt/l2_distance.hpp"

namespace lieshape::align {

Alignment align_dp(const curve::DiscreteCurve& c1, const curve::DiscreteCurve& c2,
                   const AlignmentOptions& options) {
  if (c1.group() != c2.group())
    throw DimensionMismatch("cannot align a curve in " + c1.group().name() + " with one in " +
                            c2.group().name());
  const curve::DiscreteCurve e1 = curve::right_translate_to_identity(c1);
  const curve::DiscreteCurve e2 = curve::right_translate_to_identity(c2);
  const srvt::Srvt q1 = srvt::srvt(e1, options.srvt);
  const srvt::Srvt q2 = srvt::srvt(e2, options.srvt);
  DpSolution sol = solve_dp(q1, q2, options.dp);

  VectorXd phi = warp_from_path(sol, c1.grid());
  phi[0] = 0.0;
  phi[phi.size() - 1] = 1.0;
  for (Eigen::Index m = 1; m < phi.size(); ++m) phi[m] = std::clamp(phi[m], phi[m - 1], 1.0);

  std::vector<lie::ProductElement> warped;
  warped.reserve(static_cast<size_t>(c1.size()));
  for (Eigen::Index m = 0; m < phi.size(); ++m) warped.push_back(curve::evaluate(e2, phi[m]));
  curve::DiscreteCurve aligned = curve::right_translate_to_identity(
      curve::DiscreteCurve::from_trusted(c1.group(), c1.grid(), std::move(warped)));
  const srvt::Srvt q2_aligned = srvt::srvt(aligned, options.srvt);

  return Alignment{srvt::l2_distance(q1, q2_aligned),
                   srvt::l2_distance(q1, q2),
                   sol.energy,
                   c1.grid(),
                   std::move(phi),
                   std::move(sol.path),
                   std::move(sol.grid1),
                   std::move(sol.grid2),
                   std::move(aligned)};
}

}  // namespace lieshape::align
