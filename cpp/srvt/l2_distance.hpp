#pragma once
/// \file l2_distance.hpp
/// L2 distances between piecewise-constant SRVTs and the pseudometrics d_P, d_P* (thesis 2.13,
/// 2.16). SRVTs on different grids are compared exactly by merging their breakpoints.
#include "srvt/srvt.hpp"

namespace lieshape::srvt {

/// sqrt( int_0^1 ||a(t) - b(t)||^2 dt ) for piecewise-constant a, b (grids may differ).
/// Throws DimensionMismatch if groups, dimensions or metrics differ.
double l2_distance(const Srvt& a, const Srvt& b);

/// d_P(c0, c1) = ||R(c0) - R(c1)||_L2, (2.13).
double d_P(const DiscreteCurve& c0, const DiscreteCurve& c1, const SrvtOptions& options = {});

/// d_P*(c0, c1): both curves right-translated to start at the identity first, (2.16). The SRVT
/// is invariant under right translation, so this equals d_P; it is kept as its own name because
/// it is the thesis's quantity.
double d_P_star(const DiscreteCurve& c0, const DiscreteCurve& c1, const SrvtOptions& options = {});

}  // namespace lieshape::srvt
