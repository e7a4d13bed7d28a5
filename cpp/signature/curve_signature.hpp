#pragma once
/// \file curve_signature.hpp
/// Signatures and log-signatures of discrete curves in G^n and the distance d_sig* (4.28).
///
/// Conventions (tested in tests/cpp/test_signature_curve.cpp):
///  - The curve is first moved to start at the identity, c* = c c_0^{-1} (4.28, 2.15).
///  - LogSignatureInput::Increments (the text, 4.10-4.13): the path in g^n = R^{dim} whose k-th
///    increment is (s_{k+1} - s_k) eta_k, eta_k the right log-derivative (3.4) of c*; its
///    signature is the product of exp_(x)((s_{k+1} - s_k) eta_k) (4.13, 4.9).
///  - LogSignatureInput::ThesisVelocityPoints (the thesis's code, ../shared/reference/README.md):
///    the rows eta_0 .. eta_{N-1} themselves are taken as the points of a piecewise-linear path
///    (increments eta_{k+1} - eta_k); a two-sample curve then has a trivial signature.
///  - The algebra coordinates are vee coordinates, factor-major (product_group.hpp); with
///    `metric.rotation_weight` = w the rotational coordinates are multiplied by sqrt(w) first
///    (algebra_metric.hpp; w = 2 is the Frobenius weighting of SE(3), 2.45). Default w = 1.
///  - Augmentations, applied to those increments x_k (rows) in this order: `time_augmented`
///    appends the coordinate t with increment s_{k+1} - s_k (Increments) or 1/(rows) (thesis
///    mode), so the path never retraces itself and its length in time enters the signature;
///    `lead_lag` replaces each step x_k by the two steps (x_k, 0) and (0, x_k) in R^{2 dim}
///    (lead and lag copies; its level-2 terms carry the quadratic variation). The path dimension
///    is dim, +1 with time, times 2 with lead-lag (the time coordinate is then doubled too).
///  - d_sig*(c1, c2) = || a/|a| - b/|b| ||_2 with a, b the Lyndon log-signatures (4.28); it is
///    undefined (InvalidArgument) when a log-signature is zero up to rounding (a constant curve,
///    or in the thesis mode a curve with constant velocity): |LS| <= 1e-12 max(l, l^L), l the
///    length of the path plus the largest norm of its points.
#include <string>
#include <vector>

#include "core/types.hpp"
#include "curve/discrete_curve.hpp"
#include "lie/algebra_metric.hpp"
#include "signature/tensor_algebra.hpp"

namespace lieshape::signature {

enum class LogSignatureInput { Increments, ThesisVelocityPoints };

struct CurveSignatureOptions {
  int level = 3;
  LogSignatureInput input = LogSignatureInput::Increments;
  lie::AlgebraMetric metric = lie::AlgebraMetric::euclidean();
  bool time_augmented = false;
  bool lead_lag = false;
  /// Dimension of the signature path for a curve in `group` (see the file comment).
  int path_dim(const lie::ProductGroup& group) const {
    return (group.dim() + (time_augmented ? 1 : 0)) * (lead_lag ? 2 : 1);
  }
};

/// The increments of the R^{dim} path whose signature represents the curve (see file comment).
RowMatrix curve_path_increments(const curve::DiscreteCurve& c, const CurveSignatureOptions& options);

/// Signature of the curve (file comment), truncated at options.level.
TruncatedTensor curve_signature(const curve::DiscreteCurve& c, const CurveSignatureOptions& options);

/// Lyndon-basis log-signature of the curve (log_signature.hpp order).
VectorXd curve_log_signature(const curve::DiscreteCurve& c, const CurveSignatureOptions& options);

/// LS/|LS|, the normalisation of (4.28). Throws InvalidArgument naming `what` if LS is zero or
/// not finite.
VectorXd unit_log_signature(const VectorXd& ls, const std::string& what);

/// || a/|a| - b/|b| ||_2 (4.28), the one copy of the formula. Throws DimensionMismatch for different sizes, InvalidArgument
/// if a vector is zero or not finite.
double normalized_signature_distance(const VectorXd& a, const VectorXd& b);

/// d_sig*(c1, c2) (4.28).
double signature_distance(const curve::DiscreteCurve& c1, const curve::DiscreteCurve& c2,
                          const CurveSignatureOptions& options);

}  // namespace lieshape::signature
