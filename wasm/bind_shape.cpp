// Elastic mean / median, multiple alignment and elastic PCA of a set of curves
// (cpp/shape/elastic_mean.hpp, elastic_pca.hpp) in one call, so the curves cross the boundary
// once. Runs synchronously: the web demo calls it in a Web Worker (and cancels by terminating
// it); `progress(iteration, done, total)` is called after each alignment and may return false
// to cancel (the call then fails with a Cancelled error).
#include <emscripten/bind.h>

#include <atomic>

#include "analysis/distance_matrix.hpp"
#include "binding_options.hpp"
#include "binding_support.hpp"
#include "mocap/asf_parser.hpp"
#include "mocap/motion_curve.hpp"
#include "mocap/rotation_curve_pose.hpp"
#include "shape/elastic_pca.hpp"

namespace lieshape::wasm {
namespace {

shape::ElasticMeanOptions mean_options_from_js(const val& o, std::atomic<bool>& cancel) {
  shape::ElasticMeanOptions out;
  const val alignment = own_option(o, "alignment");
  if (!alignment.isUndefined() && !alignment.isNull()) out.alignment = alignment_options_from_js(alignment);
  const std::string stat = string_option(o, "statistic", "mean");
  if (stat == "mean") out.statistic = shape::Statistic::Mean;
  else if (stat == "median") out.statistic = shape::Statistic::Median;
  else throw InvalidArgument("statistic must be 'mean' or 'median', got '" + stat + "'");
  out.max_iterations = int_option(o, "maxIterations", out.max_iterations);
  out.relative_tolerance = number_option(o, "tolerance", out.relative_tolerance);
  out.centre = bool_option(o, "centre", out.centre);
  const int initial = int_option(o, "initial", -1);
  if (initial >= 0) out.initial = initial;
  out.parallel.cancel = &cancel;
  return out;
}

val history_to_js(const shape::ElasticMean& m) {
  val out = val::array();
  for (const auto& h : m.history) {
    val row = val::object();
    row.set("frechet", h.frechet);
    row.set("step", h.step);
    row.set("warpDeviation", h.warp_deviation);
    row.set("accepted", h.accepted);
    out.call<void>("push", row);
  }
  return out;
}

val pca_to_js(const shape::ElasticPca& p) {
  val out = val::object();
  out.set("variance", to_float64_array(p.variance));
  out.set("explained", to_float64_array(p.explained));
  out.set("totalVariance", p.total_variance);
  out.set("scores", to_js_matrix(p.scores));
  val modes = val::array();
  for (const auto& m : p.modes) {
    val mode = val::object();
    mode.set("component", m.component);
    mode.set("step", m.step);
    mode.set("curve", curve_to_js(m.curve));
    modes.call<void>("push", mode);
  }
  out.set("modes", modes);
  return out;
}

/// curves: array of curve objects; options: {alignment, statistic, maxIterations, tolerance,
/// centre, initial}; pca: null or {components, steps: number[], modeComponents}.
val elastic_mean(val curves_js, val options, val pca_options, val progress) {
  if (!curves_js.isArray()) throw InvalidArgument("curves must be an array of curves");
  const int n = curves_js["length"].as<int>();
  std::vector<curve::DiscreteCurve> curves;
  curves.reserve(static_cast<size_t>(n));
  std::vector<double> seconds;
  for (int i = 0; i < n; ++i) {
    curves.push_back(curve_from_js(curves_js[i], "curve " + std::to_string(i)));
    seconds.push_back(curve_seconds(curves_js[i], "curve " + std::to_string(i)));
  }
  std::atomic<bool> cancel{false};
  shape::ElasticMeanOptions o = mean_options_from_js(options.isUndefined() ? val::object() : options, cancel);
  o.seconds = std::move(seconds);
  if (!progress.isUndefined() && !progress.isNull()) {
    if (progress.typeOf().as<std::string>() != "function") throw InvalidArgument("progress must be a function");
    o.progress = [&](int iteration, std::size_t done, std::size_t total) {
      const val r = progress(iteration, static_cast<double>(done), static_cast<double>(total));
      if (r.isFalse()) cancel = true;
    };
  }
  std::optional<shape::ElasticPcaOptions> po;
  if (!pca_options.isUndefined() && !pca_options.isNull()) {
    po.emplace();
    po->components = int_option(pca_options, "components", po->components);
    po->mode_components = int_option(pca_options, "modeComponents", po->components);
    const val steps = own_option(pca_options, "steps");
    if (!steps.isUndefined()) po->steps = to_vector(steps, "pca.steps");
  }
  const shape::ElasticMean m = shape::elastic_mean(curves, o);
  val out = val::object();
  out.set("statistic", o.statistic == shape::Statistic::Mean ? "mean" : "median");
  out.set("curve", curve_to_js(m.curve));
  out.set("frechet", m.frechet);
  out.set("converged", m.converged);
  out.set("initial", m.initial);
  out.set("inputFrechet", to_float64_array(m.input_frechet));
  out.set("history", history_to_js(m));
  out.set("grid", to_float64_array(m.alignment.grid));
  val members = val::array();
  for (const auto& a : m.alignment.curves) {
    val member = val::object();
    member.set("distance", a.distance);
    member.set("phi", to_float64_array(a.phi));
    members.call<void>("push", member);
  }
  out.set("members", members);
  if (po) out.set("pca", pca_to_js(shape::elastic_pca(m, *po)));
  return out;
}

/// Joint positions of the skeleton of `asf_text` posed by a joint-rotation curve (the mean) at the
/// parameters `times`: Float32Array(times x bones x 6), per bone start xyz then end xyz, like
/// MocapClip.jointPositions. joints: "thesis" or an array of bone names (the curve's factors).
val skeleton_from_rotation_curve(std::string asf_text, std::string asf_name, val curve_js, val joints_js, val times,
                                 val options) {
  const mocap::Skeleton skeleton = mocap::parse_asf(asf_text, asf_name);
  std::vector<std::string> joints;
  if (joints_js.isString() && joints_js.as<std::string>() == "thesis") joints = mocap::thesis_joint_names();
  else if (joints_js.isArray()) joints = emscripten::vecFromJSArray<std::string>(joints_js);
  else throw InvalidArgument("joints must be 'thesis' or an array of bone names");
  const curve::DiscreteCurve c = curve_from_js(curve_js, "curve");
  mocap::FkOptions fk;
  fk.length_scale = number_option(options, "lengthScale", mocap::cmu_meters_per_unit(skeleton.units));
  const std::vector<double> ts = to_vector(times, "times");
  std::vector<float> out;
  out.reserve(ts.size() * skeleton.bones.size() * 6);
  for (std::size_t k = 0; k < ts.size(); ++k) {
    if (!(ts[k] >= 0.0 && ts[k] <= 1.0)) throw InvalidArgument("times[" + std::to_string(k) + "] is not in [0, 1]");
    for (const auto& p : mocap::pose_from_rotation_curve(skeleton, joints, c, ts[k], fk)) {
      for (int i = 0; i < 3; ++i) out.push_back(static_cast<float>(p.start[i]));
      for (int i = 0; i < 3; ++i) out.push_back(static_cast<float>(p.end[i]));
    }
  }
  return val::global("Float32Array").new_(emscripten::typed_memory_view(out.size(), out.data()));
}

}  // namespace
}  // namespace lieshape::wasm

EMSCRIPTEN_BINDINGS(lieshape_shape) {
  emscripten::function("elasticMean", lieshape::wasm::guarded<&lieshape::wasm::elastic_mean>);
  emscripten::function("skeletonFromRotationCurve", lieshape::wasm::guarded<&lieshape::wasm::skeleton_from_rotation_curve>);
}
