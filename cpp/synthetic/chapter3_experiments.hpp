#pragma once
/// \file chapter3_experiments.hpp
/// The synthetic experiments of thesis chapter 3 (3.3.4 and 3.4.2) as data, for the CLI
/// (`lieshape experiment chapter3`) and the tests. Every function is deterministic except the
/// wall-clock `seconds` columns.
///
///  (a) phi recovery: c^eq aligned to c^j (DP: align_dp(c^j, c^eq); LM: align_geodesic_lm(c^eq, c^j)),
///      mean and max |phi_hat - phi_j| over the grid for the 9 (shape, phi_j) pairs (Fig. 3.6-3.9, 3.19-3.22).
///  (b) 12 x 12 distance matrices, entry (a, b) = curve b aligned to curve a: DP -> d_S* (2.18),
///      LM -> the cost (3.44) (Fig. 3.10-3.13, 3.23-3.24); max(intra-class) / min(inter-class),
///      the diagonal excluded from the intra-class entries.
///  (c) depth sweep: d_S*(c^j, c^eq) and wall time per pair for depth 1..max_depth (Fig. 3.14-3.16).
///  (d) perturbation: c^eps sampled at t_k = s_k + eps z_k (perturbed_times), stored on the uniform
///      grid; d_P*(c^eq, c^eps) and d_S* (DP) against eps, with the least-squares slope of
///      log d against log eps (Fig. 3.17-3.18).
///  Drift: ||R^T R - I|| of RKMK4 and classical RK4 for the thesis's fields, and each one's error
///  against an RKMK4 reference with step 1e-4.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "align/dp_alignment.hpp"
#include "align/geodesic_lm_alignment.hpp"
#include "synthetic/synthetic_curves.hpp"

namespace lieshape::synthetic {

struct Chapter3Options {
  CurveSetOptions curves;
  align::AlignmentOptions dp;  ///< depth 10, squared L2 energy, rotation weight 1 by default
  align::GeodesicLmOptions lm;
  std::vector<lie::ProductGroup> groups{{lie::GroupKind::SO3, 1}, {lie::GroupKind::SE3, 1},
                                        {lie::GroupKind::SO3, 3}, {lie::GroupKind::SE3, 3}};
  /// Extra DP rotation weights for the SE(3) groups in (a) and (b); 4 is the factor 2 on the
  /// rotational difference in (3.27).
  std::vector<double> extra_se3_rotation_weights{4.0};
  int max_depth = 10;                        ///< (c) sweeps depth 1..max_depth
  std::vector<double> epsilons = default_epsilons();  ///< (d)
  std::uint64_t perturbation_seed = 7;
  /// (b) for the LM method, the slowest part: for which groups. The thesis computed them for
  /// SO(3) and SE(3) only (3.4.2), as does the default.
  enum class LmMatrices { None, SingleFactor, All } lm_matrices = LmMatrices::SingleFactor;
  std::function<void(const std::string&)> progress;  ///< optional progress messages

  /// eps = 1e-3 * 2^-m, m = 0..9 (the largest keeps the perturbed grid of 100 samples ordered).
  static std::vector<double> default_epsilons();
};

struct DriftRow {
  std::string group, method;
  double max_step;   ///< +inf: one step per grid gap (as the thesis)
  double drift;      ///< max ||R^T R - I||_F over the 3 shapes' samples
  double max_error;  ///< max |log(g^-1 g_ref)| against RKMK4 with max_step 1e-4
};

struct RecoveryRow {
  std::string group, method;  ///< method "dp" or "lm"
  double rotation_weight;
  int shape, warp;            ///< warp 1..3
  double mean_error, max_error;
  double distance;            ///< dp: d_S*; lm: cost (3.44)
  double seconds;
};

struct DistanceMatrixResult {
  std::string group, method;
  double rotation_weight;
  std::vector<std::string> labels;
  Eigen::MatrixXd distances;
  double max_intra, min_inter, ratio;  ///< ratio = max_intra / min_inter; < 1 means separated
};

struct DepthRow {
  std::string group;
  int depth, shape, warp;
  double distance, seconds, mean_error;
};

struct PerturbationRow {
  std::string group;
  int shape;
  double epsilon, d_p, d_s;
};

struct PerturbationFit {
  std::string group;
  int shape;           ///< 0: all shapes pooled
  std::string metric;  ///< "d_P*" or "d_S*"
  double order;        ///< slope of log d against log eps
};

struct Chapter3Results {
  std::vector<SineDiffeomorphism> warps;
  std::vector<DriftRow> drift;
  std::vector<RecoveryRow> recovery;
  std::vector<DistanceMatrixResult> matrices;
  std::vector<DepthRow> depth;
  std::vector<PerturbationRow> perturbation;
  std::vector<PerturbationFit> fits;
};

Chapter3Results run_chapter3(const Chapter3Options& options = {});

// The pieces, usable on their own.
std::vector<DriftRow> drift_table(const lie::ProductGroup& group, const SyntheticCurveOptions& curve);
std::vector<RecoveryRow> dp_recovery(const CurveSet& set, const align::AlignmentOptions& dp);
std::vector<RecoveryRow> lm_recovery(const CurveSet& set, const align::GeodesicLmOptions& lm);
DistanceMatrixResult dp_distance_matrix(const CurveSet& set, const align::AlignmentOptions& dp);
DistanceMatrixResult lm_distance_matrix(const CurveSet& set, const align::GeodesicLmOptions& lm);
std::vector<DepthRow> depth_sweep(const CurveSet& set, const align::AlignmentOptions& dp, int max_depth);
std::vector<PerturbationRow> perturbation_study(const CurveSet& set, const SyntheticCurveOptions& curve,
                                                const align::AlignmentOptions& dp,
                                                const std::vector<double>& epsilons, std::uint64_t seed);
std::vector<PerturbationFit> perturbation_fits(const std::vector<PerturbationRow>& rows);

/// max over same-block off-diagonal entries and min over different-block entries of a square
/// matrix made of consecutive blocks of `block` rows/columns (shape-major sets: block = 4).
void block_separation(const Eigen::MatrixXd& m, int block, double& max_intra, double& min_inter);
/// Least-squares slope of log y against log x (all entries > 0, at least 2 distinct x).
double log_log_slope(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace lieshape::synthetic
