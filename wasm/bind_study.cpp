// Study presets and the study path (study/motion_study.hpp): the named, versioned pipeline
// configurations as plain data, and a parsed skeleton (embind class StudySkeleton, one per ASF,
// deleted by js/study.ts) that turns the frame window of an AMC text into the preset's curve,
// parsing only the window (mocap/amc_window.hpp). The DP and log-signature options of a preset
// reach the core through the `preset` option (binding_options.hpp), never as copied values.
#include <emscripten/bind.h>

#include "binding_options.hpp"
#include "binding_support.hpp"
#include "mocap_clip.hpp"
#include "core/error_context.hpp"
#include "core/user_text.hpp"
#include "mocap/amc_window.hpp"
#include "mocap/asf_parser.hpp"
#include "mocap/joint_mapping.hpp"
#include "study/motion_study.hpp"

namespace lieshape::wasm {
namespace {

const char* curve_kind_name(study::CurveKind k) {
  switch (k) {
    case study::CurveKind::JointRotations: return "rotations";
    case study::CurveKind::ThesisSlots: return "thesis";
    case study::CurveKind::JointPoses: return "poses";
  }
  return "?";
}

/// What a preset does for one method, for display (js/ never feeds these values back).
val method_info(const study::StudyOptions& o) {
  val out = val::object();
  out.set("curves", std::string(curve_kind_name(o.curves)));
  out.set("joints", to_string_array(o.joints));
  out.set("unitLength", o.unit_length);
  out.set("firstCurveByName", o.first_curve_by_name);
  out.set("mirror", o.mirror);
  out.set("heading", mocap::to_string(o.heading));
  val a = val::object();
  a.set("depth", o.dp.dp.depth);
  a.set("energy", std::string(o.dp.dp.energy == align::DpEnergy::SquaredL2 ? "squared" : "sum-of-norms"));
  a.set("lambda", o.dp.dp.lambda);
  a.set("thesisQuirks", o.dp.dp.thesis_quirks);
  a.set("exact", o.dp.exact);
  a.set("distance", std::string(o.dp.distance == align::ReportedDistance::Objective ? "objective" : "warped"));
  a.set("samplesPerSecond", o.dp.resolution.samples_per_second);
  a.set("maxSamples", o.dp.resolution.max_samples);
  a.set("maxTableMiB", o.dp.dp.max_table_bytes / (1024.0 * 1024.0));
  a.set("normalization", std::string(o.dp.srvt.normalization == srvt::SrvtNormalization::Product ? "product" : "per-factor"));
  a.set("rotationWeight", o.dp.srvt.metric.rotation_weight);
  a.set("zeroTolerance", o.dp.srvt.zero_tolerance);
  a.set("normalizationRotationWeight",
        o.dp.srvt.normalization_metric ? val(o.dp.srvt.normalization_metric->rotation_weight) : val::null());
  out.set("align", a);
  val s = val::object();
  s.set("level", o.logsig.level);
  s.set("input", std::string(o.logsig.input == signature::LogSignatureInput::Increments ? "increments" : "thesis"));
  s.set("rotationWeight", o.logsig.metric.rotation_weight);
  s.set("timeAugmented", o.logsig.time_augmented);
  s.set("leadLag", o.logsig.lead_lag);
  out.set("logSignature", s);
  return out;
}

/// -> {name, version, dp: method_info, logsig: method_info}.
val study_preset(std::string name) {
  val out = val::object();
  out.set("name", name);
  out.set("version", study::preset_version(name));
  out.set("dp", method_info(study::preset(name, study::Method::Dp)));
  out.set("logsig", method_info(study::preset(name, study::Method::LogSignature)));
  return out;
}

val preset_names() { return to_string_array(study::preset_names()); }

class StudySkeleton {
 public:
  mocap::Skeleton skeleton;
  bool loaded = false;
};

/// Parses the ASF -> {bones, name}.
val skeleton_load(StudySkeleton& s, std::string text, std::string file) {
  s.loaded = false;
  s.skeleton = mocap::parse_asf(text, file);
  s.loaded = true;
  val out = val::object();
  out.set("name", s.skeleton.name);
  out.set("bones", static_cast<int>(s.skeleton.size()));
  return out;
}

/// The preset's curve of frames [start, end) of an AMC text (end default: the file's frame
/// count). options: {preset: name, method: "dp"|"logsig", start, end, jointMap: text, joints:
/// some of the preset's joints (preset_joints_from_js)} -> {curve,
/// frames, jointMapApplies (with a jointMap: mocap::mapping_applies)} where frames is the number
/// of frames used; the curve carries its duration `seconds`. options.mirrored:
/// the curve of the mirrored clip (study::build_mirrored_curves; `distances --mirror`).
val skeleton_curve(StudySkeleton& s, std::string amc_text, std::string amc_file, val options) {
  if (!s.loaded) throw InvalidArgument("StudySkeleton: load() has not succeeded");
  const std::string preset = string_option(options, "preset", "default");
  study::StudyOptions o = study::preset(preset, study::parse_method(string_option(options, "method", "dp")));
  o.joint_map = overrides_of(string_option(options, "jointMap", ""));
  preset_joints_from_js(o, options, preset);
  const int start = int_option(options, "start", 0);
  const val end_js = own_option(options, "end");
  const int end = end_js.isUndefined() || end_js.isNull() ? mocap::count_amc_frames(amc_text) : int_option(options, "end", 0);
  return with_context(escape(amc_file, 200), [&] {
    const mocap::Motion motion = mocap::parse_amc_frames(amc_text, amc_file, s.skeleton, {start, end});
    val out = val::object();
    val curve = curve_to_js(study::study_curve(s.skeleton, motion, {0, motion.frames()}, o, amc_file,
                                               bool_option(options, "mirrored", false)));
    // Its duration, as build_curves gives the CLI's resolution policy (AMC: 120 Hz).
    curve.set("seconds", static_cast<double>(motion.frames() - 1) / study::clip_frame_rate(motion.frame_rate));
    out.set("curve", curve);
    out.set("frames", motion.frames());
    if (!o.joint_map.empty()) out.set("jointMapApplies", mocap::mapping_applies(s.skeleton, o.joint_map));
    return out;
  });
}

/// The canonical joints the skeleton maps (mocap::match_joints; with the mapping file `map_text`
/// when it applies to this skeleton, as a study applies maps) -> [name].
val skeleton_mapped_joints(StudySkeleton& s, std::string map_text) {
  if (!s.loaded) throw InvalidArgument("StudySkeleton: load() has not succeeded");
  const mocap::JointMapOverrides overrides = overrides_of(map_text);
  return to_string_array(
      mocap::match_joints(s.skeleton, mocap::mapping_applies(s.skeleton, overrides) ? overrides : mocap::JointMapOverrides{})
          .mapped_joints());
}

}  // namespace

EMSCRIPTEN_BINDINGS(lieshape_study) {
  emscripten::function("studyPreset", guarded<&study_preset>);
  emscripten::function("presetNames", guarded<&preset_names>);
  emscripten::class_<StudySkeleton>("StudySkeleton")
      .constructor<>()
      .function("load", guarded<&skeleton_load>)
      .function("curve", guarded<&skeleton_curve>)
      .function("mappedJoints", guarded<&skeleton_mapped_joints>);
}

}  // namespace lieshape::wasm
