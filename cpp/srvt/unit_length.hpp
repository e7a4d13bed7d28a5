#pragma once
/// \file unit_length.hpp
/// Rescaling a curve to unit SRVT length: ||q||_L2^2 = int ||eta|| ds = 1 (with PerFactor
/// normalisation the factors' norms are summed). The curve keeps its start and the direction of
/// every velocity; only its speed changes, c_{k+1} = exp(alpha (s_{k+1} - s_k) eta_k) c_k with
/// alpha = 1 / ||q||^2. Comparing rescaled curves compares shapes independently of how much (how
/// vigorously) each moves.
#include "srvt/srvt.hpp"

namespace lieshape::srvt {

/// The rescaled curve. Throws InvalidArgument if the curve does not move (||q|| = 0).
DiscreteCurve unit_length_curve(const DiscreteCurve& c, const SrvtOptions& options);

}  // namespace lieshape::srvt
