#include "study/leave_one_subject_out.hpp"

#include <algorithm>
#include <limits>
#include <set>

#include "analysis/adjusted_rand_index.hpp"
#include "analysis/analysis_pipeline.hpp"
#include "analysis/distance_matrix.hpp"
#include "analysis/kmedoids.hpp"
#include "analysis/pca_cosine.hpp"
#include "analysis/silhouette.hpp"
#include "core/error.hpp"

namespace lieshape::study {

std::string cmu_subject(const std::string& amc_name) {
  const std::string file = amc_name.substr(amc_name.find_last_of("/\\") + 1);
  const auto cut = file.find('_');
  if (cut == std::string::npos || cut == 0)
    throw InvalidArgument("clip '" + amc_name +
                          "': no CMU subject prefix (expected a file name like 16_05.amc, subject 16)");
  return file.substr(0, cut);
}

namespace {

std::vector<std::string> distinct_in_order(const std::vector<std::string>& v) {
  std::vector<std::string> out;
  for (const auto& x : v)
    if (std::find(out.begin(), out.end(), x) == out.end()) out.push_back(x);
  return out;
}

void check_sizes(const RowMatrix& D, const std::vector<std::string>& labels, const std::vector<std::string>& subjects) {
  analysis::validate_distance_matrix(D, "leave-one-subject-out");
  if (static_cast<Eigen::Index>(labels.size()) != D.rows() || static_cast<Eigen::Index>(subjects.size()) != D.rows())
    throw InvalidArgument("leave-one-subject-out: " + std::to_string(labels.size()) + " labels and " +
                          std::to_string(subjects.size()) + " subjects for " + std::to_string(D.rows()) + " clips");
  if (distinct_in_order(subjects).size() < 2)
    throw InvalidArgument("leave-one-subject-out needs clips of at least two subjects");
  if (distinct_in_order(labels).size() < 2) throw InvalidArgument("leave-one-subject-out needs at least two labels");
}

// Mean silhouette over the clips in `test`.
double mean_silhouette(const RowMatrix& D, const std::vector<int>& labels, const std::vector<int>& test) {
  const VectorXd s = analysis::silhouette_samples(D, labels);
  double sum = 0.0;
  for (int i : test) sum += s[i];
  return sum / static_cast<double>(test.size());
}

// k-medoids on the train block, test clips to their nearest medoid, ARI over all clips.
double placed_ari(const RowMatrix& D, const std::vector<int>& labels, const std::vector<int>& train, int k) {
  const auto m = static_cast<Eigen::Index>(train.size());
  RowMatrix block(m, m);
  for (Eigen::Index r = 0; r < m; ++r)
    for (Eigen::Index c = 0; c < m; ++c) block(r, c) = D(train[size_t(r)], train[size_t(c)]);
  analysis::KMedoidsOptions km;
  km.k = std::min<int>(k, static_cast<int>(m));
  const analysis::KMedoidsResult fit = analysis::fasterpam(block, km);
  std::vector<int> medoids;
  for (int mi : fit.medoids) medoids.push_back(train[static_cast<size_t>(mi)]);
  return analysis::adjusted_rand_index(labels, analysis::assign_to_medoids(D, medoids).labels);
}

RowMatrix restrict(const RowMatrix& D, const std::vector<int>& keep) {
  const auto m = static_cast<Eigen::Index>(keep.size());
  RowMatrix out(m, m);
  for (Eigen::Index r = 0; r < m; ++r)
    for (Eigen::Index c = 0; c < m; ++c) out(r, c) = D(keep[size_t(r)], keep[size_t(c)]);
  return out;
}

template <class T>
std::vector<T> pick(const std::vector<T>& v, const std::vector<int>& keep) {
  std::vector<T> out;
  for (int i : keep) out.push_back(v[static_cast<size_t>(i)]);
  return out;
}

void summarise(const std::vector<FoldScores>& folds, FoldScores& mean, FoldScores& worst) {
  mean = {"mean", 0, 0, 0, 0, 0};
  const double inf = std::numeric_limits<double>::infinity();
  worst = {"worst", 0, inf, inf, inf, inf};
  for (const FoldScores& f : folds) {
    mean.clips += f.clips;
    mean.silhouette_raw += f.silhouette_raw / double(folds.size());
    mean.silhouette_pca += f.silhouette_pca / double(folds.size());
    mean.ari_raw += f.ari_raw / double(folds.size());
    mean.ari_pca += f.ari_pca / double(folds.size());
    worst.clips = std::max(worst.clips, f.clips);
    worst.silhouette_raw = std::min(worst.silhouette_raw, f.silhouette_raw);
    worst.silhouette_pca = std::min(worst.silhouette_pca, f.silhouette_pca);
    worst.ari_raw = std::min(worst.ari_raw, f.ari_raw);
    worst.ari_pca = std::min(worst.ari_pca, f.ari_pca);
  }
}

}  // namespace

FoldScores score_fold(const RowMatrix& D, const std::vector<std::string>& labels,
                      const std::vector<std::string>& subjects, const std::string& held_out,
                      const ProtocolOptions& options) {
  check_sizes(D, labels, subjects);
  std::vector<int> test, train;
  for (size_t i = 0; i < subjects.size(); ++i) (subjects[i] == held_out ? test : train).push_back(static_cast<int>(i));
  if (test.empty()) throw InvalidArgument("leave-one-subject-out: no clip of subject '" + held_out + "'");
  if (train.size() < 3)
    throw InvalidArgument("leave-one-subject-out: only " + std::to_string(train.size()) +
                          " clips outside subject '" + held_out + "' (the scores need at least 3)");
  const std::vector<int> codes = analysis::encode_labels(labels);
  const int k = static_cast<int>(distinct_in_order(labels).size());
  FoldScores f;
  f.subject = held_out;
  f.clips = static_cast<int>(test.size());
  f.silhouette_raw = mean_silhouette(D, codes, test);
  f.ari_raw = placed_ari(D, codes, train, k);
  const RowMatrix P = analysis::pca_cosine_distances_fitted_on(
      D, std::max(1, std::min<int>(options.pca_components, static_cast<int>(train.size()) - 1)), train);
  f.silhouette_pca = mean_silhouette(P, codes, test);
  f.ari_pca = placed_ari(P, codes, train, k);
  return f;
}

ScoreSummary leave_one_subject_out(const RowMatrix& D, const std::vector<std::string>& labels,
                                   const std::vector<std::string>& subjects, const ProtocolOptions& options) {
  check_sizes(D, labels, subjects);
  ScoreSummary s;
  for (const std::string& subject : distinct_in_order(subjects))
    s.folds.push_back(score_fold(D, labels, subjects, subject, options));
  summarise(s.folds, s.mean, s.worst);
  return s;
}

int choose_candidate(const std::vector<RowMatrix>& candidates, const std::vector<std::string>& labels,
                     const std::vector<std::string>& subjects, const ProtocolOptions& options) {
  if (candidates.empty()) throw InvalidArgument("leave-one-subject-out: no candidates to choose from");
  int best = 0;
  double best_score = -std::numeric_limits<double>::infinity();
  for (size_t c = 0; c < candidates.size(); ++c) {
    const double score = leave_one_subject_out(candidates[c], labels, subjects, options).mean.selection_score();
    if (score > best_score) best = static_cast<int>(c), best_score = score;
  }
  return best;
}

void check_nested_subjects(const std::vector<std::string>& subjects) {
  const std::vector<std::string> order = distinct_in_order(subjects);
  if (order.size() < 3)
    throw InvalidArgument("nested leave-one-subject-out needs clips of at least three subjects");
  // The choice inside a fold leaves out a second subject: every two subjects must leave 3 clips.
  for (size_t a = 0; a < order.size(); ++a)
    for (size_t b = a + 1; b < order.size(); ++b) {
      const auto rest = std::count_if(subjects.begin(), subjects.end(),
                                      [&](const std::string& x) { return x != order[a] && x != order[b]; });
      if (rest < 3)
        throw InvalidArgument("nested leave-one-subject-out: without subjects '" + order[a] + "' and '" + order[b] +
                              "' only " + std::to_string(rest) +
                              " clips remain; choosing a method while one subject is held out scores it with "
                              "another subject left out, which needs at least 3 clips (add clips or subjects)");
    }
}

NestedSelection nested_selection(const std::vector<RowMatrix>& candidates, const std::vector<std::string>& labels,
                                 const std::vector<std::string>& subjects, const ProtocolOptions& options) {
  if (candidates.empty()) throw InvalidArgument("leave-one-subject-out: no candidates to choose from");
  for (const RowMatrix& D : candidates) check_sizes(D, labels, subjects);
  const std::vector<std::string> order = distinct_in_order(subjects);
  check_nested_subjects(subjects);
  NestedSelection out;
  std::vector<FoldScores> scores;
  for (const std::string& held_out : order) {
    std::vector<int> keep;
    for (size_t i = 0; i < subjects.size(); ++i)
      if (subjects[i] != held_out) keep.push_back(static_cast<int>(i));
    std::vector<RowMatrix> inner;
    for (const RowMatrix& D : candidates) inner.push_back(restrict(D, keep));
    NestedFold f;
    f.chosen = choose_candidate(inner, pick(labels, keep), pick(subjects, keep), options);
    f.scores = score_fold(candidates[static_cast<size_t>(f.chosen)], labels, subjects, held_out, options);
    scores.push_back(f.scores);
    out.folds.push_back(f);
  }
  summarise(scores, out.mean, out.worst);
  return out;
}

}  // namespace lieshape::study
