#pragma once
// Shared by the fuzz targets: run the whole mocap pipeline on whatever parsed. Only lieshape's
// typed errors are acceptable outcomes; anything else (another exception, a crash, a sanitizer
// report, a hang) is a bug libFuzzer reports.
#include <cmath>
#include <cstdlib>

#include "align/dp_alignment.hpp"
#include "core/error.hpp"
#include "mocap/forward_kinematics.hpp"
#include "mocap/motion_curve.hpp"
#include "signature/curve_signature.hpp"
#include "srvt/srvt.hpp"
#include "srvt/unit_length.hpp"

namespace fuzz_support {

inline void exercise(const lieshape::mocap::Skeleton& sk, const lieshape::mocap::Motion* motion) {
  using namespace lieshape::mocap;
  try {
    (void)rest_pose(sk);
  } catch (const lieshape::Error&) {
  }
  if (motion == nullptr) return;
  const int frames = motion->frames() < 64 ? motion->frames() : 64;
  for (int f = 0; f < frames; ++f) {
    try {
      (void)forward_kinematics(sk, *motion, f);
    } catch (const lieshape::Error&) {
    }
  }
  if (frames < 2) return;
  const FrameRange range{0, frames};
  try {
    (void)joint_rotation_curve(sk, *motion, range);
  } catch (const lieshape::Error&) {
  }
  try {
    (void)joint_pose_curve(sk, *motion, range);
  } catch (const lieshape::Error&) {
  }
  try {
    (void)thesis_rotation_curve(sk, *motion, range);
  } catch (const lieshape::Error&) {
  }
}

/// The transform and alignment entry points on two parsed curves. Results that come back must be
/// finite and non-negative (a NaN distance is a silently wrong number, so it aborts). Curves
/// longer than 160 samples are skipped (the DP is quadratic; the fuzzer wants many short runs).
inline void exercise_curves(const lieshape::curve::DiscreteCurve& a, const lieshape::curve::DiscreteCurve& b) {
  using namespace lieshape;
  if (a.size() > 160 || b.size() > 160) return;
  const auto finite = [](double v) {
    if (!(std::isfinite(v) && v >= 0)) std::abort();
  };
  for (const srvt::SrvtNormalization n : {srvt::SrvtNormalization::Product, srvt::SrvtNormalization::PerFactor}) {
    srvt::SrvtOptions so;
    so.normalization = n;
    try {
      const srvt::Srvt q = srvt::srvt(a, so);
      if (!q.q.allFinite()) std::abort();
    } catch (const Error&) {
    }
    try {
      (void)srvt::unit_length_curve(b, so);
    } catch (const Error&) {
    }
    for (const int depth : {1, 4}) {
      for (const align::DpEnergy energy : {align::DpEnergy::SquaredL2, align::DpEnergy::SumOfNorms}) {
        align::AlignmentOptions o;
        o.srvt = so;
        o.dp.depth = depth;
        o.dp.energy = energy;
        o.dp.thesis_quirks = depth == 4 && energy == align::DpEnergy::SumOfNorms;
        try {
          const align::Alignment r = align::align_dp(a, b, o);
          finite(r.distance);
          finite(r.unaligned_distance);
        } catch (const Error&) {
        }
      }
    }
    try {
      align::AlignmentOptions o;
      o.srvt = so;
      const auto pa = align::prepare_curve(a, so), pb = align::prepare_curve(b, so);
      finite(align::align_prepared(pa, pb, o).distance);
    } catch (const Error&) {
    }
  }
  for (const auto input : {signature::LogSignatureInput::Increments, signature::LogSignatureInput::ThesisVelocityPoints}) {
    signature::CurveSignatureOptions lo;
    lo.level = 2;
    lo.input = input;
    try {
      if (!signature::curve_log_signature(a, lo).allFinite()) std::abort();
    } catch (const Error&) {
    }
  }
}

}  // namespace fuzz_support
