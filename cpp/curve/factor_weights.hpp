#pragma once
/// \file factor_weights.hpp
/// Per-factor (per-joint) weights on a curve in G^n: every factor moves along the same path at
/// w_i times its speed, c_{k+1} = exp((s_{k+1} - s_k) W eta_k) c_k with W = diag(w_i) on the
/// factor blocks of eta_k (3.4), starting at c_0. The right log-derivatives become exactly W eta_k
/// (while |w_i (s_{k+1} - s_k) eta_k| < pi per rotation), so the SRVT of factor i is scaled by
/// sqrt(w_i) (3.8) and its share of the squared L2 distance by w_i; log-signature increments
/// (4.13) are scaled by w_i. Weight 1 leaves a factor unchanged, 0 stops it.
#include "curve/discrete_curve.hpp"

namespace lieshape::curve {

/// Throws DimensionMismatch unless there is one weight per factor, InvalidArgument for a weight
/// that is negative or not finite.
DiscreteCurve weight_factors(const DiscreteCurve& c, const VectorXd& weights);

}  // namespace lieshape::curve
