#pragma once
/// \file dp_alignment.hpp
/// Elastic alignment of two discrete curves by SRVT + dynamic programming (thesis Algorithm 1).
///
/// Steps: move both curves to start at the identity (2.15); bring both to the pair's common
/// sample count (resolution_policy.hpp); SRVT (3.8); DP -- the multi-resolution DP
/// (multires_dp.hpp) by default, the exact one (elastic_dp.hpp) with `exact`; phi = the
/// piecewise-linear warp through the optimal path, sampled on c1's (common) grid; c2 o phi by
/// geodesic interpolation (3.1, 3.7); distance = ||q1 - R(c2 o phi)||_L2 on that grid, which is
/// how the thesis's code reports d_S* (2.18).
#include <array>
#include <string>
#include <vector>

#include "align/elastic_dp.hpp"
#include "align/multires_dp.hpp"
#include "align/resolution_policy.hpp"
#include "curve/discrete_curve.hpp"
#include "srvt/srvt.hpp"

namespace lieshape::align {

/// What Alignment::distance reports.
enum class ReportedDistance {
  /// d_S* as the thesis's code computes it on the DP's warp (2.18): ||q1 - R(c2 o phi)||. It is
  /// not continuous in the curves: where two warps' objectives nearly tie (about 1e-10 apart), a
  /// change of the input in the last bits picks the other, and d_S* moves with it (1e-2 measured).
  WarpedCurve,
  /// The square root of the DP objective: for the squared-L2 energy without regulariser, the L2
  /// distance of q1 and sqrt(phi') (q2 o phi) for the path's piecewise-linear phi (3.26), which
  /// is continuous wherever the optimum is. Needs DpEnergy::SquaredL2 and lambda = 0. Its floor
  /// is about sqrt(machine epsilon) |q|: the objective is a difference of squared norms, so a curve
  /// is about 1e-7 from itself (d_S*: 0).
  Objective,
};

/// "warped" or "objective" (the front ends' spelling); throws InvalidArgument "unknown <option>
/// '<name>' (warped or objective)" for another name.
ReportedDistance parse_reported_distance(const std::string& name, const std::string& option);

struct AlignmentOptions {
  srvt::SrvtOptions srvt;
  DpOptions dp;
  ResolutionPolicy resolution;
  /// The exact DP over all nodes instead of the multi-resolution DP.
  bool exact = false;
  MultiresOptions multires;
  ReportedDistance distance = ReportedDistance::WarpedCurve;

  /// Throws (InvalidArgument, ResourceLimit for the depth's step tables) for options no pair can
  /// be aligned with, so that front ends refuse them once, before any work, instead of failing
  /// every pair: the SRVT's metrics, the DP's depth, lambda and table limit, the resolution
  /// policy, the multi-resolution options, and the objective distance's energy.
  void validate() const;
};

struct Alignment {
  /// options.distance: d_S* as the thesis's code computes it, ||q1 - R(c2 o phi)||_L2, or
  /// sqrt(energy).
  double distance = 0.0;
  /// d_P*(c1, c2) before alignment.
  double unaligned_distance = 0.0;
  /// The DP objective at the optimum. For SquaredL2 with lambda = 0 its square root is the exact
  /// L2 distance between q1 and sqrt(phi') (q2 o phi) for the piecewise-linear phi.
  double energy = 0.0;
  /// The common grid of the pair (c1's own grid when it already had the policy's sample count)
  /// and phi(s_i) there.
  VectorXd grid, phi;
  /// The DP path as (i, j) nodes, into `solution_grid1` / `solution_grid2`.
  std::vector<std::array<int, 2>> path;
  VectorXd solution_grid1, solution_grid2;
  /// c2 o phi on that grid, moved to start at the identity.
  curve::DiscreteCurve aligned;
};

/// A curve prepared for repeated alignments: c c(0)^{-1} (2.15), its SRVT (3.8) at its own
/// samples, and its duration for the resolution policy (0 = unknown).
struct PreparedCurve {
  curve::DiscreteCurve translated;
  srvt::Srvt q;
  double seconds = 0.0;
  /// segment_logs(translated) (discrete_curve.hpp), from which q was computed.
  RowMatrix logs;
};

/// Steps 1-2 of the alignment, done once per curve when it is compared many times.
PreparedCurve prepare_curve(const curve::DiscreteCurve& c, const srvt::SrvtOptions& options, double seconds = 0.0);

/// Aligns c2 to c1 from prepared curves (prepared with options.srvt).
Alignment align_prepared(const PreparedCurve& c1, const PreparedCurve& c2, const AlignmentOptions& options);

/// Aligns c2 to c1. Curves must be in the same group; sample counts may differ in any ratio.
/// `seconds1`, `seconds2`: the curves' durations for the resolution policy (0 = unknown).
Alignment align_dp(const curve::DiscreteCurve& c1, const curve::DiscreteCurve& c2,
                   const AlignmentOptions& options = {}, double seconds1 = 0.0, double seconds2 = 0.0);

}  // namespace lieshape::align
