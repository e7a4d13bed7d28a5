#pragma once
/// \file chapter4_experiments.hpp
/// The synthetic experiments of thesis chapter 4 (4.3.2-4.3.4) on the chapter-3 curves
/// (synthetic/synthetic_curves.hpp), as data for `lieshape experiment chapter4` and the tests.
///
///  (a) 12 x 12 d_sig* matrices (4.28) for each group, truncation level (3 and 5: Fig. 4.1-4.2),
///      signature input (the text's increments, the thesis code's velocity points) and rotational
///      weight (1, and 2 = Frobenius for SE(3), cf. 2.45); max(intra-class) / min(inter-class)
///      with the diagonal excluded (< 1: the shape blocks are separated).
///  (b) truncation (4.31): for each level L of `level_sweep`, the mean raw distance
///      |LS_L(x) - LS_L(y)| over intra- and inter-class pairs, the d_sig* separation ratio, and
///      whether every pair's raw distance is non-decreasing in L. Lower-level log-signatures are
///      prefixes of higher-level ones (Lyndon coordinates of level m do not depend on L >= m),
///      so each curve's log-signature is computed once at the highest level.
///  (c) perturbation (Fig. 4.3): c^eps sampled at perturbed times t_k = s_k + eps z_k
///      (synthetic::perturbed_times), d_sig*(c^eq, c^eps) against eps, with the least-squares
///      slope of log d against log eps per group and input.
/// A d_sig* that is undefined (a log-signature zero up to rounding, e.g. constant velocities in
/// the velocity-points mode) is recorded as NaN with a note instead of aborting the run.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "signature/curve_signature.hpp"
#include "synthetic/synthetic_curves.hpp"

namespace lieshape::signature {

struct Chapter4Options {
  synthetic::CurveSetOptions curves;
  std::vector<lie::ProductGroup> groups{{lie::GroupKind::SO3, 1}, {lie::GroupKind::SE3, 1},
                                        {lie::GroupKind::SO3, 3}, {lie::GroupKind::SE3, 3}};
  std::vector<int> matrix_levels{3, 5};
  std::vector<int> level_sweep{1, 2, 3, 4, 5};
  std::vector<LogSignatureInput> inputs{LogSignatureInput::Increments, LogSignatureInput::ThesisVelocityPoints};
  /// Extra rotational weights for the SE(3) groups (2: Frobenius norm of the matrix, 2.45).
  std::vector<double> extra_se3_rotation_weights{2.0};
  int perturbation_level = 3;
  std::vector<double> epsilons = default_epsilons();
  std::uint64_t perturbation_seed = 7;
  std::function<void(const std::string&)> progress;  ///< optional progress messages

  /// eps = 1e-3 * 2^-m, m = 0..9 (ten halvings of the noise, as Fig. 4.3).
  static std::vector<double> default_epsilons();
};

std::string to_string(LogSignatureInput input);  ///< "increments" / "thesis"

struct SignatureMatrixResult {
  std::string group, input;
  double rotation_weight;
  int level;
  std::vector<std::string> labels;
  RowMatrix distances;                  ///< NaN where undefined
  double max_intra, min_inter, ratio;   ///< ratio = max_intra / min_inter
  std::string note;                     ///< why entries are NaN, if any
};

struct TruncationRow {
  std::string group, input;
  double rotation_weight;
  int level;
  std::size_t logsig_length;
  double mean_raw_intra, mean_raw_inter;  ///< mean |LS_L(x) - LS_L(y)| over the pairs
  double max_intra, min_inter, ratio;     ///< of d_sig* at this level
  bool raw_non_decreasing;                ///< every pair's raw distance >= its value at the previous level
};

struct SignaturePerturbationRow {
  std::string group, input;
  int shape;
  double epsilon, distance;
};

struct SignaturePerturbationFit {
  std::string group, input;
  double order;  ///< slope of log d_sig* against log eps, shapes pooled (NaN if undefined)
};

struct Chapter4Results {
  std::vector<SignatureMatrixResult> matrices;
  std::vector<TruncationRow> truncation;
  std::vector<SignaturePerturbationRow> perturbation;
  std::vector<SignaturePerturbationFit> fits;
};

Chapter4Results run_chapter4(const Chapter4Options& options = {});

/// max over same-block off-diagonal entries and min over different-block entries of a square
/// matrix of consecutive `block` x `block` classes (NaN entries ignored).
void signature_block_separation(const RowMatrix& m, int block, double& max_intra, double& min_inter);

}  // namespace lieshape::signature
