#pragma once
/// \file srvt.hpp
/// Square-root velocity transform of discrete curves (thesis 2.12, 3.8-3.14).
///
/// Conventions (tested in tests/cpp/test_srvt.cpp):
///  - q is piecewise constant: q_k on segment [s_k, s_{k+1}), one row per segment.
///  - q is stored in the weighted coordinates of `metric` (lie/algebra_metric.hpp), so the
///    Euclidean norm of a row is the algebra norm and L2 distances need no further weights.
///  - Normalisation Product (2.12, 3.8): q_k = eta_k / sqrt(||eta_k||) over all of G^n.
///    Normalisation PerFactor: each factor's block on its own, q_{k,i} = eta_{k,i}/sqrt(||eta_{k,i}||)
///    (what the thesis's code does for motion capture, with the Frobenius metric).
///  - With a separate normalization_metric N, q = W eta / sqrt(N(eta)) (W: weighted coordinates
///    of `metric`); the inverse is eta = u N(u) with u = W^{-1} q.
///  - Zero velocity: a block whose sqrt(norm) is <= zero_tolerance is left unscaled (the thesis's
///    code uses 1e-6); with the default 0 only exact zeros are, so q = 0 where eta = 0 and no
///    division by zero happens.
#include <optional>

#include "core/types.hpp"
#include "curve/discrete_curve.hpp"
#include "lie/algebra_metric.hpp"

namespace lieshape::srvt {

using curve::DiscreteCurve;
using lie::AlgebraMetric;
using lie::ProductGroup;

enum class SrvtNormalization { Product, PerFactor };

struct SrvtOptions {
  SrvtNormalization normalization = SrvtNormalization::Product;
  /// The metric of the L2 distances: q is stored in its weighted coordinates.
  AlgebraMetric metric = AlgebraMetric::euclidean();
  double zero_tolerance = 0.0;
  /// The norm used in the division q = eta / sqrt(||eta||) when it differs from `metric`.
  /// The thesis's code divides by the Frobenius norm but compares vee coordinates Euclidean-ly:
  /// metric = euclidean(), normalization_metric = frobenius(). Unset: `metric`.
  std::optional<AlgebraMetric> normalization_metric;
};

/// A piecewise-constant SRVT: q.row(k) holds on [grid[k], grid[k+1]).
struct Srvt {
  ProductGroup group;
  VectorXd grid;
  RowMatrix q;
  SrvtOptions options;
};

/// SRVT of the right logarithmic derivatives `eta` (rows in vee coordinates) on `grid`.
Srvt srvt_from_velocities(const ProductGroup& group, const VectorXd& grid, const RowMatrix& eta,
                          const SrvtOptions& options = {});
/// SRVT from segment logarithms xi_k (curve::segment_logs): eta_k = xi_k / (s_{k+1} - s_k) (3.4).
Srvt srvt_from_logs(const ProductGroup& group, const VectorXd& grid, RowMatrix logs, const SrvtOptions& options = {});
/// SRVT of a discrete curve: eta by (3.4), then (3.8).
Srvt srvt(const DiscreteCurve& c, const SrvtOptions& options = {});

/// Velocities eta_k = q_k ||q_k|| (blockwise for PerFactor), back in vee coordinates.
RowMatrix velocities_from_srvt(const Srvt& q);

/// Inverse SRVT (3.10)-(3.14): c_{k+1} = exp((s_{k+1} - s_k) eta_k) c_k with c_0 = `start`.
DiscreteCurve inverse_srvt(const Srvt& q, const lie::ProductElement& start);
/// Inverse SRVT starting at the identity.
DiscreteCurve inverse_srvt(const Srvt& q);

}  // namespace lieshape::srvt
