#include "align/dp_options.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/user_text.hpp"

namespace lieshape::align {

void check_dp_options(const DpOptions& options) {
  if (!(std::isfinite(options.lambda) && options.lambda >= 0.0))
    throw InvalidArgument("DP lambda must be finite and >= 0, got " + format_number(options.lambda));
  if (!(options.max_table_bytes > 0.0))
    throw InvalidArgument("DP max_table_bytes must be > 0");
}

}  // namespace lieshape::align
