#include "cli/alignment_options.hpp"

#include <cmath>
#include <cstring>
#include <utility>

#include "align/dp_neighbourhood.hpp"
#include "align/dp_options.hpp"
#include "align/resolution_policy.hpp"
#include "cli/flag_checks.hpp"
#include "core/error.hpp"
#include "core/user_text.hpp"
#include "lie/algebra_metric.hpp"
#include "study/motion_study.hpp"

namespace lieshape::cli {

namespace {
constexpr double kMinTableMib = 1.0 / 1024.0;  ///< 1 KiB
}  // namespace

std::string in_flag_names(std::string m) {
  static const std::pair<const char*, const char*> kNames[] = {
      {"resolution samples_per_second", "--samples-per-second"},
      {"resolution max_samples", "--max-samples"},
      {"rotation_weight", "--rotation-weight"},
      {"DP depth", "--depth"},
      {"DP lambda", "--lambda"},
      {"the objective distance (the square root of the DP objective) needs the squared energy without regulariser "
       "(lambda 0)",
       "--distance objective (the square root of the DP objective) needs --energy squared and --lambda 0"},
  };
  for (const auto& [core, flag] : kNames)
    if (const size_t p = m.find(core); p != std::string::npos) m.replace(p, std::strlen(core), flag);
  return m;
}

InvalidArgument in_flag_names(const InvalidArgument& e) { return InvalidArgument(in_flag_names(std::string(e.what()))); }

namespace {

/// checked_by_core with the alignment flags' names.
template <class T>
CLI::Validator alignment_check(const std::string& flag, std::function<void(T)> check) {
  return checked_by_core<T>(std::move(check), [](const std::string& m) { return in_flag_names(m); }, flag);
}

}  // namespace

CLI::Validator samples_per_second_check() {
  return alignment_check<double>("--samples-per-second", [](double v) {
    align::ResolutionPolicy policy;
    policy.samples_per_second = v;
    policy.validate();
  });
}

namespace {

std::string energy_name(align::DpEnergy e) { return e == align::DpEnergy::SquaredL2 ? "squared" : "sum-of-norms"; }
std::string normalization_name(srvt::SrvtNormalization n) {
  return n == srvt::SrvtNormalization::Product ? "product" : "per-factor";
}

}  // namespace

void AlignmentFlags::add_to(CLI::App& cmd, bool preset_defaults) {
  // With --preset, a flag not given keeps the preset's value: the help names those, not the
  // struct's defaults (which only commands without a preset use).
  const align::AlignmentOptions d = study::preset("default", study::Method::Dp).dp;
  const align::AlignmentOptions t = study::preset("thesis", study::Method::Dp).dp;
  const auto option = [&](const char* name, auto& value, const std::string& help, const std::string& of_default,
                          const std::string& of_thesis) {
    CLI::Option* o = cmd.add_option(
        name, value, preset_defaults ? help + " (default: the preset's, " + of_default + " for default, " + of_thesis + " for thesis)" : help);
    if (!preset_defaults) o->capture_default_str();
    return o;
  };
  option("--depth", depth, "DP search depth m (3.30)", std::to_string(d.dp.depth), std::to_string(t.dp.depth))
      ->check(alignment_check<int>("--depth", [](int v) { (void)align::dp_step_count(v); }));
  option("--energy", energy, "DP energy: squared (L2^2, 2.18) or sum-of-norms (thesis code)", energy_name(d.dp.energy),
         energy_name(t.dp.energy));
  option("--normalization", normalization, "SRVT normalisation: product (2.12) or per-factor",
         normalization_name(d.srvt.normalization), normalization_name(t.srvt.normalization));
  option("--rotation-weight", rotation_weight, "weight of |omega|^2 in the algebra norm (1 Euclidean, 2 Frobenius)",
         format_number(d.srvt.metric.rotation_weight), format_number(t.srvt.metric.rotation_weight))
      ->check(alignment_check<double>("--rotation-weight", [](double v) { lie::AlgebraMetric{v}.validate(); }));
  option("--lambda", lambda, "regulariser weight (3.28)", format_number(d.dp.lambda), format_number(t.dp.lambda))
      ->check(alignment_check<double>("--lambda", [](double v) {
        align::DpOptions o;
        o.lambda = v;
        align::check_dp_options(o);
      }));
  cmd.add_flag("--thesis-quirks", thesis_quirks,
               preset_defaults ? "emulate the two DP quirks of the thesis's code (the thesis preset does)"
                               : "emulate the two DP quirks of the thesis's code");
  cmd.add_flag("--exact", exact, "exact DP over all nodes instead of the multi-resolution DP (O(N^2) time and memory)");
  cmd.add_option("--distance", distance,
                 "reported distance: warped (d_S* on the DP's warp, the thesis's) or objective (the square root of the "
                 "DP objective, continuous in the curves; squared energy only)")
      ->capture_default_str();
  cmd.add_option("--samples-per-second", samples_per_second,
                 "resolution policy: samples per second of curves with a known duration (motion clips); default: the "
                 "preset's (default 30, thesis 120)")
      ->check(samples_per_second_check());
  cmd.add_option("--max-samples", max_samples, "resolution policy: cap of the common sample count of a pair")
      ->check(alignment_check<int>("--max-samples", [](int v) {
        align::ResolutionPolicy policy;
        policy.max_samples = v;
        policy.validate();
      }))
      ->capture_default_str();
  cmd.add_option("--max-table-mib", max_table_mib,
                 "memory limit of one pair's DP tables in MiB, checked before allocating: the exact DP refuses a pair "
                 "that needs more; the multi-resolution DP coarsens further and narrows its band to stay within it, "
                 "which can change the distance")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            double v = 0.0;
            if (!CLI::detail::lexical_cast(text, v) || !(std::isfinite(v) && v >= kMinTableMib))
              return "must be a number of MiB from 1/1024 (1 KiB) up, got " + text;
            return {};
          },
          "MIB"))
      ->capture_default_str();
}

align::AlignmentOptions AlignmentFlags::options_in_core_names() const {
  align::AlignmentOptions o;
  o.dp.depth = depth;
  o.dp.lambda = lambda;
  o.dp.thesis_quirks = thesis_quirks;
  o.exact = exact;
  o.resolution.samples_per_second = samples_per_second;
  o.resolution.max_samples = max_samples;
  o.dp.max_table_bytes = max_table_mib * 1024.0 * 1024.0;
  o.resolution.validate();
  if (energy == "squared") o.dp.energy = align::DpEnergy::SquaredL2;
  else if (energy == "sum-of-norms") o.dp.energy = align::DpEnergy::SumOfNorms;
  else throw InvalidArgument("unknown --energy '" + energy + "' (squared or sum-of-norms)");
  if (normalization == "product") o.srvt.normalization = srvt::SrvtNormalization::Product;
  else if (normalization == "per-factor") o.srvt.normalization = srvt::SrvtNormalization::PerFactor;
  else throw InvalidArgument("unknown --normalization '" + normalization + "' (product or per-factor)");
  o.srvt.metric.rotation_weight = rotation_weight;
  o.distance = align::parse_reported_distance(distance, "--distance");
  return o;
}

align::AlignmentOptions AlignmentFlags::options() const {
  try {
    const align::AlignmentOptions o = options_in_core_names();
    o.validate();
    return o;
  } catch (const Error& e) {
    usage_error(in_flag_names(std::string(e.what())));
  }
}

void AlignmentFlags::override_given(const CLI::App& cmd, align::AlignmentOptions& o) const {
  try {
    override_given_in_core_names(cmd, o);
  } catch (const Error& e) {
    usage_error(in_flag_names(std::string(e.what())));
  }
}

void AlignmentFlags::override_given_in_core_names(const CLI::App& cmd, align::AlignmentOptions& o) const {
  const align::AlignmentOptions given = options_in_core_names();
  const auto set = [&](const char* name) { return cmd.get_option(name)->count() > 0; };
  if (set("--depth")) o.dp.depth = given.dp.depth;
  if (set("--energy")) o.dp.energy = given.dp.energy;
  if (set("--lambda")) o.dp.lambda = given.dp.lambda;
  if (set("--thesis-quirks")) o.dp.thesis_quirks = given.dp.thesis_quirks;
  if (set("--exact")) o.exact = given.exact;
  if (set("--samples-per-second")) o.resolution.samples_per_second = given.resolution.samples_per_second;
  if (set("--max-samples")) o.resolution.max_samples = given.resolution.max_samples;
  if (set("--max-table-mib")) o.dp.max_table_bytes = given.dp.max_table_bytes;
  if (set("--normalization")) o.srvt.normalization = given.srvt.normalization;
  if (set("--rotation-weight")) o.srvt.metric = given.srvt.metric;
  if (set("--distance")) o.distance = given.distance;
  o.validate();  // before any clip is read
}

}  // namespace lieshape::cli
