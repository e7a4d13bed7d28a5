#include "analysis/feature_distance_matrix.hpp"

#include <string>

namespace lieshape::analysis {

namespace {

VectorXd normalized(const VectorXd& v, const std::string& what) {
  if (!v.allFinite()) throw InvalidArgument(what + " has a non-finite entry");
  const double norm = v.norm();
  if (!(norm > 0.0)) throw InvalidArgument(what + " has norm 0; (4.28) needs a non-zero vector");
  return v / norm;
}

}  // namespace

double normalized_euclidean_distance(const VectorXd& a, const VectorXd& b) {
  if (a.size() != b.size())
    throw DimensionMismatch("feature vectors of lengths " + std::to_string(a.size()) + " and " +
                            std::to_string(b.size()));
  return (normalized(a, "first feature vector") - normalized(b, "second feature vector")).norm();
}

RowMatrix normalized_feature_distance_matrix(const std::vector<VectorXd>& features,
                                             const DistanceMatrixOptions& matrix) {
  std::vector<VectorXd> unit;
  unit.reserve(features.size());
  for (size_t i = 0; i < features.size(); ++i) {
    if (features[i].size() != features.front().size())
      throw DimensionMismatch("feature vector " + std::to_string(i) + " has length " +
                              std::to_string(features[i].size()) + ", vector 0 has " +
                              std::to_string(features.front().size()));
    unit.push_back(normalized(features[i], "feature vector " + std::to_string(i)));
  }
  return distance_matrix(
      static_cast<int>(features.size()),
      [&](int i, int j) { return (unit[static_cast<size_t>(i)] - unit[static_cast<size_t>(j)]).norm(); },
      matrix);
}

}  // namespace lieshape::analysis
