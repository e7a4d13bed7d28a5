#include "analysis/analysis_pipeline.hpp"

#include <algorithm>
#include <set>
#include <unordered_map>

#include "analysis/adjusted_rand_index.hpp"
#include "analysis/distance_matrix.hpp"
#include "analysis/pca_cosine.hpp"
#include "analysis/silhouette.hpp"
#include "core/error.hpp"
#include "core/user_text.hpp"

namespace lieshape::analysis {

namespace {

std::optional<double> silhouette_if_defined(const RowMatrix& D, const std::vector<int>& labels) {
  const std::set<int> distinct(labels.begin(), labels.end());
  const auto clusters = static_cast<Eigen::Index>(distinct.size());
  if (clusters < 2 || clusters > D.rows() - 1) return std::nullopt;
  return silhouette_score(D, labels);
}

ClusteringSummary summarise(const RowMatrix& D, KMedoidsResult clustering, const std::vector<int>& truth) {
  ClusteringSummary s;
  s.silhouette = silhouette_if_defined(D, clustering.labels);
  s.adjusted_rand_index = adjusted_rand_index(truth, clustering.labels);
  s.clustering = std::move(clustering);
  return s;
}

double subset_count(int n, int k) {
  double c = 1.0;
  for (int i = 1; i <= k; ++i) c = c * (n - k + i) / i;
  return c;
}

}  // namespace

std::vector<int> encode_labels(const std::vector<std::string>& names) {
  std::unordered_map<std::string, int> code;
  std::vector<int> out;
  out.reserve(names.size());
  for (const auto& name : names) out.push_back(code.emplace(name, static_cast<int>(code.size())).first->second);
  return out;
}

MatrixAnalysis analyze_matrix(const RowMatrix& D, const std::vector<int>& true_labels,
                              const AnalysisOptions& options) {
  validate_distance_matrix(D, "analyze");
  const int n = static_cast<int>(D.rows());
  if (static_cast<int>(true_labels.size()) != n)
    throw InvalidArgument("analyze: " + std::to_string(true_labels.size()) + " labels for " +
                          std::to_string(n) + " motions");
  MatrixAnalysis m;
  m.distances = D;
  m.silhouette_true_labels = silhouette_if_defined(D, true_labels);
  KMedoidsOptions km;
  km.k = options.k;
  km.init = options.init;
  km.seed = options.seed;
  m.fasterpam = summarise(D, fasterpam(D, km), true_labels);
  if (options.exhaustive_pam_limit > 0 &&
      subset_count(n, options.k) <= static_cast<double>(options.exhaustive_pam_limit))
    m.exhaustive_pam = summarise(D, exhaustive_pam(D, options.k, options.exhaustive_pam_limit), true_labels);
  m.mds = classical_mds(D, options.mds_dimensions);
  return m;
}

AnalysisReport analyze_distance_matrix(const RowMatrix& D, const std::vector<int>& true_labels,
                                       const AnalysisOptions& options) {
  validate_distance_matrix(D, "analyze");
  const Eigen::Index n = D.rows();
  if (n < 2) throw InvalidArgument("analyze: the matrix has " + std::to_string(n) + " motion; an analysis needs at least 2");
  Eigen::Index i = 0, j = 0;
  const double largest = D.maxCoeff(&i, &j);
  if (largest == 0.0)
    throw InvalidArgument("analyze: every distance is 0 (the motions are all the same), so there is nothing to analyse");
  // cMDS (5.3) squares the distances and PCA-cosine their inner products: keep both finite.
  if (largest > 1e150)
    throw InvalidArgument("analyze: the distance " + format_number(largest) + " between the motions of rows " +
                          std::to_string(std::min(i, j)) + " and " + std::to_string(std::max(i, j)) +
                          " (zero-based) is above 1e150, too large for the squared distances of cMDS (5.4); rescale "
                          "the matrix");
  AnalysisReport r;
  r.options = options;
  r.raw = analyze_matrix(D, true_labels, options);
  r.pca_cosine = analyze_matrix(pca_cosine_distances(D, options.pca_components), true_labels, options);
  return r;
}

}  // namespace lieshape::analysis
