#include "align/resolution_policy.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/frame_rate.hpp"
#include "core/user_text.hpp"

namespace lieshape::align {

void ResolutionPolicy::validate() const {
  if (!(samples_per_second * kMaxFrameSeconds >= 1.0 - 1e-12 && samples_per_second * kMinFrameSeconds <= 1.0 + 1e-12))
    throw InvalidArgument("resolution samples_per_second must be from 1/" + format_number(kMaxFrameSeconds) +
                          " (one sample a minute) to " + format_number(std::round(1.0 / kMinFrameSeconds)) + ", got " +
                          format_number(samples_per_second));
  if (max_samples < 2 || max_samples > kMaxCurveSamples)
    throw InvalidArgument("resolution max_samples must be in [2, " + std::to_string(kMaxCurveSamples) + "], got " +
                          std::to_string(max_samples));
}

int effective_samples(const CurveExtent& c, const ResolutionPolicy& policy) {
  const std::string who = c.name.empty() ? std::string("a curve") : c.name;
  if (!(std::isfinite(c.seconds) && c.seconds >= 0.0))
    throw InvalidArgument(who + ": duration must be finite and >= 0 seconds, got " + std::to_string(c.seconds));
  const bool recording = c.seconds > 0.0;
  const int limit = recording ? kMaxRecordingSamples : kMaxCurveSamples;
  if (c.samples > limit)
    throw ResourceLimit(who + " has " + std::to_string(c.samples) + " samples; at most " + std::to_string(limit) +
                        " are supported" + (recording ? "" : " for a curve of unknown duration") + " (resample it first)");
  if (c.samples < 2) throw InvalidArgument(who + " has " + std::to_string(c.samples) + " samples; at least 2 are needed");
  if (c.seconds == 0.0) return c.samples;
  // seconds spans samples - 1 intervals (or samples, as some callers count): either way, one
  // interval outside the frame-rate bounds means a wrong duration, not a recording.
  const double interval = c.seconds / (c.samples - 1);
  if (!(interval >= 0.5 * kMinFrameSeconds && interval <= 2.0 * kMaxFrameSeconds))
    throw InvalidArgument(who + ": a duration of " + format_number(c.seconds) + " s over " + std::to_string(c.samples) +
                          " samples is " + format_number(interval) + " s a sample, outside " +
                          format_number(kMinFrameSeconds) + " to " + format_number(kMaxFrameSeconds) +
                          " s a frame (core/frame_rate.hpp)");
  const double n = std::floor(c.seconds * policy.samples_per_second + 0.5 + kHalfSampleTolerance) + 1.0;
  return static_cast<int>(std::clamp(n, 2.0, static_cast<double>(kMaxCurveSamples)));
}

int common_samples(const CurveExtent& a, const CurveExtent& b, const ResolutionPolicy& policy) {
  policy.validate();
  const int m = std::max(effective_samples(a, policy), effective_samples(b, policy));
  return std::clamp(m, 2, policy.max_samples);
}

int common_samples(const std::vector<CurveExtent>& curves, const ResolutionPolicy& policy) {
  policy.validate();
  int m = 2;
  for (const CurveExtent& c : curves) m = std::max(m, effective_samples(c, policy));
  return std::clamp(m, 2, policy.max_samples);
}

}  // namespace lieshape::align
