#include "batch/pair_cost.hpp"

#include <algorithm>

namespace lieshape::batch {

std::uint64_t estimated_pair_cost(const study::StudyOptions& options, int samples_i, int samples_j) {
  if (options.method == study::Method::LogSignature) return 1;
  const align::AlignmentOptions& a = options.dp;
  const int m = std::clamp(std::max(samples_i, samples_j), 2, a.resolution.max_samples);
  const auto s = static_cast<std::uint64_t>(m - 1);
  if (a.exact || s <= static_cast<std::uint64_t>(a.multires.exact_below)) return s * s;
  // One full-band search in single precision (twice the lanes of the exact DP's double).
  if (s <= static_cast<std::uint64_t>(a.multires.full_below)) return s * s / 2;
  // The coarsest level has ceil(s / 2^k) <= coarsest segments (multires_dp.cpp halves the counts).
  std::uint64_t c = s;
  while (c > static_cast<std::uint64_t>(a.multires.coarsest)) c = (c + 1) / 2;
  // It is searched over its full band (C^2 / 2), and once more reversed for its corridor when
  // slack > 0 (with the next level's wider band, measured 2.0x the CPU on recordings over 68 s).
  const std::uint64_t coarsest = a.multires.slack > 0.0 ? c * c : c * c / 2;
  return 2 * s * static_cast<std::uint64_t>(2 * a.multires.radius + 1) + coarsest;
}

}  // namespace lieshape::batch
