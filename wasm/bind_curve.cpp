// Discrete curves (thesis 3.1), their CSV format, and the SRVT (3.8) / d_P (2.13).
#include <emscripten/bind.h>

#include <optional>

#include "binding_options.hpp"
#include "binding_support.hpp"
#include "io/curve_csv.hpp"
#include "srvt/l2_distance.hpp"
#include "srvt/srvt.hpp"

namespace lieshape::wasm {
namespace {

/// Validates a curve object; returns the number of samples.
val validate_curve(val c) { return val(curve_from_js(c, "curve").size()); }

val parse_curve_csv(std::string text, std::string file, std::string group) {
  // group '' = the file's own first line (write_curve_csv names the group), else SO(3).
  const std::optional<lie::GroupKind> given = group.empty() ? std::nullopt : std::optional(lie::parse_group_kind(group));
  return curve_to_js(io::read_curve_csv(text, file, io::curve_csv_kind(text, file, given)));
}

val write_curve_csv(val c) { return val(io::write_curve_csv(curve_from_js(c, "curve"))); }

val resample_curve(val c, val grid) {
  return curve_to_js(curve::resample(curve_from_js(c, "curve"), to_eigen(grid, "grid")));
}

val reparameterize_curve(val c, val phi) {
  return curve_to_js(curve::reparameterize(curve_from_js(c, "curve"), to_eigen(phi, "phi")));
}

val right_translate_curve(val c) { return curve_to_js(curve::right_translate_to_identity(curve_from_js(c, "curve"))); }

val evaluate_curve(val c, double t) {
  const curve::DiscreteCurve dc = curve_from_js(c, "curve");
  const lie::ProductElement p = curve::evaluate(dc, t);
  const int n = dc.group().factors;
  std::vector<double> R(static_cast<size_t>(n) * 9), tr(static_cast<size_t>(n) * 3);
  for (int f = 0; f < n; ++f) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) R[static_cast<size_t>(f * 9 + 3 * i + j)] = p.rotation(f)(i, j);
      tr[static_cast<size_t>(f * 3 + i)] = p.translation(f)[i];
    }
  }
  val out = val::object();
  out.set("rotations", to_float64_array(R));
  out.set("translations", dc.group().kind == lie::GroupKind::SE3 ? to_float64_array(tr) : val::null());
  return out;
}

val right_log_derivative(val c) { return to_js_matrix(curve::right_log_derivative(curve_from_js(c, "curve"))); }

val srvt_of(val c, val options) {
  const srvt::Srvt q = srvt::srvt(curve_from_js(c, "curve"), srvt_options_from_js(options));
  val out = val::object();
  out.set("grid", to_float64_array(q.grid));
  out.set("q", to_js_matrix(q.q));
  return out;
}

val d_p(val a, val b, val options) {
  return val(srvt::d_P(curve_from_js(a, "curve a"), curve_from_js(b, "curve b"), srvt_options_from_js(options)));
}

}  // namespace

EMSCRIPTEN_BINDINGS(lieshape_curve) {
  emscripten::function("validateCurve", guarded<&validate_curve>);
  emscripten::function("parseCurveCsv", guarded<&parse_curve_csv>);
  emscripten::function("writeCurveCsv", guarded<&write_curve_csv>);
  emscripten::function("resampleCurve", guarded<&resample_curve>);
  emscripten::function("reparameterizeCurve", guarded<&reparameterize_curve>);
  emscripten::function("rightTranslateToIdentity", guarded<&right_translate_curve>);
  emscripten::function("evaluateCurve", guarded<&evaluate_curve>);
  emscripten::function("rightLogDerivative", guarded<&right_log_derivative>);
  emscripten::function("srvt", guarded<&srvt_of>);
  emscripten::function("dP", guarded<&d_p>);
}

}  // namespace lieshape::wasm
