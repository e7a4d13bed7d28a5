// Motion capture (cpp/mocap/): ASF/AMC parsing, forward kinematics for skeleton playback, motion
// -> curve (a study preset's, or SO(3)^n rotations, the thesis's SO(3)^23, SE(3)^n joint poses), manifests.
// A parsed clip (skeleton + motion) is a handle (embind class MocapClip) so one AMC is parsed once
// and then asked for joint positions and curves of any frame range; js/mocap.ts deletes it.
#include <algorithm>

#include <emscripten/bind.h>

#include <cmath>

#include "binding_options.hpp"
#include "binding_support.hpp"
#include "core/error_context.hpp"
#include "core/user_text.hpp"
#include "mocap_clip.hpp"
#include "mocap/clip_source.hpp"
#include "mocap/common_joints.hpp"
#include "mocap/mapped_curve.hpp"
#include "mocap/amc_parser.hpp"
#include "mocap/asf_parser.hpp"
#include "mocap/forward_kinematics.hpp"
#include "mocap/manifest.hpp"
#include "mocap/mirror.hpp"
#include "mocap/motion_curve.hpp"
#include "mocap/thesis_axes.hpp"
#include "srvt/unit_length.hpp"
#include "study/motion_study.hpp"

namespace lieshape::wasm {

/// {name, units, bones, parents, dofs, metersPerUnit} (also used by bind_bvh.cpp).
val skeleton_to_js(const mocap::Skeleton& s);

namespace {

/// Parses an ASF alone (to report its errors at once); -> skeleton_to_js.
val parse_asf(std::string text, std::string file) { return skeleton_to_js(mocap::parse_asf(text, file)); }

/// The mirror partner of a canonical joint name (mocap::mirror_joint_name).
val mirror_joint_name(std::string name) { return val(mocap::mirror_joint_name(name)); }

/// A JS array of joint names -> vector; `what` names the argument in errors.
std::vector<std::string> name_list(const val& list, const std::string& what) {
  if (!list.isArray()) throw InvalidArgument(what + " must be an array of joint names");
  std::vector<std::string> names;
  const unsigned n = list["length"].as<unsigned>();
  for (unsigned i = 0; i < n; ++i) {
    if (!list[i].isString()) throw InvalidArgument(what + "[" + std::to_string(i) + "] must be a joint name (a string)");
    names.push_back(list[i].as<std::string>());
  }
  return names;
}

/// mocap::common_joints: mapped (one array of canonical joint names per clip), wanted -> [name].
val common_joints(val mapped, val wanted, bool mirror) {
  if (!mapped.isArray()) throw InvalidArgument("jointLists must be an array with one array of joint names per clip");
  std::vector<std::vector<std::string>> lists;
  const unsigned n = mapped["length"].as<unsigned>();
  for (unsigned k = 0; k < n; ++k) lists.push_back(name_list(mapped[k], "jointLists[" + std::to_string(k) + "]"));
  return to_string_array(mocap::common_joints(lists, name_list(wanted, "wanted"), mirror));
}

/// Parses a manifest TSV -> [{label, amc, asf, start, end, line, name}] (end null: to the end of the file).
val parse_manifest(std::string text, std::string file) {
  const auto entries = mocap::parse_manifest(text, file);
  val out = val::array();
  for (size_t i = 0; i < entries.size(); ++i) {
    const auto& e = entries[i];
    val row = val::object();
    row.set("label", e.label);
    row.set("amc", e.amc);
    row.set("asf", e.asf);
    // A whole-file row ({0, 0}, manifest.hpp): start 0, end null (the end of the file).
    row.set("start", e.range.start);
    row.set("end", e.range.whole_file() ? val::null() : val(e.range.end));
    row.set("line", e.line);
    row.set("name", e.name());
    out.set(static_cast<unsigned>(i), row);
  }
  return out;
}

const MocapClip& loaded(const MocapClip& clip) {
  if (!clip.loaded) throw InvalidArgument("MocapClip: load() has not succeeded");
  return clip;
}

/// Parses ASF + AMC into the clip; -> {skeleton: skeleton_to_js, frames, firstFrameNumber, fullySpecified}.
val clip_load(MocapClip& clip, std::string asf_text, std::string asf_file, std::string amc_text, std::string amc_file) {
  clip.loaded = false;
  clip.bvh_rest.clear();
  mocap::Skeleton s = mocap::parse_asf(asf_text, asf_file);
  mocap::Motion m = mocap::parse_amc(amc_text, amc_file, s);
  clip.skeleton = std::move(s);
  clip.motion = std::move(m);
  clip.motion_file = amc_file;
  clip.loaded = true;
  val out = val::object();
  out.set("skeleton", skeleton_to_js(clip.skeleton));
  out.set("frames", clip.motion.frames());
  out.set("firstFrameNumber", clip.motion.first_frame_number);
  out.set("fullySpecified", clip.motion.fully_specified);
  out.set("frameRate", clip.motion.frame_rate);
  return out;
}

mocap::FrameRange range_option(const MocapClip& clip, const val& options) {
  mocap::FrameRange r{int_option(options, "start", 0), int_option(options, "end", clip.motion.frames())};
  return r;
}

/// Bone start/end points for frames [start, end) (every `stride`-th), in metres under the CMU
/// units reading (option lengthScale overrides): Float32Array frames x bones x 6
/// (S_k xyz, E_k xyz; forward_kinematics.hpp).
val clip_joint_positions(MocapClip& c, val options) {
  const MocapClip& clip = loaded(c);
  const mocap::FrameRange r = range_option(clip, options);
  // One frame is a pose (curves need two, mocap::check_frame_range).
  if (r.start < 0 || r.end > clip.motion.frames() || r.end <= r.start)
    throw InvalidArgument("jointPositions: frame range [" + std::to_string(r.start) + ", " + std::to_string(r.end) +
                          ") is not a range of >= 1 frame within [0, " + std::to_string(clip.motion.frames()) + ")");
  const int stride = int_option(options, "stride", 1);
  if (stride < 1) throw InvalidArgument("option 'stride' must be >= 1");
  mocap::FkOptions fk;
  fk.length_scale = number_option(options, "lengthScale", mocap::cmu_meters_per_unit(clip.skeleton.units));
  if (!(fk.length_scale > 0.0) || !std::isfinite(fk.length_scale)) throw InvalidArgument("option 'lengthScale' must be finite and > 0");
  const size_t bones = static_cast<size_t>(clip.skeleton.size());
  std::vector<float> out;
  out.reserve(static_cast<size_t>((r.size() + stride - 1) / stride) * bones * 6);
  for (int f = r.start; f < r.end; f += stride) {
    const auto poses = mocap::forward_kinematics(clip.skeleton, clip.motion, f, fk);
    for (const auto& p : poses) {
      for (int i = 0; i < 3; ++i) out.push_back(static_cast<float>(p.start[i]));
      for (int i = 0; i < 3; ++i) out.push_back(static_cast<float>(p.end[i]));
    }
  }
  return val::global("Float32Array").new_(emscripten::typed_memory_view(out.size(), out.data()));
}

/// `curve` with `rootFactor`: the index of the factor of `factors` (each factor's joint) that is
/// the root, which the search's heading removal turns (study::search_heading); none when no
/// factor is.
val with_root_factor(val curve, const std::vector<std::string>& factors) {
  const auto root = std::find(factors.begin(), factors.end(), "root");
  if (root != factors.end()) curve.set("rootFactor", static_cast<int>(root - factors.begin()));
  return curve;
}

/// The clip's curve on frames [start, end). Either a study preset, options.preset 'default' |
/// 'thesis' with options.method 'dp' (default) | 'logsig': exactly the curve `lieshape distances
/// --preset NAME --method M` builds (study::study_curve); or a hand-built curve, options.kind
/// 'rotations' (SO(3)^n local joint rotations of options.joints, default all rotating bones),
/// 'thesis' (the thesis's SO(3)^23) or 'poses' (SE(3)^n joint poses, metres by default), with
/// options.unitLength (per-joint, Euclidean; srvt/unit_length.hpp). Joints are canonical (CMU
/// ASF) names, found through the skeleton's joint mapping (mocap/joint_mapping.hpp;
/// options.jointMap = the text of a mapping file overrides it), as the CLI's study does.
/// options.mirrored: the curve of the mirrored clip (mocap/mirror.hpp; left <-> right), which the
/// mirror-invariant distance compares with (`lieshape distances --mirror`). It needs the joints by
/// canonical name: a preset, kind 'thesis', or options.joints.
val clip_curve_at_samples(MocapClip& c, val options) {
  const MocapClip& clip = loaded(c);
  const mocap::FrameRange r = range_option(clip, options);
  const std::string preset = string_option(options, "preset", "");
  const std::string kind = string_option(options, "kind", "");
  const bool mirrored = bool_option(options, "mirrored", false);
  const std::string map_text = string_option(options, "jointMap", "");
  const mocap::JointMapOverrides overrides = overrides_of(map_text);
  check_bvh_axes(clip, overrides);
  if (!preset.empty()) {
    if (!kind.empty() || !own_option(options, "unitLength").isUndefined() || !own_option(options, "lengthScale").isUndefined())
      throw InvalidArgument("options.preset fixes the curve: kind, unitLength and lengthScale cannot be given with it");
    study::StudyOptions o = study::preset(preset, study::parse_method(string_option(options, "method", "dp")));
    o.joint_map = overrides;
    preset_joints_from_js(o, options, preset);
    return with_context(escape(clip.motion_file, 200), [&] {
      return with_root_factor(curve_to_js(study::study_curve(clip.skeleton, clip.motion, r, o, clip.motion_file, mirrored)),
                              o.curves == study::CurveKind::ThesisSlots ? std::vector<std::string>{}
                              : o.joints.empty()                        ? mocap::default_curve_joints(clip.skeleton)
                                                                        : o.joints);
    });
  }
  if (!own_option(options, "method").isUndefined()) throw InvalidArgument("options.method needs options.preset");
  const std::vector<std::string> joints = joints_option(options, {});
  if (mirrored && joints.empty() && kind != "thesis")
    throw InvalidArgument("options.mirrored needs the joints by name (left/right pairs): give options.joints, "
                          "kind 'thesis' or a preset");
  // factors: the canonical joint of each factor of `curve` ("" = an identity slot).
  auto finish = [&](curve::DiscreteCurve curve, const std::vector<std::string>& factors) {
    if (mirrored)
      curve = mocap::mirror_curve(curve, mocap::mirror_partners(factors),
                                  kind == "thesis" ? 0
                                                   : mocap::mirror_axis(clip.skeleton, clip.motion, mocap::match_joints(clip.skeleton, overrides, clip.motion_file),
                                                                        clip.motion_file));
    if (bool_option(options, "unitLength", false))
      curve = srvt::unit_length_curve(curve, {srvt::SrvtNormalization::PerFactor, lie::AlgebraMetric::euclidean(), 0.0, std::nullopt});
    return with_root_factor(curve_to_js(curve), kind == "thesis" ? std::vector<std::string>{}
                                                : factors.empty() ? mocap::default_curve_joints(clip.skeleton)
                                                                  : factors);
  };
  if (kind != "poses" && !own_option(options, "lengthScale").isUndefined())
    throw InvalidArgument("options.lengthScale scales positions: it applies to kind 'poses' only, not to '" +
                          (kind.empty() ? std::string("rotations") : kind) + "'");
  std::optional<mocap::MappedJoints> mapped;
  if (!joints.empty() && kind != "thesis")
    mapped = mocap::resolve_mapped_joints(clip.skeleton, mocap::match_joints(clip.skeleton, overrides, clip.motion_file),
                                          joints, clip.motion_file);
  if (kind == "rotations" || kind.empty()) {
    if (mapped) return finish(mocap::mapped_rotation_curve(clip.skeleton, clip.motion, r, *mapped), joints);
    return finish(mocap::joint_rotation_curve(clip.skeleton, clip.motion, r, {}), {});
  }
  if (kind == "thesis" && mocap::is_bvh_path(clip.motion_file))
    throw InvalidArgument(clip.motion_file + ": the thesis curve reproduces the thesis's code on CMU ASF/AMC files only "
                                            "(its curves hold the raw AMC angles); use kind 'rotations' for BVH files");
  if (kind == "thesis") {
    with_context(clip.motion_file, [&] { mocap::check_thesis_axes(clip.skeleton); });
    return finish(mocap::thesis_rotation_curve(clip.skeleton, clip.motion, r), mocap::thesis_slot_joints());
  }
  if (kind == "poses") {
    mocap::PoseCurveOptions po;
    po.length_scale = number_option(options, "lengthScale", mocap::cmu_meters_per_unit(clip.skeleton.units));
    if (mapped) return finish(mocap::mapped_pose_curve(clip.skeleton, clip.motion, r, *mapped, po.length_scale), joints);
    return finish(mocap::joint_pose_curve(clip.skeleton, clip.motion, r, po), {});
  }
  throw InvalidArgument("unknown curve kind '" + kind + "' (rotations, thesis or poses)");
}

/// clip_curve_at_samples's curve with its duration `seconds` ((frames - 1) / the file's frame rate,
/// 120 for AMC), which the resolution policy reads wherever the curve goes (align, curve sets,
/// search, the elastic mean), as the CLI's study does (study::build_curves).
val clip_curve(MocapClip& c, val options) {
  val curve = clip_curve_at_samples(c, options);
  curve.set("seconds", (curve["samples"].as<double>() - 1.0) / study::clip_frame_rate(loaded(c).motion.frame_rate));
  return curve;
}

}  // namespace

/// {name, units: {mass, length, angle}, bones: [names], parents: Int32Array, dofs: [[dof names]],
///  metersPerUnit}
val skeleton_to_js(const mocap::Skeleton& s) {
  val out = val::object();
  out.set("name", s.name);
  val units = val::object();
  units.set("mass", s.units.mass);
  units.set("length", s.units.length);
  units.set("angle", std::string(s.units.angle == mocap::AngleUnit::Degrees ? "deg" : "rad"));
  out.set("units", units);
  std::vector<std::string> names;
  std::vector<int> parents;
  val dofs = val::array();
  for (size_t b = 0; b < s.bones.size(); ++b) {
    names.push_back(s.bones[b].name);
    parents.push_back(s.bones[b].parent);
    std::vector<std::string> d;
    for (const auto dof : s.bones[b].dofs) d.push_back(mocap::to_string(dof));
    dofs.set(static_cast<unsigned>(b), to_string_array(d));
  }
  out.set("bones", to_string_array(names));
  out.set("parents", to_int32_array(parents.data(), parents.size()));
  out.set("dofs", dofs);
  out.set("metersPerUnit", mocap::cmu_meters_per_unit(s.units));
  return out;
}

EMSCRIPTEN_BINDINGS(lieshape_mocap) {
  emscripten::function("parseAsf", guarded<&parse_asf>);
  emscripten::function("parseManifest", guarded<&parse_manifest>);
  emscripten::function("mirrorJointName", guarded<&mirror_joint_name>);
  emscripten::function("commonJoints", guarded<&common_joints>);
  emscripten::class_<MocapClip>("MocapClip")
      .constructor<>()
      .function("load", guarded<&clip_load>)
      .function("jointPositions", guarded<&clip_joint_positions>)
      .function("curve", guarded<&clip_curve>);
}

}  // namespace lieshape::wasm
