#include "align/dp_alignment.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "align/dp_neighbourhood.hpp"
#include "align/elastic_dp.hpp"
#include "core/error.hpp"
#include "core/error_context.hpp"
#include "curve/geodesic_sampling.hpp"
#include "srvt/l2_distance.hpp"

namespace lieshape::align {

PreparedCurve prepare_curve(const curve::DiscreteCurve& c, const srvt::SrvtOptions& options, double seconds) {
  effective_samples({c.size(), seconds, "a curve"}, ResolutionPolicy{});  // refuses oversized curves first
  curve::DiscreteCurve translated = curve::right_translate_to_identity(c);
  RowMatrix logs = curve::segment_logs(translated);
  srvt::Srvt q = srvt::srvt_from_logs(translated.group(), translated.grid(), logs, options);
  return {std::move(translated), std::move(q), seconds, std::move(logs)};
}

namespace {

// The curve at the pair's common sample count (resolution_policy.hpp rule 3).
const PreparedCurve& at_samples(const PreparedCurve& c, int samples, const srvt::SrvtOptions& options,
                                std::optional<PreparedCurve>& storage) {
  if (c.translated.size() == samples) return c;
  // Right translation maps geodesics to geodesics, so resampling the translated curve is the
  // translated resampled curve; its first sample stays the identity.
  const VectorXd grid = curve::uniform_grid(samples);
  curve::SampledCurve r = curve::sample_with_logs(c.translated, c.logs, grid, grid);
  srvt::Srvt q = srvt::srvt_from_logs(r.curve.group(), grid, r.logs, options);
  storage.emplace(PreparedCurve{std::move(r.curve), std::move(q), c.seconds, std::move(r.logs)});
  return *storage;
}

void check_reported_distance(const AlignmentOptions& options) {
  if (options.distance == ReportedDistance::Objective &&
      (options.dp.energy != DpEnergy::SquaredL2 || options.dp.lambda != 0.0))
    throw InvalidArgument("the objective distance (the square root of the DP objective) needs the squared energy "
                          "without regulariser (lambda 0)");
}

}  // namespace

ReportedDistance parse_reported_distance(const std::string& name, const std::string& option) {
  if (name == "warped") return ReportedDistance::WarpedCurve;
  if (name == "objective") return ReportedDistance::Objective;
  throw InvalidArgument("unknown " + option + " '" + name + "' (warped or objective)");
}

void AlignmentOptions::validate() const {
  srvt.metric.validate();
  if (srvt.normalization_metric) srvt.normalization_metric->validate();
  check_dp_options(dp);
  check_step_memory(dp.depth, dp.max_table_bytes);
  resolution.validate();
  multires.validate();
  check_reported_distance(*this);
}

Alignment align_prepared(const PreparedCurve& p1, const PreparedCurve& p2, const AlignmentOptions& options) {
  if (p1.translated.group() != p2.translated.group())
    throw DimensionMismatch("cannot align a curve in " + p1.translated.group().name() + " with one in " +
                            p2.translated.group().name());
  check_reported_distance(options);
  const bool objective = options.distance == ReportedDistance::Objective;
  const int samples = common_samples({p1.translated.size(), p1.seconds, "the first curve"},
                                     {p2.translated.size(), p2.seconds, "the second curve"}, options.resolution);
  std::optional<PreparedCurve> r1, r2;
  const PreparedCurve& c1 = at_samples(p1, samples, options.srvt, r1);
  const PreparedCurve& c2 = at_samples(p2, samples, options.srvt, r2);
  const curve::DiscreteCurve& e1 = c1.translated;
  const curve::DiscreteCurve& e2 = c2.translated;
  DpSolution sol = options.exact ? solve_dp(c1.q, c2.q, options.dp)
                                 : solve_dp_multires(c1.q, c2.q, options.dp, options.multires);

  VectorXd phi = warp_from_path(sol, e1.grid());
  phi[0] = 0.0;
  phi[phi.size() - 1] = 1.0;
  for (Eigen::Index m = 1; m < phi.size(); ++m) phi[m] = std::clamp(phi[m], phi[m - 1], 1.0);

  // c2 o phi on c1's grid (3.7); right translation leaves its segment logarithms unchanged.
  curve::SampledCurve warped = curve::sample_with_logs(e2, c2.logs, phi, e1.grid());
  curve::DiscreteCurve aligned = curve::right_translate_to_identity(warped.curve);
  const srvt::Srvt q2_aligned = srvt::srvt_from_logs(aligned.group(), aligned.grid(), std::move(warped.logs), options.srvt);

  return Alignment{objective ? std::sqrt(std::max(sol.energy, 0.0)) : srvt::l2_distance(c1.q, q2_aligned),
                   srvt::l2_distance(c1.q, c2.q),
                   sol.energy,
                   e1.grid(),
                   std::move(phi),
                   std::move(sol.path),
                   std::move(sol.grid1),
                   std::move(sol.grid2),
                   std::move(aligned)};
}

Alignment align_dp(const curve::DiscreteCurve& c1, const curve::DiscreteCurve& c2, const AlignmentOptions& options,
                   double seconds1, double seconds2) {
  if (c1.group() != c2.group())
    throw DimensionMismatch("cannot align a curve in " + c1.group().name() + " with one in " +
                            c2.group().name());
  options.resolution.validate();
  return align_prepared(with_context("the first curve", [&] { return prepare_curve(c1, options.srvt, seconds1); }),
                        with_context("the second curve", [&] { return prepare_curve(c2, options.srvt, seconds2); }),
                        options);
}

}  // namespace lieshape::align
