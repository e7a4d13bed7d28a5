#include "align/dp_alignment.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "srvt/l2_distance.hpp"

namespace lieshape::align {

PreparedCurve prepare_curve(const curve::DiscreteCurve& c, const srvt::SrvtOptions& options) {
  curve::DiscreteCurve translated = curve::right_translate_to_identity(c);
  srvt::Srvt q = srvt::srvt(translated, options);
  return {std::move(translated), std::move(q)};
}

Alignment align_prepared(const PreparedCurve& c1, const PreparedCurve& c2, const AlignmentOptions& options) {
  const curve::DiscreteCurve& e1 = c1.translated;
  const curve::DiscreteCurve& e2 = c2.translated;
  if (e1.group() != e2.group())
    throw DimensionMismatch("cannot align a curve in " + e1.group().name() + " with one in " +
                            e2.group().name());
  DpSolution sol = solve_dp(c1.q, c2.q, options.dp);

  VectorXd phi = warp_from_path(sol, e1.grid());
  phi[0] = 0.0;
  phi[phi.size() - 1] = 1.0;
  for (Eigen::Index m = 1; m < phi.size(); ++m) phi[m] = std::clamp(phi[m], phi[m - 1], 1.0);

  std::vector<lie::ProductElement> warped;
  warped.reserve(static_cast<size_t>(e1.size()));
  for (Eigen::Index m = 0; m < phi.size(); ++m) warped.push_back(curve::evaluate(e2, phi[m]));
  curve::DiscreteCurve aligned = curve::right_translate_to_identity(
      curve::DiscreteCurve::from_trusted(e1.group(), e1.grid(), std::move(warped)));
  const srvt::Srvt q2_aligned = srvt::srvt(aligned, options.srvt);

  return Alignment{srvt::l2_distance(c1.q, q2_aligned),
                   srvt::l2_distance(c1.q, c2.q),
                   sol.energy,
                   e1.grid(),
                   std::move(phi),
                   std::move(sol.path),
                   std::move(sol.grid1),
                   std::move(sol.grid2),
                   std::move(aligned)};
}

Alignment align_dp(const curve::DiscreteCurve& c1, const curve::DiscreteCurve& c2,
                   const AlignmentOptions& options) {
  if (c1.group() != c2.group())
    throw DimensionMismatch("cannot align a curve in " + c1.group().name() + " with one in " +
                            c2.group().name());
  return align_prepared(prepare_curve(c1, options.srvt), prepare_curve(c2, options.srvt), options);
}

}  // namespace lieshape::align
