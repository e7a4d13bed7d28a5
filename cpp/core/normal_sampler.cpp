#include "core/normal_sampler.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/portable_math.hpp"

namespace lieshape {

double NormalSampler::standard() {
  if (has_cached_) {
    has_cached_ = false;
    return cached_;
  }
  const double u1 = rng_.uniform53_open_closed();
  const double u2 = rng_.uniform53();
  const double r = std::sqrt(-2.0 * portable_log(u1));
  const SinCos sc = sin_cos_turns(u2);
  cached_ = r * sc.sin;
  has_cached_ = true;
  return r * sc.cos;
}

double NormalSampler::normal(double mean, double stddev) {
  if (!std::isfinite(mean) || !std::isfinite(stddev) || stddev < 0.0)
    throw InvalidArgument("normal draw needs a finite mean and a finite stddev >= 0, got mean " +
                          std::to_string(mean) + ", stddev " + std::to_string(stddev));
  return mean + stddev * standard();
}

}  // namespace lieshape
