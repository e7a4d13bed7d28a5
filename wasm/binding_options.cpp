#include "binding_options.hpp"

#include <algorithm>
#include <cmath>

#include "mocap/motion_curve.hpp"
#include "study/motion_study.hpp"

namespace lieshape::wasm {

namespace {

/// options.preset (a study preset name) or "" when absent.
std::string preset_option(const val& o) { return string_option(o, "preset", ""); }

align::AlignmentOptions base_alignment(const val& o) {
  const std::string name = preset_option(o);
  return name.empty() ? align::AlignmentOptions{} : study::preset(name, study::Method::Dp).dp;
}

}  // namespace

srvt::SrvtOptions srvt_options_from_js(const val& o) { return srvt_options_from_js(o, base_alignment(o).srvt); }

srvt::SrvtOptions srvt_options_from_js(const val& o, srvt::SrvtOptions s) {
  const std::string normalization =
      string_option(o, "normalization", s.normalization == srvt::SrvtNormalization::Product ? "product" : "per-factor");
  if (normalization == "product") s.normalization = srvt::SrvtNormalization::Product;
  else if (normalization == "per-factor") s.normalization = srvt::SrvtNormalization::PerFactor;
  else throw InvalidArgument("unknown normalization '" + normalization + "' (product or per-factor)");
  s.metric.rotation_weight = number_option(o, "rotationWeight", s.metric.rotation_weight);
  s.metric.validate();
  const val nw = own_option(o, "normalizationRotationWeight");
  if (!nw.isUndefined() && !nw.isNull()) {
    lie::AlgebraMetric m{number_option(o, "normalizationRotationWeight", 1.0)};
    m.validate();
    s.normalization_metric = m;
  }
  s.zero_tolerance = number_option(o, "zeroTolerance", s.zero_tolerance);
  if (!(s.zero_tolerance >= 0.0)) throw InvalidArgument("option 'zeroTolerance' must be >= 0");
  return s;
}

align::AlignmentOptions alignment_options_from_js(const val& o) {
  align::AlignmentOptions a = base_alignment(o);
  a.srvt = srvt_options_from_js(o, a.srvt);
  a.dp.depth = int_option(o, "depth", a.dp.depth);
  const std::string energy = string_option(o, "energy", a.dp.energy == align::DpEnergy::SquaredL2 ? "squared" : "sum-of-norms");
  if (energy == "squared") a.dp.energy = align::DpEnergy::SquaredL2;
  else if (energy == "sum-of-norms") a.dp.energy = align::DpEnergy::SumOfNorms;
  else throw InvalidArgument("unknown energy '" + energy + "' (squared or sum-of-norms)");
  a.dp.lambda = number_option(o, "lambda", a.dp.lambda);
  a.dp.thesis_quirks = bool_option(o, "thesisQuirks", a.dp.thesis_quirks);
  a.exact = bool_option(o, "exact", a.exact);
  const std::string distance =
      string_option(o, "distance", a.distance == align::ReportedDistance::Objective ? "objective" : "warped");
  a.distance = align::parse_reported_distance(distance, "distance");
  a.resolution.samples_per_second = number_option(o, "samplesPerSecond", a.resolution.samples_per_second);
  a.resolution.max_samples = int_option(o, "maxSamples", a.resolution.max_samples);
  const double table_mib = number_option(o, "maxTableMiB", a.dp.max_table_bytes / (1024.0 * 1024.0));
  if (!(std::isfinite(table_mib) && table_mib > 0.0))
    throw InvalidArgument("option 'maxTableMiB' must be a positive number of MiB");
  a.dp.max_table_bytes = table_mib * 1024.0 * 1024.0;
  a.validate();  // once, before any pair: an option error is not a pair's
  return a;
}

signature::CurveSignatureOptions signature_options_from_js(const val& o) {
  const std::string name = preset_option(o);
  signature::CurveSignatureOptions s =
      name.empty() ? signature::CurveSignatureOptions{} : study::preset(name, study::Method::LogSignature).logsig;
  s.level = int_option(o, "level", s.level);
  const std::string input =
      string_option(o, "input", s.input == signature::LogSignatureInput::Increments ? "increments" : "thesis");
  if (input == "increments") s.input = signature::LogSignatureInput::Increments;
  else if (input == "thesis") s.input = signature::LogSignatureInput::ThesisVelocityPoints;
  else throw InvalidArgument("unknown log-signature input '" + input + "' (increments or thesis)");
  s.metric.rotation_weight = number_option(o, "rotationWeight", s.metric.rotation_weight);
  s.metric.validate();
  s.time_augmented = bool_option(o, "timeAugmented", s.time_augmented);
  s.lead_lag = bool_option(o, "leadLag", s.lead_lag);
  return s;
}

std::vector<std::string> joints_option(const val& options, std::vector<std::string> fallback) {
  if (options.isUndefined() || options.isNull()) return fallback;
  const val j = own_option(options, "joints");
  if (j.isUndefined() || j.isNull()) return fallback;
  if (j.isString()) {
    if (j.as<std::string>() == "thesis") return mocap::thesis_joint_names();
    throw InvalidArgument("options.joints must be 'thesis' or an array of bone names");
  }
  if (!j.isArray()) throw InvalidArgument("options.joints must be 'thesis' or an array of bone names");
  std::vector<std::string> names;
  const unsigned n = j["length"].as<unsigned>();
  for (unsigned k = 0; k < n; ++k) {
    if (!j[k].isString())
      throw InvalidArgument("options.joints[" + std::to_string(k) + "] must be a bone name (a string)");
    names.push_back(j[k].as<std::string>());
  }
  // An empty list is not "every joint" (leaving the option out is).
  if (names.empty())
    throw InvalidArgument("options.joints is empty: give bone names or 'thesis', or leave it out for every rotating joint");
  return names;
}

void preset_joints_from_js(study::StudyOptions& o, const val& options, const std::string& preset) {
  if (own_option(options, "joints").isUndefined()) return;
  const std::vector<std::string> some = joints_option(options, {});
  if (o.joints.empty() || o.curves == study::CurveKind::ThesisSlots)
    throw InvalidArgument("options.joints with preset '" + preset + "': its curve has no joints to choose from");
  std::vector<std::string> kept;
  for (const std::string& j : o.joints)
    if (std::find(some.begin(), some.end(), j) != some.end()) kept.push_back(j);
  for (const std::string& j : some)
    if (std::find(o.joints.begin(), o.joints.end(), j) == o.joints.end())
      throw InvalidArgument("options.joints with preset '" + preset + "': '" + j + "' is not one of its joints (" +
                            std::to_string(o.joints.size()) + ": ls.preset('" + preset + "')." +
                            string_option(options, "method", "dp") + ".joints)");
  if (kept.empty()) throw InvalidArgument("options.joints with preset '" + preset + "' names none of its joints");
  o.joints = kept;
}

}  // namespace lieshape::wasm
