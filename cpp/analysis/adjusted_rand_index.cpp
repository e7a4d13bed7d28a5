#include "analysis/adjusted_rand_index.hpp"

#include <cstdint>
#include <map>
#include <string>
#include <utility>

#include "core/error.hpp"

namespace lieshape::analysis {

double adjusted_rand_index(const std::vector<int>& a, const std::vector<int>& b) {
  if (a.size() != b.size())
    throw InvalidArgument("adjusted Rand index: labelings of " + std::to_string(a.size()) + " and " +
                          std::to_string(b.size()) + " points");
  if (a.empty()) throw InvalidArgument("adjusted Rand index: empty labelings");
  // Contingency table and marginals; pair counts in exact integers.
  std::map<std::pair<int, int>, std::int64_t> joint;
  std::map<int, std::int64_t> count_a, count_b;
  for (size_t i = 0; i < a.size(); ++i) {
    ++joint[{a[i], b[i]}];
    ++count_a[a[i]];
    ++count_b[b[i]];
  }
  const auto n = static_cast<std::int64_t>(a.size());
  std::int64_t sum_joint_sq = 0, sum_a_sq = 0, sum_b_sq = 0;
  for (const auto& [key, c] : joint) sum_joint_sq += c * c;
  for (const auto& [key, c] : count_a) sum_a_sq += c * c;
  for (const auto& [key, c] : count_b) sum_b_sq += c * c;
  // Ordered-pair counts, as sklearn.metrics.cluster.pair_confusion_matrix.
  const std::int64_t tp = sum_joint_sq - n;
  const std::int64_t fp = sum_a_sq - sum_joint_sq;  // together in a, apart in b
  const std::int64_t fn = sum_b_sq - sum_joint_sq;  // apart in a, together in b
  const std::int64_t tn = n * n - fp - fn - sum_joint_sq;
  if (fn == 0 && fp == 0) return 1.0;
  const double num = 2.0 * (static_cast<double>(tp) * static_cast<double>(tn) -
                            static_cast<double>(fn) * static_cast<double>(fp));
  const double den = static_cast<double>(tp + fn) * static_cast<double>(fn + tn) +
                     static_cast<double>(tp + fp) * static_cast<double>(fp + tn);
  return num / den;
}

}  // namespace lieshape::analysis
