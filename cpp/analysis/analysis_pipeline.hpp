#pragma once
/// \file analysis_pipeline.hpp
/// Chapter 5.3's post-processing of one distance matrix, as `lieshape analyze` reports it: for the
/// raw matrix and for its PCA-cosine matrix (pca_cosine.hpp) -- silhouette with the true labels
/// (5.7), k-medoids by FasterPAM (and by exhaustive PAM when C(n, k) is small) with the
/// silhouette of its labels and the adjusted Rand index against the true labels, and classical
/// MDS coordinates (5.3-5.6) with the most negative eigenvalue.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "analysis/classical_mds.hpp"
#include "analysis/kmedoids.hpp"

namespace lieshape::analysis {

/// Maps label names to 0, 1, ... in order of first appearance.
std::vector<int> encode_labels(const std::vector<std::string>& names);

struct AnalysisOptions {
  int pca_components = 4;
  int k = 5;
  KMedoidsInit init = KMedoidsInit::Build;
  std::uint64_t seed = 0;
  int mds_dimensions = 2;
  /// Exhaustive PAM is run too when C(n, k) is at most this (0 disables it).
  std::uint64_t exhaustive_pam_limit = 2'000'000;
};

struct ClusteringSummary {
  KMedoidsResult clustering;
  /// Silhouette of the clustering's labels; empty when it has fewer than 2 or more than n - 1
  /// clusters (silhouette undefined).
  std::optional<double> silhouette;
  double adjusted_rand_index = 0.0;
};

struct MatrixAnalysis {
  RowMatrix distances;
  std::optional<double> silhouette_true_labels;
  ClusteringSummary fasterpam;
  std::optional<ClusteringSummary> exhaustive_pam;
  ClassicalMds mds;
};

struct AnalysisReport {
  AnalysisOptions options;
  MatrixAnalysis raw;
  MatrixAnalysis pca_cosine;
};

/// Runs the pipeline. `true_labels` has one entry per row of D. Throws InvalidArgument for a bad D
/// (validate_distance_matrix), wrong label count, k or PCA components outside [1, n], or mds
/// dimensions outside [1, n].
AnalysisReport analyze_distance_matrix(const RowMatrix& D, const std::vector<int>& true_labels,
                                       const AnalysisOptions& options = {});

/// The part of the pipeline for one matrix (used for raw and PCA-cosine alike).
MatrixAnalysis analyze_matrix(const RowMatrix& D, const std::vector<int>& true_labels,
                              const AnalysisOptions& options);

}  // namespace lieshape::analysis
