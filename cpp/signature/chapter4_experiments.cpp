#include "signature/chapter4_experiments.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "signature/log_signature.hpp"
#include "signature/lyndon_words.hpp"

namespace lieshape::signature {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kBlock = 4;  // curves per shape in a chapter-3 set

struct Case {
  LogSignatureInput input;
  double weight;
};

std::vector<Case> cases_for(const lie::ProductGroup& g, const Chapter4Options& o) {
  std::vector<Case> out;
  for (LogSignatureInput in : o.inputs) {
    out.push_back({in, 1.0});
    if (g.kind == lie::GroupKind::SE3)
      for (double w : o.extra_se3_rotation_weights) out.push_back({in, w});
  }
  return out;
}

double slope(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] > 0 && y[i] > 0 && std::isfinite(y[i]))) return kNaN;
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly, ++n;
  }
  const double den = n * sxx - sx * sx;
  return n >= 2 && den > 0 ? (n * sxy - sx * sy) / den : kNaN;
}

std::vector<VectorXd> log_signatures(const std::vector<curve::DiscreteCurve>& curves, const CurveSignatureOptions& opt) {
  std::vector<VectorXd> out;
  for (const auto& c : curves) out.push_back(curve_log_signature(c, opt));
  return out;
}

/// d_sig* between prefixes (first n coordinates); NaN where a prefix is zero up to rounding
/// (its norm below 1e-12 of the largest norm among the curves, a relative rounding floor).
RowMatrix prefix_distances(const std::vector<VectorXd>& ls, Eigen::Index n, std::string& note,
                           const std::vector<std::string>& labels) {
  const auto m = static_cast<Eigen::Index>(ls.size());
  double largest = 0.0;
  for (const auto& v : ls) largest = std::max(largest, v.head(n).norm());
  std::vector<VectorXd> unit(ls.size());
  std::vector<bool> ok(ls.size());
  for (size_t i = 0; i < ls.size(); ++i) {
    const double nrm = ls[i].head(n).norm();
    ok[i] = std::isfinite(nrm) && nrm > 1e-12 * largest && nrm > 0.0;
    if (ok[i]) unit[i] = ls[i].head(n) / nrm;
    else note += (note.empty() ? "" : "; ") + labels[i] + ": log-signature zero up to rounding, d_sig* undefined";
  }
  RowMatrix D(m, m);
  for (Eigen::Index i = 0; i < m; ++i)
    for (Eigen::Index j = 0; j < m; ++j)
      D(i, j) = i == j ? (ok[size_t(i)] ? 0.0 : kNaN)
                       : (ok[size_t(i)] && ok[size_t(j)] ? (unit[size_t(i)] - unit[size_t(j)]).norm() : kNaN);
  return D;
}

}  // namespace

std::vector<double> Chapter4Options::default_epsilons() {
  std::vector<double> e;
  for (int m = 0; m < 10; ++m) e.push_back(1e-3 * std::ldexp(1.0, -m));
  return e;
}

std::string to_string(LogSignatureInput input) {
  return input == LogSignatureInput::Increments ? "increments" : "thesis";
}

void signature_block_separation(const RowMatrix& m, int block, double& max_intra, double& min_inter) {
  max_intra = -std::numeric_limits<double>::infinity();
  min_inter = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      if (i == j || !std::isfinite(m(i, j))) continue;
      if (i / block == j / block) max_intra = std::max(max_intra, m(i, j));
      else min_inter = std::min(min_inter, m(i, j));
    }
  if (!std::isfinite(max_intra)) max_intra = kNaN;
  if (!std::isfinite(min_inter)) min_inter = kNaN;
}

Chapter4Results run_chapter4(const Chapter4Options& o) {
  for (int L : o.matrix_levels)
    if (L < 1) throw InvalidArgument("chapter 4: matrix level must be >= 1, got " + std::to_string(L));
  for (int L : o.level_sweep)
    if (L < 1) throw InvalidArgument("chapter 4: sweep level must be >= 1, got " + std::to_string(L));
  if (o.perturbation_level < 1)
    throw InvalidArgument("chapter 4: perturbation level must be >= 1, got " + std::to_string(o.perturbation_level));
  int top = o.perturbation_level;
  for (int L : o.matrix_levels) top = std::max(top, L);
  for (int L : o.level_sweep) top = std::max(top, L);

  Chapter4Results r;
  for (const lie::ProductGroup& g : o.groups) {
    if (o.progress) o.progress("chapter 4: " + g.name() + " curves");
    const synthetic::CurveSet set = synthetic::chapter3_curve_set(g, o.curves);
    std::vector<curve::DiscreteCurve> curves;
    std::vector<std::string> labels;
    for (const auto& lc : set.curves) {
      curves.push_back(lc.curve);
      labels.push_back(lc.label);
    }
    const int d = g.dim();
    for (const Case& k : cases_for(g, o)) {
      CurveSignatureOptions opt;
      opt.level = top;
      opt.input = k.input;
      opt.metric.rotation_weight = k.weight;
      if (o.progress) o.progress("chapter 4: " + g.name() + " " + to_string(k.input) + " w=" + std::to_string(k.weight));
      const std::vector<VectorXd> ls = log_signatures(curves, opt);
      // (a) matrices
      for (int L : o.matrix_levels) {
        SignatureMatrixResult m{g.name(), to_string(k.input), k.weight, L, labels, {}, 0, 0, 0, ""};
        m.distances = prefix_distances(ls, static_cast<Eigen::Index>(witt_dimension(d, L)), m.note, labels);
        signature_block_separation(m.distances, kBlock, m.max_intra, m.min_inter);
        m.ratio = m.max_intra / m.min_inter;
        r.matrices.push_back(std::move(m));
      }
      // (b) truncation sweep (4.31)
      RowMatrix previous_raw;
      for (int L : o.level_sweep) {
        const auto n = static_cast<Eigen::Index>(witt_dimension(d, L));
        TruncationRow t{g.name(), to_string(k.input), k.weight, L, static_cast<std::size_t>(n), 0, 0, 0, 0, 0, true};
        RowMatrix raw(static_cast<Eigen::Index>(ls.size()), static_cast<Eigen::Index>(ls.size()));
        int n_intra = 0, n_inter = 0;
        for (size_t i = 0; i < ls.size(); ++i)
          for (size_t j = 0; j < ls.size(); ++j) {
            raw(Eigen::Index(i), Eigen::Index(j)) = (ls[i].head(n) - ls[j].head(n)).norm();
            if (i >= j) continue;
            const double v = raw(Eigen::Index(i), Eigen::Index(j));
            if (i / kBlock == j / kBlock) t.mean_raw_intra += v, ++n_intra;
            else t.mean_raw_inter += v, ++n_inter;
          }
        t.mean_raw_intra /= std::max(n_intra, 1);
        t.mean_raw_inter /= std::max(n_inter, 1);
        if (previous_raw.size() > 0) t.raw_non_decreasing = ((raw - previous_raw).array() >= -1e-15 * raw.array()).all();
        previous_raw = raw;
        std::string note;
        const RowMatrix D = prefix_distances(ls, n, note, labels);
        signature_block_separation(D, kBlock, t.max_intra, t.min_inter);
        t.ratio = t.max_intra / t.min_inter;
        r.truncation.push_back(t);
      }
    }
    // (c) perturbation
    const VectorXd grid = curve::uniform_grid(o.curves.curve.samples);
    for (LogSignatureInput input : o.inputs) {
      CurveSignatureOptions opt;
      opt.level = o.perturbation_level;
      opt.input = input;
      if (o.progress) o.progress("chapter 4: " + g.name() + " perturbation " + to_string(input));
      std::vector<double> xs, ys;
      for (int shape : set.shapes) {
        const curve::DiscreteCurve eq = synthetic::synthetic_curve(g, shape, o.curves.curve);
        for (double eps : o.epsilons) {
          const curve::DiscreteCurve pert =
              synthetic::synthetic_curve_at(g, shape, synthetic::perturbed_times(grid, eps, o.perturbation_seed), o.curves.curve);
          double dist = kNaN;
          try {
            dist = signature_distance(eq, pert, opt);
          } catch (const InvalidArgument&) {
            // zero log-signature: recorded as NaN
          }
          r.perturbation.push_back({g.name(), to_string(input), shape, eps, dist});
          xs.push_back(eps);
          ys.push_back(dist);
        }
      }
      r.fits.push_back({g.name(), to_string(input), slope(xs, ys)});
    }
  }
  return r;
}

}  // namespace lieshape::signature
