#pragma once
/// \file evaluate_candidates.hpp
/// The candidates `lieshape evaluate` compares (issue 11, item 3): named variants of the study
/// presets -- curves, heading and mirror handling, per-joint weights, log-signature levels and
/// path augmentations -- and combinations of a DP and a log-signature matrix. Experiment
/// configuration, not library code: the protocol (study/leave_one_subject_out.hpp) decides.
#include <string>
#include <vector>

#include "study/motion_study.hpp"

namespace lieshape::cli {

struct Candidate {
  std::string name;         ///< e.g. "dp:default+heading"
  std::string group;        ///< "dp", "logsig" or "combined" (a default is chosen per group)
  std::string description;
  study::StudyOptions options;  ///< unused for "combined"
  /// For "combined": D = w D_a / mean(D_a) + (1 - w) D_b / mean(D_b) (off-diagonal means).
  std::string combine_a, combine_b;
  double combine_weight = 0.5;
};

/// Every candidate, in the order of the report.
std::vector<Candidate> evaluate_candidates();

/// The candidates named in a comma-separated list; "all", "dp", "logsig" and "combined" select
/// whole groups. Throws InvalidArgument naming an unknown name. A combined candidate pulls in
/// its two parts.
std::vector<Candidate> select_candidates(const std::string& list);

}  // namespace lieshape::cli
