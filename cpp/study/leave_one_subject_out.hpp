#pragma once
/// \file leave_one_subject_out.hpp
/// The validation protocol for choosing a method (issue 11): leave-one-subject-out over the
/// subjects of a set of clips, with nested selection so that the choice never looks at the fold
/// it is scored on.
///
/// Scores of one fold (held-out subject T, the other clips R), for a distance matrix D over all
/// clips computed once (folds only change which clips are scored):
///  - silhouette_raw: the mean silhouette s(i) (5.7) with the true labels over i in T, in D (the
///    held-out clips placed among all the others);
///  - silhouette_pca: the same in the PCA-cosine matrix fitted on R only
///    (analysis::pca_cosine_distances_fitted_on, 5.3.1): T enters neither the scaler nor the PCA;
///    min(pca_components, |R| - 1) components (the centred R rows have at most that rank);
///  - ari_raw / ari_pca: k-medoids (FasterPAM, BUILD, k = the number of labels among all clips)
///    on the R x R block of D / of that PCA-cosine matrix; every clip of T joins its nearest
///    medoid; the adjusted Rand index of these cluster labels against the true labels over all
///    clips. Labels are never used except for scoring.
/// A candidate's summary: per-fold scores, their unweighted mean and the worst fold.
///
/// Nested selection (choose_candidate / nested_selection): for each outer fold T, every candidate
/// is evaluated by the same protocol on the clips without T (its matrices restricted to them;
/// inner folds = the remaining subjects); the candidate with the best mean inner `selection_score`
/// is chosen and scored on T. The mean and worst of those outer scores estimate how well "choose
/// by this protocol" does on a new subject. selection_score = (silhouette_pca + ari_pca) / 2, the
/// two numbers of the goal; ties go to the earlier candidate.
#include <string>
#include <vector>

#include "core/types.hpp"

namespace lieshape::study {

/// The CMU subject of a clip: the AMC file name up to its first '_' ("16_05.amc" -> "16").
/// Throws InvalidArgument naming the clip when there is no '_' or nothing before it.
std::string cmu_subject(const std::string& amc_name);

struct ProtocolOptions {
  int pca_components = 4;
};

struct FoldScores {
  std::string subject;
  int clips = 0;
  double silhouette_raw = 0.0, silhouette_pca = 0.0, ari_raw = 0.0, ari_pca = 0.0;
  double selection_score() const { return 0.5 * (silhouette_pca + ari_pca); }
};

struct ScoreSummary {
  std::vector<FoldScores> folds;  ///< one per subject, in order of first appearance
  FoldScores mean, worst;         ///< per score: the mean over folds and the smallest fold value
};

/// One fold's scores. `labels` and `subjects` have one entry per row of D; `held_out` is a subject
/// with clips, and at least 3 clips are outside it (InvalidArgument otherwise).
FoldScores score_fold(const RowMatrix& D, const std::vector<std::string>& labels,
                      const std::vector<std::string>& subjects, const std::string& held_out,
                      const ProtocolOptions& options = {});

/// Every fold's scores and their mean / worst. Throws InvalidArgument with fewer than two subjects,
/// fewer than two labels, or sizes that do not match D.
ScoreSummary leave_one_subject_out(const RowMatrix& D, const std::vector<std::string>& labels,
                                   const std::vector<std::string>& subjects, const ProtocolOptions& options = {});

/// Index of the candidate with the best mean selection score under leave_one_subject_out.
int choose_candidate(const std::vector<RowMatrix>& candidates, const std::vector<std::string>& labels,
                     const std::vector<std::string>& subjects, const ProtocolOptions& options = {});

struct NestedFold {
  int chosen = 0;     ///< candidate chosen without this fold
  FoldScores scores;  ///< its scores on this fold
};

struct NestedSelection {
  std::vector<NestedFold> folds;
  FoldScores mean, worst;
};

/// Throws InvalidArgument, naming the subjects, unless the nested protocol can run on clips of
/// these subjects: at least three subjects, and 3 clips outside every two of them.
void check_nested_subjects(const std::vector<std::string>& subjects);

/// The nested protocol (file comment).
NestedSelection nested_selection(const std::vector<RowMatrix>& candidates, const std::vector<std::string>& labels,
                                 const std::vector<std::string>& subjects, const ProtocolOptions& options = {});

}  // namespace lieshape::study
