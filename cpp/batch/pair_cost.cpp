#include "batch/pair_cost.hpp"

#include <algorithm>

namespace lieshape::batch {

std::uint64_t estimated_pair_cost(const study::StudyOptions& options, int samples_i, int samples_j) {
  if (options.method == study::Method::LogSignature) return 1;
  const align::AlignmentOptions& a = options.dp;
  const int m = std::clamp(std::max(samples_i, samples_j), 2, a.resolution.max_samples);
  const auto s = static_cast<std::uint64_t>(m - 1);
  if (a.exact || s <= static_cast<std::uint64_t>(a.multires.exact_below)) return s * s;
  return 2 * s * static_cast<std::uint64_t>(2 * a.multires.radius + 1);
}

}  // namespace lieshape::batch
