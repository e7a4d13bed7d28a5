#pragma once
/// \file dp_distance_matrix.hpp
/// Elastic (SRVT + DP) distances between many curves, with each curve's right translation and
/// SRVT computed once instead of once per pair.
///
/// dp_pair_distance(prepare_for_dp(c1), prepare_for_dp(c2), o) performs exactly the steps of
/// align::align_dp(c1, c2, o) (cpp/align/dp_alignment.cpp: translate to the identity (2.15),
/// SRVT (3.8), solve_dp, warp on c1's grid, geodesic evaluation (3.1, 3.7), translate, SRVT,
/// L2 distance) and returns its `distance` bit for bit (tested).
#include <vector>

#include "align/dp_alignment.hpp"
#include "analysis/distance_matrix.hpp"

namespace lieshape::analysis {

/// A curve ready for repeated DP comparisons: c c(0)^{-1} and its SRVT (align::PreparedCurve).
using DpPreparedCurve = align::PreparedCurve;

/// align::prepare_curve.
DpPreparedCurve prepare_for_dp(const curve::DiscreteCurve& c, const srvt::SrvtOptions& options);

/// align::align_dp(c1, c2, options).distance from prepared curves (prepared with options.srvt),
/// i.e. align::align_prepared(c1, c2, options).distance.
/// Throws DimensionMismatch for curves in different groups, and what solve_dp throws.
double dp_pair_distance(const DpPreparedCurve& c1, const DpPreparedCurve& c2,
                        const align::AlignmentOptions& options);

/// D(i, j) = align_dp(curves[i], curves[j], alignment).distance for i < j, mirrored (the DP
/// distance is not exactly symmetric; like the thesis's code, the upper triangle is what is
/// computed). Curves are prepared once, then pairs run on `matrix.threads` workers.
RowMatrix dp_distance_matrix(const std::vector<curve::DiscreteCurve>& curves,
                             const align::AlignmentOptions& alignment,
                             const DistanceMatrixOptions& matrix = {});

}  // namespace lieshape::analysis
