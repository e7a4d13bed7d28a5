#pragma once
/// \file resolution_policy.hpp
/// THE resolution policy: at how many samples, on which grid, two curves are compared. Every
/// elastic comparison goes through it -- align::align_prepared / align_dp, hence the CLI
/// (`align`, `distances`, `demo`), the study module, the wasm CurveSet and the npm package.
///
/// The rule (docs/ARCHITECTURE.md, "Resolution and the DP"):
///  1. Each curve has an effective sample count: round(seconds * samples_per_second) + 1 when its
///     duration is known (seconds > 0, e.g. a motion clip: frames / frame rate), else its own
///     sample count. A motion recorded at 30 Hz and at 120 Hz thus gets the same count. Halves
///     round up, also when rounding left the product up to kHalfSampleTolerance below one: a
///     duration computed two ways (a window's share of a recording's duration, a clip's
///     (frames - 1) / rate) gives the same count (a 171-frame window at 30 per second, 43.5
///     samples, had 43 in a search and 44 in `distances`).
///  2. The pair's common count is M = clamp(max(effective_1, effective_2), 2, max_samples):
///     the finer of the two, capped.
///  3. A curve that already has M samples is used as it is (its own grid); any other curve is
///     resampled by geodesic interpolation (3.1) to the uniform grid of M samples. The elastic
///     shape distance is parameterisation-invariant, so this changes the curve only where it
///     drops samples (M below its count) and by the corner-cutting of geodesic interpolation.
///  4. Both SRVTs then have M - 1 segments; the DP's length-ratio constraint (slopes in
///     [1/depth, depth]) can no longer refuse the pair.
/// Curves with more than kMaxCurveSamples samples are refused (ResourceLimit naming them), unless
/// their duration is known: such a recording is compared at its effective count (rule 1, capped
/// by rule 2), so it may have up to kMaxRecordingSamples samples of its own (e.g. a 15-minute
/// recording at 120 Hz, 108,001 frames, counts 27,001 samples at 30 per second).
/// The thesis's 130-frame windows (all 131 samples at 120 Hz) are compared exactly as before.
#include <string>
#include <vector>

#include "core/frame_rate.hpp"

namespace lieshape::align {

/// Curves longer than this are refused before any allocation for the pair, unless their duration
/// is known (then kMaxRecordingSamples); also the largest effective count.
inline constexpr int kMaxCurveSamples = 100000;
/// Own samples of a curve of known duration (about 2.3 hours at 120 Hz): its memory grows with
/// this count (the prepared curve keeps every sample), the DP's with the effective count only.
inline constexpr int kMaxRecordingSamples = kMaxRecordingFrames;

/// Rule 1's tolerance for halves: seconds * samples_per_second within this of k + 1/2 counts as
/// k + 1/2 (rounding error of a few operations is below 1e-12 there).
inline constexpr double kHalfSampleTolerance = 1e-9;

struct ResolutionPolicy {
  /// Samples per second of a curve whose duration is known (120: CMU's frame rate, so its clips
  /// keep every frame).
  double samples_per_second = 120.0;
  /// Cap of the common sample count M (>= 2, <= kMaxCurveSamples).
  int max_samples = 20000;

  /// Throws InvalidArgument naming the field when out of range.
  void validate() const;
};

/// A curve as the policy sees it.
struct CurveExtent {
  int samples = 0;
  /// Duration in seconds; 0 = unknown (the curve's own samples count).
  double seconds = 0.0;
  std::string name;  ///< for messages ("curve a", "16_05.amc")
};

/// The effective sample count of rule 1 (before the cap). Throws ResourceLimit / InvalidArgument
/// naming the curve for more than kMaxCurveSamples samples (kMaxRecordingSamples with a duration)
/// or a bad duration.
int effective_samples(const CurveExtent& c, const ResolutionPolicy& policy);

/// The pair's common sample count M (rule 2).
int common_samples(const CurveExtent& a, const CurveExtent& b, const ResolutionPolicy& policy);

/// Rule 2 over a set (the finest of all, capped): the count at which a set of curves compared
/// with one another (an elastic mean) is held, so that the policy never resamples inside it.
int common_samples(const std::vector<CurveExtent>& curves, const ResolutionPolicy& policy);

}  // namespace lieshape::align
