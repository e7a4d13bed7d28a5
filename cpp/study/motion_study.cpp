#include "study/motion_study.hpp"

#include <algorithm>
#include <exception>
#include <map>
#include <optional>

#include "analysis/dp_distance_matrix.hpp"
#include "analysis/feature_distance_matrix.hpp"
#include "core/error.hpp"
#include "core/error_context.hpp"
#include "core/parallel_for.hpp"
#include "core/user_text.hpp"
#include "mocap/forward_kinematics.hpp"
#include "curve/factor_weights.hpp"
#include "mocap/mirror.hpp"
#include "mocap/amc_parser.hpp"
#include "mocap/amc_window.hpp"
#include "mocap/asf_parser.hpp"
#include "mocap/clip_source.hpp"
#include "mocap/common_joints.hpp"
#include "mocap/mapped_curve.hpp"
#include "mocap/thesis_axes.hpp"
#include "srvt/unit_length.hpp"

namespace lieshape::study {

Method parse_method(const std::string& name) {
  if (name == "dp") return Method::Dp;
  if (name == "logsig") return Method::LogSignature;
  throw InvalidArgument("unknown method '" + name + "' (dp or logsig)");
}

CurveKind parse_curve_kind(const std::string& name) {
  if (name == "rotations") return CurveKind::JointRotations;
  if (name == "thesis") return CurveKind::ThesisSlots;
  if (name == "poses") return CurveKind::JointPoses;
  throw InvalidArgument("unknown curve kind '" + name + "' (rotations, thesis or poses)");
}

std::vector<std::string> preset_names() { return {"default", "thesis"}; }

double clip_frame_rate(double file_rate, double given) {
  return given > 0.0 ? given : file_rate > 0.0 ? file_rate : kAcclaimFramesPerSecond;
}

int preset_version(const std::string& name) {
  // 2: heading removed, squared-L2 DP energy; 3: mirror-invariant, time-augmented log-signature;
  // 4: the DP at 30 samples per second (docs/evaluation.md)
  if (name == "default") return 4;
  if (name == "thesis") return 1;
  throw InvalidArgument("unknown preset '" + name + "' (thesis or default)");
}

StudyOptions preset(const std::string& name, Method method) {
  StudyOptions o;
  o.method = method;
  o.preset_version = preset_version(name);
  o.preset_name = name;
  if (name == "thesis") {
    o.curves = CurveKind::ThesisSlots;
    // Divide by the Frobenius norm of the skew matrix, compare vee coordinates (the code's SRVT).
    o.dp.srvt = {srvt::SrvtNormalization::PerFactor, lie::AlgebraMetric::euclidean(), 1e-6,
                 lie::AlgebraMetric::frobenius()};
    o.dp.dp = {10, align::DpEnergy::SumOfNorms, 1e-9, true};
    o.logsig = {3, signature::LogSignatureInput::ThesisVelocityPoints, lie::AlgebraMetric::euclidean()};
    o.first_curve_by_name = true;
    return o;
  }
  if (name == "default") {
    o.curves = CurveKind::JointRotations;
    o.joints = mocap::thesis_joint_names();
    // Unit length helps the DP (0.896 vs 0.793) but hurts the log-signature (0.153 vs 0.670).
    o.unit_length = method == Method::Dp;
    o.dp.srvt = {srvt::SrvtNormalization::PerFactor, lie::AlgebraMetric::euclidean(), 0.0, std::nullopt};
    // Chosen by leave-one-subject-out on the thesis's windows and on whole recordings
    // (docs/evaluation.md): the log-signature's logsig:default+heading+mirror+time is the
    // protocol's choice on both; the DP's dp:default+heading+squared is the best candidate at one
    // DP a pair (the mirror candidates cost two; `--mirror` turns them on).
    o.heading = mocap::Heading::RemoveInitial;
    o.dp.dp = {10, method == Method::Dp ? align::DpEnergy::SquaredL2 : align::DpEnergy::SumOfNorms, 0.0, false};
    // Version 4: the same protocol over the resolution policy's rate (120, 60 or 30 samples per
    // second; mean criterion 0.897, 0.890, 0.907) chose 30, at a quarter of the DP's work.
    o.dp.resolution.samples_per_second = 30.0;
    o.logsig = {3, signature::LogSignatureInput::Increments, lie::AlgebraMetric::euclidean()};
    if (method == Method::LogSignature) {
      o.mirror = true;
      o.logsig.time_augmented = true;
    }
    return o;
  }
  throw InvalidArgument("unknown preset '" + name + "' (thesis or default)");
}

namespace {

// The mapping file's overrides for this skeleton: none when it names no joint of it (a CMU ASF
// clip beside the BVH export the file was written for; mocap::mapping_applies).
const mocap::JointMapOverrides& joint_map_for(const mocap::Skeleton& skeleton, const StudyOptions& options) {
  static const mocap::JointMapOverrides none;
  return mocap::mapping_applies(skeleton, options.joint_map) ? options.joint_map : none;
}

}  // namespace

std::vector<std::string> study_joints(const std::vector<const mocap::Skeleton*>& skeletons,
                                      const std::vector<std::string>& files, const StudyOptions& options) {
  if (!options.joints_available || options.joints.empty()) return options.joints;
  std::vector<std::vector<std::string>> mapped;
  for (const mocap::Skeleton* s : skeletons) mapped.push_back(mocap::match_joints(*s, joint_map_for(*s, options)).mapped_joints());
  const std::vector<std::string> keep = mocap::common_joints(mapped, options.joints, options.mirror);
  if (keep.empty())
    throw InvalidArgument("--joints available: no joint of the list is found in every clip's skeleton (" +
                          std::to_string(files.size()) + " clips)");
  return keep;
}

std::string clip_context(const MotionSource& m) {
  const std::string frames = m.range.whole_file()
                                 ? std::string("all frames")
                                 : "frames " + std::to_string(m.range.start) + " to " + std::to_string(m.range.end);
  const std::string name = m.name.empty() ? m.amc_file : m.name;
  const std::string where = m.origin.empty() ? "" : escape(m.origin, 200) + ": ";
  if (name == m.amc_file) return where + "clip " + escape(m.amc_file, 200) + " (" + frames + ")";  // named by its file
  return where + "clip " + escape(name) + " (" + escape(m.amc_file, 200) + ", " + frames + ")";
}

namespace {

// StudyOptions::pose_length_scale for this clip's skeleton.
double pose_scale(const mocap::Skeleton& skeleton, const StudyOptions& options) {
  if (!(options.pose_length_scale >= 0.0) || !std::isfinite(options.pose_length_scale))
    throw InvalidArgument("the pose length scale must be finite and > 0 (0: each clip in metres), got " +
                          format_number(options.pose_length_scale));
  return options.pose_length_scale > 0.0 ? options.pose_length_scale : mocap::cmu_meters_per_unit(skeleton.units);
}

// Heading, per-joint weights, mirror and unit length on a built curve whose factors are `joints`.
// `mirror_axis`: mocap::mirror_axis of the clip's skeleton when `mirrored`.
curve::DiscreteCurve finish_curve(curve::DiscreteCurve c, const std::vector<std::string>& joints,
                                  const StudyOptions& options, bool mirrored, int mirror_axis) {
  if (options.heading != mocap::Heading::Keep) {
    if (options.curves == CurveKind::ThesisSlots)
      throw InvalidArgument("heading removal applies to rotation and pose curves, not to the thesis's slots");
    const auto root = std::find(joints.begin(), joints.end(), "root");
    if (root != joints.end()) c = mocap::remove_heading(c, static_cast<int>(root - joints.begin()), options.heading);
  }
  if (!options.joint_weights.empty()) {
    VectorXd w = VectorXd::Ones(static_cast<Eigen::Index>(joints.size()));
    for (const auto& [name, weight] : options.joint_weights) {
      const auto it = std::find(joints.begin(), joints.end(), name);
      if (it == joints.end()) throw InvalidArgument("joint weight for '" + name + "', which is not a joint of the curve");
      w[it - joints.begin()] = weight;
    }
    c = curve::weight_factors(c, w);
  }
  if (mirrored) c = mocap::mirror_curve(c, mocap::mirror_partners(joints), mirror_axis);
  if (options.unit_length) c = srvt::unit_length_curve(c, options.dp.srvt);
  return c;
}

// One clip's curve (study_curve), optionally of the mirrored clip.
curve::DiscreteCurve make_curve(const mocap::Skeleton& skeleton, const mocap::Motion& motion,
                                const mocap::FrameRange& range, const StudyOptions& options, const std::string& file,
                                bool mirrored) {
  mocap::check_frame_range(range, motion.frames(), "frames");
  std::vector<std::string> factors;  // the joint of each factor of the curve
  curve::DiscreteCurve c = [&]() -> curve::DiscreteCurve {
    if (options.curves == CurveKind::ThesisSlots) {
      if (mocap::is_bvh_path(file))
        throw InvalidArgument(std::string("the thesis preset reproduces the thesis's code on CMU ASF/AMC files only "
                                          "(its curves hold the raw AMC angles); use --preset default for BVH files"));
      mocap::check_thesis_axes(skeleton);  // its slots hold the AMC angles alone (thesis_axes.hpp)
      factors = mocap::thesis_slot_joints();
      return mocap::thesis_rotation_curve(skeleton, motion, range);
    }
    if (options.joints.empty()) {
      const std::vector<std::string> own = mocap::default_curve_joints(skeleton);
      factors = own;
      if (options.curves == CurveKind::JointRotations) return mocap::joint_rotation_curve(skeleton, motion, range, {own});
      mocap::PoseCurveOptions po;
      po.length_scale = pose_scale(skeleton, options);
      po.joints = own;
      return mocap::joint_pose_curve(skeleton, motion, range, po);
    }
    factors = options.joints;
    const mocap::JointMapping mapping = mocap::match_joints(skeleton, joint_map_for(skeleton, options), file);
    const mocap::MappedJoints mapped = mocap::resolve_mapped_joints(skeleton, mapping, options.joints, file);
    if (options.curves == CurveKind::JointRotations) return mocap::mapped_rotation_curve(skeleton, motion, range, mapped);
    return mocap::mapped_pose_curve(skeleton, motion, range, mapped, pose_scale(skeleton, options));
  }();
  // The thesis's slots hold raw AMC angles of CMU skeletons: their mirror is along X.
  int axis = 0;
  if (mirrored && options.curves != CurveKind::ThesisSlots) {
    const mocap::JointMapping mapping = mocap::match_joints(skeleton, joint_map_for(skeleton, options), file);
    // The partners are found by CMU name (mirror.hpp): the skeleton's own names must be those.
    if (options.joints.empty() && !mapping.identity(skeleton))
      throw InvalidArgument("mirror: the curve has every joint of " + escape(file, 200) +
                            " under its own names, which are not CMU's, so left and right cannot be paired; "
                            "select the joints by CMU name (e.g. --joints thesis)");
    axis = mocap::mirror_axis(skeleton, motion, mapping, file);
  }
  return finish_curve(std::move(c), factors, options, mirrored, axis);
}

}  // namespace

curve::DiscreteCurve study_curve(const mocap::Skeleton& skeleton, const mocap::Motion& motion,
                                 const mocap::FrameRange& range, const StudyOptions& options, const std::string& file,
                                 bool mirrored) {
  return make_curve(skeleton, motion, range, options, file, mirrored);
}

namespace {

std::vector<curve::DiscreteCurve> build(const std::vector<MotionSource>& motions, const StudyOptions& options,
                                        bool mirrored, std::vector<double>* seconds, int threads) {
  // Each distinct ASF once (serially, in order), then the clips in parallel (core/parallel_for:
  // the error of the first bad clip in manifest order, as a serial loop gives; a bad ASF's error
  // is thrown by the clips that use it).
  struct Asf {
    std::optional<mocap::Skeleton> skeleton;
    std::exception_ptr error;
  };
  std::map<std::string, Asf> asf_skeletons;  // by ASF file name
  for (const MotionSource& m : motions)
    if (!mocap::is_bvh_path(m.amc_file) && !asf_skeletons.count(m.asf_file)) {
      Asf& a = asf_skeletons[m.asf_file];
      try {
        a.skeleton = mocap::parse_asf(m.asf_text, m.asf_file);
      } catch (...) {
        a.error = std::current_exception();
      }
    }
  std::vector<mocap::SkeletonMotion> clips(motions.size());
  std::vector<char> windowed(motions.size(), 0);  // parsed as the range's frames only
  parallel_for(motions.size(), threads, [&](size_t i) {
    const MotionSource& m = motions[i];
    if (mocap::is_bvh_path(m.amc_file)) {
      clips[i] = mocap::parse_clip("", "", m.amc_text, m.amc_file, options.joint_map);
      return;
    }
    const Asf& asf = asf_skeletons.at(m.asf_file);
    if (asf.error) std::rethrow_exception(asf.error);
    const mocap::Skeleton& skeleton = *asf.skeleton;
    clips[i].skeleton = skeleton;
    // Only the range's frames are parsed (mocap/amc_window.hpp); {0, 0} = the whole file.
    const bool whole = m.range.whole_file();
    clips[i].motion = whole ? mocap::parse_amc(m.amc_text, m.amc_file, skeleton)
                            : with_context(clip_context(m), [&] {
                                return mocap::parse_amc_frames(m.amc_text, m.amc_file, skeleton, m.range);
                              });
    windowed[i] = !whole ? 1 : 0;
  });
  std::vector<const mocap::Skeleton*> skeletons;
  std::vector<std::string> files;
  for (size_t i = 0; i < clips.size(); ++i) {
    skeletons.push_back(&clips[i].skeleton);
    files.push_back(motions[i].amc_file);
  }
  // A study's check; search builds its clips one by one (study/motion_search.hpp), where a clip
  // the map does not apply to is no error.
  if (!options.joint_map.empty() && skeletons.size() > 1 &&
      std::none_of(skeletons.begin(), skeletons.end(),
                   [&](const mocap::Skeleton* s) { return mocap::mapping_applies(*s, options.joint_map); }))
    throw InvalidArgument("the joint mapping file names no joint of any clip's skeleton (it is applied to the skeletons "
                          "that have at least one of its joints); check its joint names against `lieshape joints`");
  const std::vector<std::string> joints = study_joints(skeletons, files, options);
  StudyOptions resolved = options;
  resolved.joints = joints;
  const bool own_joints = options.curves != CurveKind::ThesisSlots && joints.empty();
  // "All joints" mode: every clip must have the first clip's.
  const std::vector<std::string> first =
      own_joints && !clips.empty() ? mocap::default_curve_joints(clips[0].skeleton) : std::vector<std::string>{};
  std::vector<std::optional<curve::DiscreteCurve>> built(clips.size());
  std::vector<double> durations(clips.size(), 0.0);
  parallel_for(clips.size(), threads, [&](size_t i) {
    const MotionSource& m = motions[i];
    const mocap::Skeleton& skeleton = clips[i].skeleton;
    const mocap::Motion& motion = clips[i].motion;
    with_context(clip_context(m), [&] {
      const mocap::FrameRange range = m.range.whole_file() ? mocap::all_frames(motion)
                                      : windowed[i]                         ? mocap::all_frames(motion)
                                                                             : m.range;
      mocap::check_frame_range(range, motion.frames(), "frames");
      if (own_joints) {
        const std::vector<std::string> own = mocap::default_curve_joints(skeleton);
        if (own != first)
          throw InvalidArgument("every joint of the skeleton (--joints all) needs one shared skeleton, but its "
                                "joints differ from those of " + motions[0].amc_file +
                                " (" + std::to_string(own.size()) + " vs " + std::to_string(first.size()) +
                                " rotating joints); compare canonical joints instead (e.g. --joints thesis)");
      }
      built[i] = make_curve(skeleton, motion, range, resolved, m.amc_file, mirrored);
      if (seconds) {
        const double fps = clip_frame_rate(motion.frame_rate, m.frames_per_second);
        if (!std::isfinite(fps)) throw InvalidArgument("the frame rate must be a finite number of frames per second");
        durations[i] = static_cast<double>(built[i]->size() - 1) / fps;
      }
    });
  });
  std::vector<curve::DiscreteCurve> curves;
  curves.reserve(built.size());
  for (auto& c : built) curves.push_back(std::move(*c));
  if (seconds) seconds->insert(seconds->end(), durations.begin(), durations.end());
  return curves;
}

}  // namespace

std::vector<curve::DiscreteCurve> build_curves(const std::vector<MotionSource>& motions,
                                               const StudyOptions& options, std::vector<double>* seconds,
                                               int threads) {
  return build(motions, options, false, seconds, threads);
}

std::vector<curve::DiscreteCurve> build_mirrored_curves(const std::vector<MotionSource>& motions,
                                                        const StudyOptions& options, int threads) {
  return build(motions, options, true, nullptr, threads);
}

namespace {
std::string curve_name(const std::vector<std::string>& names, size_t i) {
  return i < names.size() ? "clip " + escape(names[i]) : "curve " + std::to_string(i + 1);
}
}  // namespace

StudyPairs::StudyPairs(const std::vector<curve::DiscreteCurve>& curves, const StudyOptions& options,
                       const std::vector<std::string>& names, const std::vector<double>& seconds,
                       const std::vector<curve::DiscreteCurve>& mirrored, int threads)
    : n_(static_cast<int>(curves.size())), options_(options), names_(names) {
  if (options.mirror && mirrored.size() != curves.size())
    throw DimensionMismatch("mirror invariance (options.mirror; the default preset's log-signature has it) needs the "
                            "mirrored curve of every clip (build_mirrored_curves): " +
                            std::to_string(mirrored.size()) + " for " + std::to_string(curves.size()) + " clips");
  // Curves 0..n-1, then (mirror) their mirrors n..2n-1: f(curve, clip) into slot k, in parallel.
  const size_t total = curves.size() + (options.mirror ? mirrored.size() : 0);
  const auto each = [&](auto&& f) {
    parallel_for(total, threads, [&](size_t k) {
      if (k < curves.size()) f(curves[k], k, k);
      else f(mirrored[k - curves.size()], k - curves.size(), k);
    });
  };
  if (options.method == Method::LogSignature) {
    std::vector<VectorXd> features(total);
    each([&](const curve::DiscreteCurve& c, size_t clip, size_t k) {
      features[k] = with_context(curve_name(names, clip), [&] { return signature::curve_log_signature(c, options.logsig); });
    });
    unit_features_ = analysis::normalized_features(features);
    return;
  }
  if (options.first_curve_by_name && names.size() != curves.size())
    throw DimensionMismatch("first_curve_by_name needs one name per curve");
  if (!seconds.empty() && seconds.size() != curves.size())
    throw DimensionMismatch(std::to_string(seconds.size()) + " durations for " + std::to_string(curves.size()) +
                            " curves");
  options.dp.resolution.validate();
  std::vector<std::optional<align::PreparedCurve>> prepared(total);
  each([&](const curve::DiscreteCurve& c, size_t clip, size_t k) {
    prepared[k] = with_context(curve_name(names, clip), [&] {
      return align::prepare_curve(c, options.dp.srvt, seconds.empty() ? 0.0 : seconds[clip]);
    });
  });
  prepared_.reserve(total);
  for (auto& p : prepared) prepared_.push_back(std::move(*p));
}

double StudyPairs::between(int a, int b) const {
  if (options_.method == Method::LogSignature)
    return analysis::unit_feature_distance(unit_features_[static_cast<size_t>(a)], unit_features_[static_cast<size_t>(b)]);
  if (options_.first_curve_by_name && names_[static_cast<size_t>(b % n_)] < names_[static_cast<size_t>(a % n_)])
    std::swap(a, b);
  return align::align_prepared(prepared_[static_cast<size_t>(a)], prepared_[static_cast<size_t>(b)], options_.dp).distance;
}

double StudyPairs::operator()(int i, int j) const {
  // Mirror invariance: min(d(a, b), d(a, mirror b)). For the DP d(a, mirror b) = d(mirror a, b),
  // the mirror being an isometry of the SRVT norms; for (4.28) only nearly, the Lyndon basis not
  // being orthonormal (analysis/feature_distance_matrix.hpp), so i < j decides which is mirrored.
  return options_.mirror ? std::min(between(i, j), between(i, n_ + j)) : between(i, j);
}

RowMatrix distance_matrix(const std::vector<curve::DiscreteCurve>& curves, const StudyOptions& options,
                          const analysis::DistanceMatrixOptions& matrix, const std::vector<std::string>& names,
                          const std::vector<double>& seconds, const std::vector<curve::DiscreteCurve>& mirrored) {
  const StudyPairs pairs(curves, options, names, seconds, mirrored, matrix.threads);
  return analysis::distance_matrix(pairs.size(), [&pairs](int i, int j) { return pairs(i, j); }, matrix);
}

RowMatrix motion_distance_matrix(const std::vector<MotionSource>& motions, const StudyOptions& options,
                                 const analysis::DistanceMatrixOptions& matrix) {
  std::vector<std::string> names;
  for (const auto& m : motions) names.push_back(m.name);
  std::vector<double> seconds;
  const std::vector<curve::DiscreteCurve> curves = build_curves(motions, options, &seconds, matrix.threads);
  const std::vector<curve::DiscreteCurve> mirrored =
      options.mirror ? build_mirrored_curves(motions, options, matrix.threads) : std::vector<curve::DiscreteCurve>{};
  return distance_matrix(curves, options, matrix, names, seconds, mirrored);
}

}  // namespace lieshape::study
