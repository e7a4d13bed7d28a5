#pragma once
/// \file signature_steps.hpp
/// The log-signature of a piecewise-linear path computed in the thesis's order and kept step by
/// step, for teaching: the increments Δ_k, each segment's signature exp(Δ_k) (4.7), the running
/// product S_k = exp(Δ_1) ⊗ ... ⊗ exp(Δ_k) (Chen's identity, 4.8-4.9), log S (4.19) as a tensor,
/// and its Lyndon coordinates (lyndon_basis.hpp). The steps use the same tensor operations as
/// path_signature / log_signature, so the final values equal theirs (tested).
#include <vector>

#include "core/types.hpp"
#include "signature/tensor_algebra.hpp"

namespace lieshape::signature {

/// Paths with more points, or algebras with more coefficients, are refused (every step is kept).
inline constexpr int kMaxStepPoints = 64;
inline constexpr std::size_t kMaxStepCoefficients = 4096;

struct SignatureSteps {
  int dim = 0, level = 0;
  RowMatrix increments;                      ///< Δ_k = x_k - x_{k-1}, one per row
  std::vector<TruncatedTensor> segments;     ///< exp(Δ_k)
  std::vector<TruncatedTensor> partial;      ///< S_k, k = 1 .. N (S_N: the signature)
  TruncatedTensor log;                       ///< log S_N
  VectorXd lyndon;                           ///< Lyndon coordinates of log S_N (4.19)
  explicit SignatureSteps(const TensorShape& shape) : log(shape) {}
};

/// Throws InvalidArgument for fewer than 2 points, more than kMaxStepPoints, non-finite entries
/// or level < 1; ResourceLimit above kMaxStepCoefficients coefficients.
SignatureSteps signature_steps(const RowMatrix& points, int level);

}  // namespace lieshape::signature
