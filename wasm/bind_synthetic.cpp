// The thesis's synthetic curves and random warps (cpp/synthetic/, chapter 3.3.3): the ODE
// g' = g u^ (3.31) driven by omega_i / v_i (3.32-3.33, 3.41), c^eq o phi (3.42), the 12-curve
// sets, phi(x) = x + F(x) (3.34-3.40) and perturbed grids (3.3.4).
#include <emscripten/bind.h>

#include <cmath>
#include <limits>

#include "binding_support.hpp"
#include "signature/chapter4_experiments.hpp"
#include "synthetic/sine_diffeomorphism.hpp"
#include "synthetic/synthetic_curves.hpp"

namespace lieshape::wasm {
namespace {

lie::ProductGroup group_of(const std::string& group, int factors) {
  if (factors < 1) throw InvalidArgument("factors must be >= 1");
  return lie::ProductGroup{lie::parse_group_kind(group), factors};
}

/// {samples, odeMethod: "rkmk4"|"rk4-matrix", maxStep, v1Reading: "first-three"|"drop-first"|"merge-t-cos"}
synthetic::SyntheticCurveOptions curve_options_from_js(const val& o) {
  synthetic::SyntheticCurveOptions c;
  c.samples = int_option(o, "samples", c.samples);
  if (c.samples < 2) throw InvalidArgument("option 'samples' must be >= 2");
  const std::string method = string_option(o, "odeMethod", "rkmk4");
  if (method == "rkmk4") c.ode.method = synthetic::OdeMethod::Rkmk4;
  else if (method == "rk4-matrix") c.ode.method = synthetic::OdeMethod::Rk4Matrix;
  else throw InvalidArgument("unknown odeMethod '" + method + "' (rkmk4 or rk4-matrix)");
  c.ode.max_step = number_option(o, "maxStep", c.ode.max_step);
  if (!(c.ode.max_step > 0)) throw InvalidArgument("option 'maxStep' must be > 0");
  const std::string v1 = string_option(o, "v1Reading", "first-three");
  if (v1 == "first-three") c.v1_reading = synthetic::V1Reading::FirstThree;
  else if (v1 == "drop-first") c.v1_reading = synthetic::V1Reading::DropFirst;
  else if (v1 == "merge-t-cos") c.v1_reading = synthetic::V1Reading::MergeTCos;
  else throw InvalidArgument("unknown v1Reading '" + v1 + "' (first-three, drop-first or merge-t-cos)");
  return c;
}

/// {basisSize, epsilon, weightStddev}
synthetic::SineDiffeomorphismOptions warp_options_from_js(const val& o) {
  synthetic::SineDiffeomorphismOptions w;
  w.basis_size = int_option(o, "basisSize", w.basis_size);
  w.epsilon = number_option(o, "epsilon", w.epsilon);
  w.weight_stddev = number_option(o, "weightStddev", w.weight_stddev);
  return w;
}

/// c_first^eq, or c_first^eq o phi_{warpSeed} (3.42) when options.warpSeed is a number.
val synthetic_curve(std::string group, int factors, int first, val options) {
  const lie::ProductGroup g = group_of(group, factors);
  const synthetic::SyntheticCurveOptions o = curve_options_from_js(options);
  const val seed = own_option(options, "warpSeed");
  if (seed.isUndefined() || seed.isNull()) return curve_to_js(synthetic::synthetic_curve(g, first, o));
  if (!seed.isNumber()) throw InvalidArgument("option 'warpSeed' must be a number");
  const auto phi = synthetic::SineDiffeomorphism::random(seed_value(seed.as<double>(), "option 'warpSeed'"), warp_options_from_js(options));
  return curve_to_js(synthetic::synthetic_curve(g, first, phi, o));
}

/// The curve whose sample k is g(times[k]) (times: options.samples values from 0 to 1).
val synthetic_curve_at(std::string group, int factors, int first, val times, val options) {
  const lie::ProductGroup g = group_of(group, factors);
  synthetic::SyntheticCurveOptions o = curve_options_from_js(options);
  const VectorXd t = to_eigen(times, "times");
  o.samples = static_cast<int>(t.size());
  return curve_to_js(synthetic::synthetic_curve_at(g, first, t, o));
}

/// The thesis's 12 curves -> {shapes: Int32Array, warps: [{weights}], curves: [{shape, warp,
/// label, curve}], maxOrthogonalityError}. options: curve options + warpSeeds [3] + warp options.
val synthetic_curve_set(std::string group, int factors, val options) {
  const lie::ProductGroup g = group_of(group, factors);
  synthetic::CurveSetOptions o;
  o.curve = curve_options_from_js(options);
  o.warp = warp_options_from_js(options);
  const val seeds = own_option(options, "warpSeeds");
  if (!seeds.isUndefined() && !seeds.isNull()) {
    if (seeds["length"].as<unsigned>() != 3) throw InvalidArgument("option 'warpSeeds' must hold 3 seeds");
    for (unsigned i = 0; i < 3; ++i) o.warp_seeds[i] = seed_value(seeds[i].as<double>(), "option 'warpSeeds'");
  }
  const synthetic::CurveSet set = synthetic::chapter3_curve_set(g, o);
  val out = val::object();
  out.set("shapes", to_int32_array(set.shapes.data(), set.shapes.size()));
  val warps = val::array();
  for (size_t i = 0; i < set.warps.size(); ++i) {
    val w = val::object();
    w.set("weights", to_float64_array(set.warps[i].weights()));
    w.set("rawWeights", to_float64_array(set.warps[i].raw_weights()));
    warps.set(static_cast<unsigned>(i), w);
  }
  out.set("warps", warps);
  val curves = val::array();
  for (size_t i = 0; i < set.curves.size(); ++i) {
    const auto& c = set.curves[i];
    val x = val::object();
    x.set("shape", c.shape);
    x.set("warp", c.warp);
    x.set("label", c.label);
    x.set("curve", curve_to_js(c.curve));
    curves.set(static_cast<unsigned>(i), x);
  }
  out.set("curves", curves);
  out.set("maxOrthogonalityError", set.max_orthogonality_error);
  return out;
}

/// phi_seed at every x -> {values, derivatives, weights (scaled a_n), rawWeights}.
val sine_diffeomorphism(double seed, val x, val options) {
  const auto phi = synthetic::SineDiffeomorphism::random(seed_value(seed, "seed"), warp_options_from_js(options));
  const VectorXd xs = to_eigen(x, "x");
  VectorXd d(xs.size());
  for (Eigen::Index i = 0; i < xs.size(); ++i) d[i] = phi.derivative(xs[i]);
  val out = val::object();
  out.set("values", to_float64_array(phi(xs)));
  out.set("derivatives", to_float64_array(d));
  out.set("weights", to_float64_array(phi.weights()));
  out.set("rawWeights", to_float64_array(phi.raw_weights()));
  return out;
}

/// t_k = s_k + epsilon z_k on the interior (3.3.4).
val perturbed_times(val grid, double epsilon, double seed) {
  return to_float64_array(synthetic::perturbed_times(to_eigen(grid, "grid"), epsilon, seed_value(seed, "seed")));
}

/// Chapter 4's truncation study (4.31, chapter4_experiments.hpp (b)) on the 12 synthetic curves
/// of one group: per level 1..maxLevel -> [{level, length, meanRawIntra, meanRawInter, maxIntra,
/// minInter, ratio, rawNonDecreasing}]. options: {input: 'increments'|'thesis', maxLevel, samples}.
val truncation_study(std::string group, int factors, val options) {
  signature::Chapter4Options o;
  o.groups = {group_of(group, factors)};
  o.curves.curve.samples = int_option(options, "samples", o.curves.curve.samples);
  if (o.curves.curve.samples < 2) throw InvalidArgument("option 'samples' must be >= 2");
  const int top = int_option(options, "maxLevel", 5);
  if (top < 1 || top > 6) throw InvalidArgument("option 'maxLevel' must be from 1 to 6, got " + std::to_string(top));
  o.level_sweep.clear();
  for (int L = 1; L <= top; ++L) o.level_sweep.push_back(L);
  o.matrix_levels.clear();
  o.extra_se3_rotation_weights.clear();
  o.epsilons.clear();
  o.perturbation_level = 1;
  const std::string input = string_option(options, "input", "increments");
  if (input == "increments") o.inputs = {signature::LogSignatureInput::Increments};
  else if (input == "thesis") o.inputs = {signature::LogSignatureInput::ThesisVelocityPoints};
  else throw InvalidArgument("unknown input '" + input + "' (increments or thesis)");
  const signature::Chapter4Results r = signature::run_chapter4(o);
  val rows = val::array();
  for (size_t i = 0; i < r.truncation.size(); ++i) {
    const signature::TruncationRow& t = r.truncation[i];
    val x = val::object();
    x.set("level", t.level);
    x.set("length", static_cast<double>(t.logsig_length));
    x.set("meanRawIntra", t.mean_raw_intra);
    x.set("meanRawInter", t.mean_raw_inter);
    x.set("maxIntra", t.max_intra);
    x.set("minInter", t.min_inter);
    x.set("ratio", t.ratio);
    x.set("rawNonDecreasing", t.raw_non_decreasing);
    rows.set(static_cast<unsigned>(i), x);
  }
  return rows;
}

}  // namespace

EMSCRIPTEN_BINDINGS(lieshape_synthetic) {
  emscripten::function("truncationStudy", guarded<&truncation_study>);
  emscripten::function("syntheticCurve", guarded<&synthetic_curve>);
  emscripten::function("syntheticCurveAt", guarded<&synthetic_curve_at>);
  emscripten::function("syntheticCurveSet", guarded<&synthetic_curve_set>);
  emscripten::function("sineDiffeomorphism", guarded<&sine_diffeomorphism>);
  emscripten::function("perturbedTimes", guarded<&perturbed_times>);
}

}  // namespace lieshape::wasm
