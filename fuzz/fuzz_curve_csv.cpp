// libFuzzer target: the curve CSV reader on arbitrary bytes (as SO(3)^n and as SE(3)^n); a curve
// that parses must lie on the group (rotations orthogonal to 1e-9, det +1) on a grid 0 = s_0 <
// ... < s_N = 1. Then the SRVT, the DP alignment and the log-signature run on it
// (fuzz_support::exercise_curves), where only lieshape's typed errors are acceptable.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/error.hpp"
#include "fuzz_support.hpp"
#include "io/curve_csv.hpp"
#include "lie/so3.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (lieshape::lie::GroupKind kind : {lieshape::lie::GroupKind::SO3, lieshape::lie::GroupKind::SE3}) {
    try {
      const lieshape::curve::DiscreteCurve c = lieshape::io::read_curve_csv(text, "fuzz.csv", kind);
      if (c.grid()[0] != 0.0 || c.grid()[c.size() - 1] != 1.0) std::abort();
      for (int k = 0; k < c.size(); ++k) {
        if (k > 0 && !(c.grid()[k] > c.grid()[k - 1])) std::abort();
        for (int f = 0; f < c.group().factors; ++f) {
          const auto& R = c.point(k).rotation(f);
          if (!(lieshape::lie::orthogonality_error(R) < 1e-9) || !(std::abs(R.determinant() - 1) < 1e-9)) std::abort();
        }
      }
      fuzz_support::exercise_curves(c, c);
    } catch (const lieshape::ParseError&) {
    }
  }
  return 0;
}
