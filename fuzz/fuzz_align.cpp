// libFuzzer target: the DP/SRVT entry points fed parsed curves. Input: two curve CSVs separated
// by a line "%%" (SO(3)^n; the first byte picks SE(3)^n when odd). Both are parsed
// (io::read_curve_csv), then SRVT, align_dp (several depths, energies, normalisations), the
// prepared-curve path and the log-signature run on the pair (fuzz_support::exercise_curves).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/error.hpp"
#include "fuzz_support.hpp"
#include "io/curve_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const auto kind = (data[0] & 1) ? lieshape::lie::GroupKind::SE3 : lieshape::lie::GroupKind::SO3;
  std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  const size_t split = text.find("\n%%\n");
  if (split == std::string_view::npos) return 0;
  try {
    const auto a = lieshape::io::read_curve_csv(text.substr(0, split + 1), "a.csv", kind);
    const auto b = lieshape::io::read_curve_csv(text.substr(split + 4), "b.csv", kind);
    fuzz_support::exercise_curves(a, b);
  } catch (const lieshape::ParseError&) {
  }
  return 0;
}
