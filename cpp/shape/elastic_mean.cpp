#include "shape/elastic_mean.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "shape/start_point_mean.hpp"
#include "shape/warp.hpp"
#include "srvt/l2_distance.hpp"

namespace lieshape::shape {

double frechet_function(const MultipleAlignment& a, Statistic statistic) {
  if (a.curves.empty()) return 0.0;
  double sum = 0.0;
  for (const auto& c : a.curves) sum += statistic == Statistic::Mean ? c.distance * c.distance : c.distance;
  return sum / static_cast<double>(a.curves.size());
}

namespace {

// <a, b> in L2 for piecewise-constant functions on one grid (rows = segments).
double l2_norm(const RowMatrix& a, const VectorXd& grid) {
  double sum = 0.0;
  for (Eigen::Index k = 0; k < a.rows(); ++k) sum += (grid[k + 1] - grid[k]) * a.row(k).squaredNorm();
  return std::sqrt(sum);
}

// The average step. Mean: (1/n) sum q_i. Median: Weiszfeld's step sum w_i q_i / sum w_i,
// w_i = 1/d_i, in the form of Vardi & Zhang (2000) that stays correct when the current estimate
// y coincides with inputs (d_i <= delta, which happens at the start, the medoid): with eta the
// number of coinciding inputs, T the Weiszfeld average over the others and r = ||sum_{others}
// (q_i - y) / d_i||, the step is (1 - min(1, eta/r)) T + min(1, eta/r) y.
RowMatrix average_srvt(const MultipleAlignment& a, const RowMatrix& y, Statistic statistic) {
  const std::size_t n = a.curves.size();
  RowMatrix sum = RowMatrix::Zero(y.rows(), y.cols());
  if (statistic == Statistic::Mean) {
    for (const auto& c : a.curves) sum += c.q.q;
    return sum / static_cast<double>(n);
  }
  double largest = 0.0;
  for (const auto& c : a.curves) largest = std::max(largest, c.distance);
  const double delta = 1e-9 * std::max(1.0, largest);
  RowMatrix pull = RowMatrix::Zero(y.rows(), y.cols());
  double weights = 0.0, eta = 0.0;
  for (const auto& c : a.curves) {
    if (c.distance <= delta) {
      eta += 1.0;
      continue;
    }
    sum += c.q.q / c.distance;
    pull += (c.q.q - y) / c.distance;
    weights += 1.0 / c.distance;
  }
  if (weights == 0.0) return y;
  const RowMatrix T = sum / weights;
  if (eta == 0.0) return T;
  const double r = l2_norm(pull, a.grid);
  const double keep = r > 0.0 ? std::min(1.0, eta / r) : 1.0;
  return (1.0 - keep) * T + keep * y;
}

curve::DiscreteCurve right_translate(const curve::DiscreteCurve& c, const lie::ProductElement& g) {
  std::vector<lie::ProductElement> points;
  points.reserve(static_cast<std::size_t>(c.size()));
  for (const auto& p : c.points()) points.push_back(p * g);
  return curve::DiscreteCurve::from_trusted(c.group(), c.grid(), std::move(points));
}

// x -> the piecewise-linear function through (xs_k, ys_k) (xs strictly increasing), x in [xs_0, xs_N].
double interpolate(const VectorXd& xs, const VectorXd& ys, double x) {
  const Eigen::Index last = xs.size() - 2;
  Eigen::Index k = std::upper_bound(xs.data(), xs.data() + xs.size(), x) - xs.data() - 1;
  k = std::clamp<Eigen::Index>(k, 0, last);
  const double u = (x - xs[k]) / (xs[k + 1] - xs[k]);
  return ys[k] + u * (ys[k + 1] - ys[k]);
}

// The centring mu <- mu o phibar^{-1}, done exactly: the piecewise-geodesic curve through mu's
// samples placed at the grid values t_k = phibar(s_k) is mu o phibar^{-1} for the piecewise-linear
// phibar. The alignment moves with it: c_i o phi_i o phibar^{-1} are the same samples on the
// grid t, phi_i o phibar^{-1} has the values phi_i(s_k) at t_k, and every L2 distance is
// unchanged (both SRVTs scale by sqrt(ds_k / dt_k) on segment k). Skipped (the parameterisation
// is kept) if phibar is not strictly increasing.
void centre_on_moved_grid(align::PreparedCurve& mu, MultipleAlignment& a, const VectorXd& phibar, const srvt::SrvtOptions& o) {
  VectorXd grid = phibar;
  grid[0] = 0.0;
  grid[grid.size() - 1] = 1.0;
  for (Eigen::Index k = 1; k < grid.size(); ++k)
    if (!(grid[k] > grid[k - 1] + 1e-12)) return;
  mu.translated = curve::DiscreteCurve::from_trusted(mu.translated.group(), grid, mu.translated.points());
  mu.q = srvt::srvt(mu.translated, o);
  a.grid = grid;
  for (AlignedCurve& c : a.curves) {
    c.aligned = curve::DiscreteCurve::from_trusted(c.aligned.group(), grid, c.aligned.points());
    c.q = srvt::srvt(c.aligned, o);
    c.distance = srvt::l2_distance(mu.q, c.q);
  }
}

// The centring mu <- mu o phibar^{-1}, expressed on the uniform grid t_k = k/N of the common count:
// with psi = phibar^{-1} (piecewise linear, through (phibar(s_k), s_k)), the centred mean is mu
// sampled at psi(t_k) by (3.1), and each input aligned to it is c_i o phi_i o psi, i.e. c_i itself
// (the prepared input, at the common count) sampled at phi_i(psi(t_k)) -- from the input's own
// samples, not from its copy on mu's grid, so no detail of c_i is lost to a second interpolation.
// Its warp phi_i o psi averages to the identity (up to the linear interpolation of phibar^{-1}).
// Without centring (or if phibar is not strictly increasing) psi is the identity; then, mu being
// on the uniform grid, every aligned curve is the DP's c_i o phi_i again, sample for sample.
// Keeping the mean on the uniform grid keeps every alignment on the banded / multi-resolution DP
// (which need uniform grids) instead of the full O(N^2) DP of a moved grid.
void centre_on_uniform_grid(align::PreparedCurve& mu, MultipleAlignment& a, const std::vector<align::PreparedCurve>& inputs,
            const VectorXd& phibar, bool centring, int samples, const srvt::SrvtOptions& o) {
  const VectorXd target = curve::uniform_grid(samples);
  VectorXd forward = phibar;
  forward[0] = 0.0;
  forward[forward.size() - 1] = 1.0;
  for (Eigen::Index k = 1; k < forward.size() && centring; ++k)
    if (!(forward[k] > forward[k - 1] + 1e-12)) centring = false;
  VectorXd psi(samples);
  for (int k = 0; k < samples; ++k)
    psi[k] = centring ? interpolate(forward, a.grid, target[k]) : interpolate(a.grid, a.grid, target[k]);
  psi[0] = 0.0;
  psi[samples - 1] = 1.0;
  auto sampled_at = [&](const curve::DiscreteCurve& c, const VectorXd& at) {
    std::vector<lie::ProductElement> points;
    points.reserve(static_cast<std::size_t>(at.size()));
    curve::CurveEvaluator evaluate(c);
    for (Eigen::Index k = 0; k < at.size(); ++k) points.push_back(evaluate(std::clamp(at[k], 0.0, 1.0)));
    return curve::DiscreteCurve::from_trusted(c.group(), target, std::move(points));
  };
  mu.translated = sampled_at(mu.translated, psi);
  mu.q = srvt::srvt(mu.translated, o);
  for (std::size_t i = 0; i < a.curves.size(); ++i) {
    AlignedCurve& c = a.curves[i];
    VectorXd warp(samples);
    for (int k = 0; k < samples; ++k) warp[k] = interpolate(a.grid, c.phi, psi[k]);
    c.phi = warp;
    c.aligned = sampled_at(inputs[i].translated, warp);
    c.q = srvt::srvt(c.aligned, o);
    c.distance = srvt::l2_distance(mu.q, c.q);
  }
  a.grid = target;
}

void validate(const std::vector<curve::DiscreteCurve>& curves, const ElasticMeanOptions& o) {
  if (curves.empty()) throw InvalidArgument("elastic mean: no curves given");
  for (std::size_t i = 1; i < curves.size(); ++i)
    if (curves[i].group() != curves.front().group())
      throw DimensionMismatch("elastic mean: curve " + std::to_string(i) + " is in " + curves[i].group().name() +
                              ", curve 0 in " + curves.front().group().name());
  if (!o.seconds.empty() && o.seconds.size() != curves.size())
    throw InvalidArgument("elastic mean: " + std::to_string(o.seconds.size()) + " durations for " +
                          std::to_string(curves.size()) + " curves (one per curve, or none)");
  if (o.max_iterations < 0) throw InvalidArgument("elastic mean: max_iterations must be >= 0");
  if (!(o.relative_tolerance >= 0.0) || !std::isfinite(o.relative_tolerance))
    throw InvalidArgument("elastic mean: relative_tolerance must be finite and >= 0");
  if (o.initial && (*o.initial < 0 || *o.initial >= static_cast<int>(curves.size())))
    throw InvalidArgument("elastic mean: initial curve " + std::to_string(*o.initial) + " is not in 0.." +
                          std::to_string(curves.size() - 1));
}

}  // namespace

ElasticMean elastic_mean(const std::vector<curve::DiscreteCurve>& curves, const ElasticMeanOptions& options) {
  validate(curves, options);
  const Statistic stat = options.statistic;
  const std::size_t n = curves.size();
  std::vector<align::PreparedCurve> prepared;
  prepared.reserve(n);
  std::vector<lie::ProductElement> starts;
  starts.reserve(n);
  // Every curve at the set's common sample count (align/resolution_policy.hpp), so that each
  // aligned curve lies on the mean's grid.
  std::vector<align::CurveExtent> extents;
  for (std::size_t i = 0; i < n; ++i)
    extents.push_back({curves[i].size(), options.seconds.empty() ? 0.0 : options.seconds[i], "curve " + std::to_string(i)});
  const int samples = align::common_samples(extents, options.alignment.resolution);
  for (const auto& c : curves) {
    prepared.push_back(align::prepare_curve(curve::at_sample_count(c, samples), options.alignment.srvt));
    starts.push_back(c.point(0));
  }
  const lie::ProductElement start = exponential_barycentre(starts);

  auto pass = [&](const align::PreparedCurve& reference, int iteration, std::size_t offset, std::size_t total) {
    ParallelOptions p = options.parallel;
    p.progress = nullptr;
    if (options.progress)
      p.progress = [&, iteration, offset, total](std::size_t done, std::size_t) {
        options.progress(iteration, offset + done, total);
      };
    return align_to_template(reference, prepared, options.alignment, p);
  };

  // Start: the medoid (F at every input), or the named curve.
  int initial = options.initial.value_or(0);
  std::vector<double> input_frechet;
  std::optional<MultipleAlignment> current_alignment;
  if (!options.initial) {
    input_frechet.resize(n);
    for (std::size_t j = 0; j < n; ++j) {
      MultipleAlignment a = pass(prepared[j], -1, j * n, n * n);
      input_frechet[j] = frechet_function(a, stat);
      if (j == 0 || input_frechet[j] < input_frechet[static_cast<std::size_t>(initial)]) {
        initial = static_cast<int>(j);
        current_alignment = std::move(a);
      }
    }
  } else {
    current_alignment = pass(prepared[static_cast<std::size_t>(initial)], 0, 0, n);
  }
  align::PreparedCurve current = prepared[static_cast<std::size_t>(initial)];
  MultipleAlignment alignment = std::move(*current_alignment);
  double F = frechet_function(alignment, stat);
  std::vector<MeanIteration> history{{F, 0.0, 0.0, true}};

  bool converged = F == 0.0;
  for (int it = 1; it <= options.max_iterations && !converged; ++it) {
    // Centre a copy of the current mean and its alignment, then average.
    std::vector<VectorXd> warps;
    warps.reserve(n);
    for (const auto& c : alignment.curves) warps.push_back(c.phi);
    const VectorXd phibar = mean_warp(warps);
    const double deviation = warp_deviation(alignment.grid, phibar);
    align::PreparedCurve centred = current;
    MultipleAlignment centred_alignment = alignment;
    // Where the centred mean lives (elastic_mean.hpp, "Centring"): on the moved grid while the full
    // DP that grid needs stays within the multi-resolution DP's full-band size, else on the uniform grid.
    if (samples <= options.alignment.multires.full_below + 1) {
      if (options.centre) centre_on_moved_grid(centred, centred_alignment, phibar, options.alignment.srvt);
    } else {
      centre_on_uniform_grid(centred, centred_alignment, prepared, phibar, options.centre, samples, options.alignment.srvt);
    }
    const srvt::Srvt average{current.q.group, centred_alignment.grid,
                             average_srvt(centred_alignment, centred.q.q, stat), options.alignment.srvt};
    align::PreparedCurve candidate = align::prepare_curve(srvt::inverse_srvt(average), options.alignment.srvt);

    MultipleAlignment next = pass(candidate, it, 0, n);
    const double F_next = frechet_function(next, stat);
    const double step = srvt::l2_distance(candidate.q, centred.q);
    if (!(F_next < F)) {
      history.push_back({F_next, step, deviation, false});
      converged = true;
      break;
    }
    history.push_back({F_next, step, deviation, true});
    converged = F - F_next <= options.relative_tolerance * F;
    current = std::move(candidate);
    alignment = std::move(next);
    F = F_next;
  }

  return ElasticMean{stat,
                     right_translate(current.translated, start),
                     current.q,
                     start,
                     initial,
                     std::move(input_frechet),
                     F,
                     std::move(history),
                     converged,
                     std::move(alignment)};
}

}  // namespace lieshape::shape
