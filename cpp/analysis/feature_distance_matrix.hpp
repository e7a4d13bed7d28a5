#pragma once
/// \file feature_distance_matrix.hpp
/// Distance matrices from one feature vector per object (e.g. a curve's log-signature), with the
/// normalised Euclidean distance of thesis (4.28), signature::normalized_signature_distance.
#include <vector>

#include "analysis/distance_matrix.hpp"

namespace lieshape::analysis {

/// Every vector divided by its norm, the step (4.28) does once per object; afterwards the pair
/// distance is ||unit[i] - unit[j]||. Errors (naming the index) as below.
std::vector<VectorXd> normalized_features(const std::vector<VectorXd>& features);

/// (4.28) between two vectors already divided by their norms.
inline double unit_feature_distance(const VectorXd& unit_a, const VectorXd& unit_b) { return (unit_a - unit_b).norm(); }

/// D(i, j) = (4.28) between features[i] and features[j]. Every vector is validated and
/// normalised once (errors name the index), then pairs run through distance_matrix().
RowMatrix normalized_feature_distance_matrix(const std::vector<VectorXd>& features,
                                             const DistanceMatrixOptions& matrix = {});

/// Mirror invariance (mocap/mirror.hpp): D(i, j) = min((4.28)(f_i, f_j), (4.28)(f_i, m_j)), where
/// m_j = mirrored[j] are the features of object j's mirror (one per object; errors name the
/// index, the mirrored ones as "feature vector n + j"), for i < j, and D(j, i) = D(i, j) -- as
/// study::StudyPairs. (4.28) on Lyndon coordinates is not exactly mirror symmetric: the mirror's
/// signed permutation of the letters is not orthogonal on the Lyndon basis, so (4.28)(f_j, m_i)
/// can differ from (4.28)(f_i, m_j) (by 0.7% on two CMU walks).
RowMatrix mirror_invariant_feature_distance_matrix(const std::vector<VectorXd>& features,
                                                   const std::vector<VectorXd>& mirrored,
                                                   const DistanceMatrixOptions& matrix = {});

}  // namespace lieshape::analysis
