#include "analysis/feature_distance_matrix.hpp"

#include <algorithm>
#include <string>

#include "signature/curve_signature.hpp"

namespace lieshape::analysis {

std::vector<VectorXd> normalized_features(const std::vector<VectorXd>& features) {
  std::vector<VectorXd> unit;
  unit.reserve(features.size());
  for (size_t i = 0; i < features.size(); ++i) {
    if (features[i].size() != features.front().size())
      throw DimensionMismatch("feature vector " + std::to_string(i) + " has length " +
                              std::to_string(features[i].size()) + ", vector 0 has " +
                              std::to_string(features.front().size()));
    unit.push_back(signature::unit_log_signature(features[i], "feature vector " + std::to_string(i)));
  }
  return unit;
}

RowMatrix normalized_feature_distance_matrix(const std::vector<VectorXd>& features,
                                             const DistanceMatrixOptions& matrix) {
  const std::vector<VectorXd> unit = normalized_features(features);
  return distance_matrix(
      static_cast<int>(features.size()),
      [&](int i, int j) { return unit_feature_distance(unit[static_cast<size_t>(i)], unit[static_cast<size_t>(j)]); },
      matrix);
}

RowMatrix mirror_invariant_feature_distance_matrix(const std::vector<VectorXd>& features,
                                                   const std::vector<VectorXd>& mirrored,
                                                   const DistanceMatrixOptions& matrix) {
  if (mirrored.size() != features.size())
    throw DimensionMismatch(std::to_string(mirrored.size()) + " mirrored feature vectors for " +
                            std::to_string(features.size()) + " feature vectors (one per object)");
  std::vector<VectorXd> all = features;
  all.insert(all.end(), mirrored.begin(), mirrored.end());
  const std::vector<VectorXd> unit = normalized_features(all);
  const size_t n = features.size();
  return distance_matrix(
      static_cast<int>(n),
      [&](int i, int j) {
        const VectorXd& a = unit[static_cast<size_t>(i)];
        return std::min(unit_feature_distance(a, unit[static_cast<size_t>(j)]),
                        unit_feature_distance(a, unit[n + static_cast<size_t>(j)]));
      },
      matrix);
}

}  // namespace lieshape::analysis
