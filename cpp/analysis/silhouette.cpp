#include "analysis/silhouette.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <string>

#include "analysis/distance_matrix.hpp"
#include "core/error.hpp"

namespace lieshape::analysis {

VectorXd silhouette_samples(const RowMatrix& D, const std::vector<int>& labels) {
  validate_distance_matrix(D, "silhouette");
  const Eigen::Index n = D.rows();
  if (static_cast<Eigen::Index>(labels.size()) != n)
    throw InvalidArgument("silhouette: " + std::to_string(labels.size()) + " labels for " +
                          std::to_string(n) + " points");
  std::map<int, int> cluster_of_label;
  for (int l : labels) cluster_of_label.emplace(l, static_cast<int>(cluster_of_label.size()));
  const int clusters = static_cast<int>(cluster_of_label.size());
  if (clusters < 2 || clusters > n - 1)
    throw InvalidArgument("silhouette: " + std::to_string(clusters) + " distinct labels for " +
                          std::to_string(n) + " points; needs 2 <= labels <= n - 1");
  std::vector<int> cluster(static_cast<size_t>(n));
  std::vector<int> size(static_cast<size_t>(clusters), 0);
  for (Eigen::Index i = 0; i < n; ++i) {
    cluster[static_cast<size_t>(i)] = cluster_of_label[labels[static_cast<size_t>(i)]];
    ++size[static_cast<size_t>(cluster[static_cast<size_t>(i)])];
  }
  VectorXd s(n);
  std::vector<double> sum(static_cast<size_t>(clusters));
  for (Eigen::Index i = 0; i < n; ++i) {
    std::fill(sum.begin(), sum.end(), 0.0);
    for (Eigen::Index j = 0; j < n; ++j) sum[static_cast<size_t>(cluster[static_cast<size_t>(j)])] += D(i, j);
    const int own = cluster[static_cast<size_t>(i)];
    if (size[static_cast<size_t>(own)] == 1) {
      s[i] = 0.0;
      continue;
    }
    const double a = sum[static_cast<size_t>(own)] / (size[static_cast<size_t>(own)] - 1);
    double b = std::numeric_limits<double>::infinity();
    for (int c = 0; c < clusters; ++c)
      if (c != own) b = std::min(b, sum[static_cast<size_t>(c)] / size[static_cast<size_t>(c)]);
    const double denom = std::max(a, b);
    s[i] = denom > 0.0 ? (b - a) / denom : 0.0;
  }
  return s;
}

double silhouette_score(const RowMatrix& D, const std::vector<int>& labels) {
  return silhouette_samples(D, labels).mean();
}

}  // namespace lieshape::analysis
