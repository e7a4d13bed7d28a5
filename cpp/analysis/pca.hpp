#pragma once
/// \file pca.hpp
/// Principal component analysis with sklearn.decomposition.PCA semantics (5.3.1): the rows of X
/// are samples; X is centred by its column means and decomposed by a thin SVD
/// (Eigen::BDCSVD) X_c = U S V^T; the scores are X_c V_k = U_k S_k.
///
/// Sign convention: each component (row of `components`) is flipped so that its entry of largest
/// absolute value is positive (the first such entry on ties) -- the convention of sklearn >= 1.5
/// (svd_flip with u_based_decision=False). Older sklearn flips by U's columns instead, so a
/// component and its score column may have the opposite sign there. Flipping a score column for
/// all rows changes no dot product or norm, so the cosine distances (5.1) of the thesis's
/// post-processing do not depend on the convention.
#include "core/types.hpp"

namespace lieshape::analysis {

struct PcaResult {
  /// n x k: the samples in component coordinates.
  RowMatrix scores;
  /// k x p: principal axes, one per row, unit length, in decreasing order of variance.
  RowMatrix components;
  /// The k largest variances S_i^2 / (n - 1) (sklearn's explained_variance_).
  VectorXd explained_variance;
  /// Column means of X.
  VectorXd mean;
};

/// Throws InvalidArgument for k < 1, k > min(n, p), or non-finite entries.
PcaResult pca(const RowMatrix& X, int k);

}  // namespace lieshape::analysis
