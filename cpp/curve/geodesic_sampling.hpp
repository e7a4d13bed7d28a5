#pragma once
/// \file geodesic_sampling.hpp
/// The piecewise-geodesic curve (3.1) sampled at many non-decreasing parameters, together with the
/// segment logarithms of the new samples (discrete_curve.hpp: xi_k = log(c_{k+1} c_k^{-1})), at
/// one exponential per sample and almost no logarithms: what the resolution policy's resampling
/// and the DP's warp c2 o phi need before their SRVTs.
///
/// On segment k of c, c(t) = exp(u xi_k) c_k with u = (t - s_k) / (s_{k+1} - s_k) (3.3), so two
/// samples on one segment, at u0 <= u1, have the segment logarithm (u1 - u0) xi_k exactly. Only a
/// pair of samples on either side of a knot of c needs a logarithm of its own (computed as
/// segment_log does). The values agree with segment_logs() of the sampled curve up to rounding.
#include "curve/discrete_curve.hpp"

namespace lieshape::curve {

struct SampledCurve {
  DiscreteCurve curve;
  RowMatrix logs;  ///< segment_logs(curve), by the rule above
};

/// c at t[0..n) (non-decreasing, in [0, 1]) on `grid` (n values), given logs = segment_logs(c).
/// Throws InvalidArgument for t outside [0, 1] or decreasing, DimensionMismatch for sizes.
SampledCurve sample_with_logs(const DiscreteCurve& c, const RowMatrix& logs, const VectorXd& t, const VectorXd& grid);

}  // namespace lieshape::curve
