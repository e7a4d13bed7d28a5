#pragma once
/// \file adjusted_rand_index.hpp
/// Adjusted Rand index (Hubert & Arabie 1985) between two labelings of the same points, as
/// sklearn.metrics.adjusted_rand_score computes it from the pair confusion matrix:
/// ARI = 2 (TP TN - FN FP) / ((TP + FN)(FN + TN) + (TP + FP)(FP + TN)), and 1 when FN = FP = 0
/// (identical partitions, including the degenerate all-in-one / all-singletons cases).
/// Invariant under renaming labels; 1 for identical partitions, about 0 for random ones.
#include <vector>

namespace lieshape::analysis {

/// Throws InvalidArgument if the labelings differ in length or are empty.
double adjusted_rand_index(const std::vector<int>& a, const std::vector<int>& b);

}  // namespace lieshape::analysis
