#include "synthetic/chapter3_experiments.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <map>

#include "core/error.hpp"
#include "srvt/l2_distance.hpp"

namespace lieshape::synthetic {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

const LabeledCurve& curve_of(const CurveSet& set, int shape_pos, int warp) {
  return set.curves[static_cast<size_t>(4 * shape_pos + (warp < 0 ? 3 : warp))];
}

void phi_errors(const VectorXd& phi_hat, const VectorXd& phi, double& mean, double& max) {
  const VectorXd e = (phi_hat - phi).cwiseAbs();
  mean = e.mean();
  max = e.maxCoeff();
}

void say(const Chapter3Options& o, const std::string& msg) {
  if (o.progress) o.progress(msg);
}

}  // namespace

std::vector<double> Chapter3Options::default_epsilons() {
  std::vector<double> e;
  for (int m = 0; m < 10; ++m) e.push_back(std::ldexp(1e-3, -m));
  return e;
}

std::vector<DriftRow> drift_table(const lie::ProductGroup& group, const SyntheticCurveOptions& curve) {
  const VectorXd grid = curve::uniform_grid(curve.samples);
  OdeOptions reference;
  reference.max_step = 1e-4;
  std::vector<OdeSolution> refs;
  for (int shape : chapter3_shapes(group)) refs.push_back(solve_shape(group, shape, grid, reference, curve.v1_reading));
  std::vector<DriftRow> rows;
  for (OdeMethod method : {OdeMethod::Rkmk4, OdeMethod::Rk4Matrix})
    for (double max_step : {curve.ode.max_step, std::numeric_limits<double>::infinity()}) {
      OdeOptions o;
      o.method = method;
      o.max_step = max_step;
      DriftRow row{group.name(), method == OdeMethod::Rkmk4 ? "rkmk4" : "rk4-matrix", max_step, 0.0, 0.0};
      const auto shapes = chapter3_shapes(group);
      for (size_t i = 0; i < shapes.size(); ++i) {
        const OdeSolution sol = solve_shape(group, shapes[i], grid, o, curve.v1_reading);
        row.drift = std::max(row.drift, sol.max_orthogonality_error);
        for (size_t k = 0; k < sol.points.size(); ++k)
          row.max_error = std::max(row.max_error, (sol.points[k].inverse() * refs[i].points[k]).log().norm());
      }
      rows.push_back(row);
    }
  return rows;
}

std::vector<RecoveryRow> dp_recovery(const CurveSet& set, const align::AlignmentOptions& dp) {
  std::vector<RecoveryRow> rows;
  for (int s = 0; s < 3; ++s)
    for (int j = 0; j < 3; ++j) {
      const auto& cj = curve_of(set, s, j).curve;
      const auto& ceq = curve_of(set, s, -1).curve;
      const auto t0 = Clock::now();
      const align::Alignment a = align::align_dp(cj, ceq, dp);  // c^eq o phi_hat ~ c^j
      const double secs = since(t0);
      RecoveryRow r{set.group.name(), "dp", dp.srvt.metric.rotation_weight, set.shapes[static_cast<size_t>(s)], j + 1,
                    0, 0, a.distance, secs};
      phi_errors(a.phi, set.warps[static_cast<size_t>(j)](cj.grid()), r.mean_error, r.max_error);
      rows.push_back(r);
    }
  return rows;
}

std::vector<RecoveryRow> lm_recovery(const CurveSet& set, const align::GeodesicLmOptions& lm) {
  std::vector<RecoveryRow> rows;
  for (int s = 0; s < 3; ++s)
    for (int j = 0; j < 3; ++j) {
      const auto& cj = curve_of(set, s, j).curve;
      const auto& ceq = curve_of(set, s, -1).curve;
      const auto t0 = Clock::now();
      const align::GeodesicLmAlignment a = align::align_geodesic_lm(ceq, cj, lm);  // c^eq(phi_hat(s_k)) ~ c^j(s_k)
      const double secs = since(t0);
      RecoveryRow r{set.group.name(), "lm", lm.metric.rotation_weight, set.shapes[static_cast<size_t>(s)], j + 1,
                    0, 0, a.cost, secs};
      phi_errors(a.phi, set.warps[static_cast<size_t>(j)](cj.grid()), r.mean_error, r.max_error);
      rows.push_back(r);
    }
  return rows;
}

void block_separation(const Eigen::MatrixXd& m, int block, double& max_intra, double& min_inter) {
  if (m.rows() != m.cols() || block < 1 || m.rows() % block != 0)
    throw InvalidArgument("block_separation needs a square matrix made of blocks of " + std::to_string(block));
  max_intra = -std::numeric_limits<double>::infinity();
  min_inter = std::numeric_limits<double>::infinity();
  for (Eigen::Index a = 0; a < m.rows(); ++a)
    for (Eigen::Index b = 0; b < m.cols(); ++b) {
      if (a == b) continue;
      if (a / block == b / block) max_intra = std::max(max_intra, m(a, b));
      else min_inter = std::min(min_inter, m(a, b));
    }
}

namespace {
DistanceMatrixResult finish_matrix(const CurveSet& set, std::string method, double weight, Eigen::MatrixXd d) {
  DistanceMatrixResult r{set.group.name(), std::move(method), weight, {}, std::move(d), 0, 0, 0};
  for (const auto& c : set.curves) r.labels.push_back(c.label);
  block_separation(r.distances, 4, r.max_intra, r.min_inter);
  r.ratio = r.max_intra / r.min_inter;
  return r;
}
}  // namespace

DistanceMatrixResult dp_distance_matrix(const CurveSet& set, const align::AlignmentOptions& dp) {
  const auto n = static_cast<Eigen::Index>(set.curves.size());
  Eigen::MatrixXd d(n, n);
  for (Eigen::Index a = 0; a < n; ++a)
    for (Eigen::Index b = 0; b < n; ++b)
      d(a, b) = align::align_dp(set.curves[static_cast<size_t>(a)].curve, set.curves[static_cast<size_t>(b)].curve, dp).distance;
  return finish_matrix(set, "dp", dp.srvt.metric.rotation_weight, std::move(d));
}

DistanceMatrixResult lm_distance_matrix(const CurveSet& set, const align::GeodesicLmOptions& lm) {
  const auto n = static_cast<Eigen::Index>(set.curves.size());
  Eigen::MatrixXd d(n, n);
  for (Eigen::Index a = 0; a < n; ++a)
    for (Eigen::Index b = 0; b < n; ++b)
      d(a, b) = align::align_geodesic_lm(set.curves[static_cast<size_t>(b)].curve, set.curves[static_cast<size_t>(a)].curve, lm).cost;
  return finish_matrix(set, "lm", lm.metric.rotation_weight, std::move(d));
}

std::vector<DepthRow> depth_sweep(const CurveSet& set, const align::AlignmentOptions& dp, int max_depth) {
  if (max_depth < 1) throw InvalidArgument("depth sweep needs max_depth >= 1, got " + std::to_string(max_depth));
  std::vector<DepthRow> rows;
  for (int depth = 1; depth <= max_depth; ++depth) {
    align::AlignmentOptions o = dp;
    o.dp.depth = depth;
    for (const RecoveryRow& r : dp_recovery(set, o))
      rows.push_back({r.group, depth, r.shape, r.warp, r.distance, r.seconds, r.mean_error});
  }
  return rows;
}

std::vector<PerturbationRow> perturbation_study(const CurveSet& set, const SyntheticCurveOptions& curve,
                                                const align::AlignmentOptions& dp,
                                                const std::vector<double>& epsilons, std::uint64_t seed) {
  std::vector<PerturbationRow> rows;
  const VectorXd grid = curve::uniform_grid(curve.samples);
  for (int s = 0; s < 3; ++s) {
    const int shape = set.shapes[static_cast<size_t>(s)];
    const auto& ceq = curve_of(set, s, -1).curve;
    for (double eps : epsilons) {
      const curve::DiscreteCurve ceps = synthetic_curve_at(set.group, shape, perturbed_times(grid, eps, seed), curve);
      rows.push_back({set.group.name(), shape, eps, srvt::d_P_star(ceq, ceps, dp.srvt),
                      align::align_dp(ceq, ceps, dp).distance});
    }
  }
  return rows;
}

double log_log_slope(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 2)
    throw InvalidArgument("log-log fit needs two equally long series of at least 2 values");
  double mx = 0, my = 0;
  const double n = static_cast<double>(x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] > 0) || !(y[i] > 0) || !std::isfinite(x[i]) || !std::isfinite(y[i]))
      throw InvalidArgument("log-log fit needs finite positive values (index " + std::to_string(i) + ")");
    mx += std::log(x[i]) / n;
    my += std::log(y[i]) / n;
  }
  double sxy = 0, sxx = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double dx = std::log(x[i]) - mx;
    sxy += dx * (std::log(y[i]) - my);
    sxx += dx * dx;
  }
  if (!(sxx > 0)) throw InvalidArgument("log-log fit needs at least 2 distinct x values");
  return sxy / sxx;
}

std::vector<PerturbationFit> perturbation_fits(const std::vector<PerturbationRow>& rows) {
  // key: (group, shape) with shape 0 pooling all shapes of the group
  std::map<std::pair<std::string, int>, std::vector<const PerturbationRow*>> groups;
  std::vector<std::pair<std::string, int>> order;
  for (const auto& r : rows)
    for (int shape : {r.shape, 0}) {
      auto key = std::make_pair(r.group, shape);
      if (!groups.count(key)) order.push_back(key);
      groups[key].push_back(&r);
    }
  std::vector<PerturbationFit> fits;
  for (const auto& key : order) {
    std::vector<double> e, p, s;
    for (const auto* r : groups[key]) {
      e.push_back(r->epsilon);
      p.push_back(r->d_p);
      s.push_back(r->d_s);
    }
    fits.push_back({key.first, key.second, "d_P*", log_log_slope(e, p)});
    fits.push_back({key.first, key.second, "d_S*", log_log_slope(e, s)});
  }
  return fits;
}

Chapter3Results run_chapter3(const Chapter3Options& options) {
  // Cheap checks first, so a bad option fails before minutes of work.
  if (options.curves.curve.samples < 2)
    throw InvalidArgument("chapter3: samples must be >= 2, got " + std::to_string(options.curves.curve.samples));
  if (options.max_depth < 1)
    throw InvalidArgument("chapter3: max_depth must be >= 1, got " + std::to_string(options.max_depth));
  if (options.dp.dp.depth < 1) throw InvalidArgument("chapter3: DP depth must be >= 1, got " + std::to_string(options.dp.dp.depth));
  if (options.groups.empty()) throw InvalidArgument("chapter3: no groups given");
  options.dp.srvt.metric.validate();
  for (double w : options.extra_se3_rotation_weights) lie::AlgebraMetric{w}.validate();
  for (const auto& g : options.groups) chapter3_shapes(g);
  for (double e : options.epsilons)
    if (!std::isfinite(e) || !(e > 0.0)) throw InvalidArgument("chapter3: perturbation epsilons must be finite and > 0");
  Chapter3Results out;
  for (std::uint64_t seed : options.curves.warp_seeds)
    out.warps.push_back(SineDiffeomorphism::random(seed, options.curves.warp));
  for (const lie::ProductGroup& g : options.groups) {
    const std::string name = g.name();
    say(options, name + ": drift of RKMK4 and RK4");
    for (auto& r : drift_table(g, options.curves.curve)) out.drift.push_back(r);
    const CurveSet set = chapter3_curve_set(g, options.curves);

    std::vector<align::AlignmentOptions> dps{options.dp};
    if (g.kind == lie::GroupKind::SE3)
      for (double w : options.extra_se3_rotation_weights) {
        align::AlignmentOptions o = options.dp;
        o.srvt.metric.rotation_weight = w;
        dps.push_back(o);
      }
    say(options, name + ": (a) phi recovery, (b) distance matrices");
    for (const auto& dp : dps) {
      for (auto& r : dp_recovery(set, dp)) out.recovery.push_back(r);
      out.matrices.push_back(dp_distance_matrix(set, dp));
    }
    for (auto& r : lm_recovery(set, options.lm)) out.recovery.push_back(r);
    if (options.lm_matrices == Chapter3Options::LmMatrices::All ||
        (options.lm_matrices == Chapter3Options::LmMatrices::SingleFactor && g.factors == 1)) {
      say(options, name + ": (b) LM distance matrix");
      out.matrices.push_back(lm_distance_matrix(set, options.lm));
    }
    say(options, name + ": (c) depth sweep");
    for (auto& r : depth_sweep(set, options.dp, options.max_depth)) out.depth.push_back(r);
    say(options, name + ": (d) perturbation study");
    for (auto& r : perturbation_study(set, options.curves.curve, options.dp, options.epsilons, options.perturbation_seed))
      out.perturbation.push_back(r);
  }
  out.fits = perturbation_fits(out.perturbation);
  return out;
}

}  // namespace lieshape::synthetic
