#pragma once
/// \file motion_study.hpp
/// Comparing a set of motion-capture clips (thesis chapter 5): which curve each clip becomes,
/// which distance is used, and the named presets.
///
/// Presets (`preset(name, method)`):
///  - "thesis": reproduces the thesis's code (../shared/reference/README.md): the 23-slot
///    SO(3)^23 curves of mocap::thesis_rotation_curve; DP with per-joint SRVT divided by the
///    Frobenius norm, in vee coordinates (zero tolerance 1e-6), sum-of-norms energy, lambda = 1e-9 and the code's two quirks;
///    log-signature of the velocities eta_k taken as path points (ThesisVelocityPoints); each DP
///    pair aligned with the clip whose name sorts first as the first curve.
///  - "default" (version 4): our best method, chosen by the leave-one-subject-out protocol
///    (docs/evaluation.md, `lieshape evaluate`) on the thesis's windows and on whole recordings,
///    among the candidates that the CLI, the npm package and the demo all compute, at one DP a
///    pair: joint-local rotations C M C^{-1} (mocap::joint_rotation_curve) of the thesis's 21
///    joints (hands, fingers, thumbs and toes left out), the root's heading at the clip's first
///    frame removed (mocap/heading.hpp: a turned copy gives the same curve), per-joint SRVT in the
///    Euclidean vee norm; DP: each curve rescaled to unit SRVT length (`unit_length`), squared-L2
///    energy (the direct discretisation of 2.18) at depth 10 without quirks or regulariser, compared
///    at 30 samples per second of motion (the resolution policy, align/resolution_policy.hpp: a
///    whole CMU clip of n frames at 120 Hz at about n / 4 + 1 samples; LOSO mean PCA-cosine
///    silhouette / ARI: whole recordings 0.870 / 0.973, windows 0.866 / 0.919; at 120 samples per
///    second 0.896 / 0.973 and 0.839 / 0.879; the thesis's 0.183 / 0.530 and 0.709 / 0.863);
///    log-signature: level 3 of the increments (4.13) of the same curves without the rescaling, time augmented, mirror invariant (`mirror`:
///    the nearer of a clip and its mirror; whole recordings 0.776 / 0.915, windows 0.840 / 0.902;
///    the thesis's 0.656 / 0.733 and 0.557 / 0.658). Version 3 (2026-12-22) compared the DP's
///    clips at 120 samples per second; version 2 (2026-12-21) had the log-signature without time
///    and mirror; version 1 no heading removal and the sum-of-norms DP energy.
///
/// A preset is a named, versioned pipeline configuration and is defined only here: the CLI
/// (`--preset`), the wasm module (the `preset` option of js/, bind_study.cpp) and so the npm
/// package and the demo all read `preset()`. Changing a preset's values means bumping its version
/// (`preset_version`), which the CLI and js/ report.
#include <atomic>
#include <map>
#include <string>
#include <vector>

#include "align/dp_alignment.hpp"
#include "analysis/distance_matrix.hpp"
#include "curve/discrete_curve.hpp"
#include "mocap/joint_mapping.hpp"
#include "mocap/heading.hpp"
#include "mocap/motion_curve.hpp"
#include "signature/curve_signature.hpp"

namespace lieshape::study {

enum class Method { Dp, LogSignature };
enum class CurveKind {
  JointRotations,  ///< SO(3)^n, local joint rotations (mocap::joint_rotation_curve)
  ThesisSlots,     ///< SO(3)^23 as the thesis's code built it
  JointPoses,      ///< SE(3)^n, world poses from forward kinematics
};

Method parse_method(const std::string& name);          ///< "dp" | "logsig"
CurveKind parse_curve_kind(const std::string& name);   ///< "rotations" | "thesis" | "poses"

struct StudyOptions {
  std::string preset_name;  ///< the preset these options came from ("" when built by hand)
  int preset_version = 0;
  Method method = Method::Dp;
  CurveKind curves = CurveKind::JointRotations;
  align::AlignmentOptions dp;
  signature::CurveSignatureOptions logsig;
  /// Rescale every curve's velocities so that its SRVT has unit L2 norm (||q||^2 = int ||eta|| ds
  /// = 1, per-factor norms summed for PerFactor): compares shapes independently of how much
  /// (how vigorously) a clip moves. c_{k+1} = exp(alpha (s_{k+1} - s_k) eta_k) c_k.
  bool unit_length = false;
  /// Joints of JointRotations / JointPoses curves: canonical (CMU ASF) names, found in each
  /// clip's skeleton through its joint mapping (mocap/joint_mapping.hpp, mocap/mapped_curve.hpp);
  /// empty: every bone with a rotational dof of the clip's own skeleton ("all joints": every clip
  /// must then have the same joints).
  std::vector<std::string> joints;
  /// Keep only those of `joints` that every clip's skeleton has (instead of an error).
  bool joints_available = false;
  /// User mapping entries (mocap::parse_joint_map), applied to every skeleton.
  mocap::JointMapOverrides joint_map;
  /// Position scale for JointPoses (file length units -> the unit of the SE(3) translations).
  /// 0 (the default): each clip in metres, by its skeleton's units (mocap::cmu_meters_per_unit: an
  /// ASF's `:units length`, a BVH file's guessed unit), as the npm MocapClip.curve does; in file
  /// units one clip written in centimetres and in metres was 0.68 apart (a different motion 0.90).
  double pose_length_scale = 0.0;
  /// The DP is not symmetric: for i < j it aligns curve j to curve i, unless this is set, when
  /// the clip whose name sorts first (std::string <) is the first curve -- what the thesis's code
  /// did (`if key_1 <= key_2` over AMC file names in multiprocess_reparameterization.py).
  bool first_curve_by_name = false;
  /// Global heading (mocap/heading.hpp) of JointRotations / JointPoses curves with the root among
  /// their joints; Keep for ThesisSlots (anything else is rejected there).
  mocap::Heading heading = mocap::Heading::Keep;
  /// Mirror invariance (mocap/mirror.hpp): the distance of a pair is the smaller of d(a, b) and
  /// d(a, mirror(b)). The joints must come in left/right pairs.
  bool mirror = false;
  /// Per-joint weights by joint name (curve/factor_weights.hpp), applied before unit_length;
  /// joints not listed keep weight 1. A name that is not a factor of the curve is an error.
  std::map<std::string, double> joint_weights;
};

/// The named preset ("thesis" or "default") for a method; throws InvalidArgument otherwise.
StudyOptions preset(const std::string& name, Method method);
/// The preset names, in the order of `lieshape distances --help`.
std::vector<std::string> preset_names();
/// The version of a preset's values (bumped whenever they change); throws like preset().
int preset_version(const std::string& name);

/// One clip's curve under `options` (curve kind, joints mapped through options.joint_map, heading, joint weights, unit
/// length) on `range` of `motion`; `file` names the clip in messages (and marks BVH clips by its
/// name). build_curves builds every clip with it, after resolving the joints across the clips.
/// `mirrored`: the curve of the mirrored clip (mocap/mirror.hpp), as build_mirrored_curves builds it.
curve::DiscreteCurve study_curve(const mocap::Skeleton& skeleton, const mocap::Motion& motion,
                                 const mocap::FrameRange& range, const StudyOptions& options,
                                 const std::string& file = "", bool mirrored = false);

/// One clip: its texts (file names for messages) and frame range. A BVH clip has its file in
/// amc_file/amc_text (mocap/clip_source.hpp: the format follows the name) and asf_file "-".
struct MotionSource {
  std::string name;      ///< e.g. "16_05.amc"
  std::string label;
  std::string asf_file, asf_text;
  std::string amc_file, amc_text;
  mocap::FrameRange range;  ///< {0, 0} (the default): the whole file
  /// Frames per second of the recording; 0 (the default) = the file's own (BVH `Frame Time`),
  /// or kAcclaimFramesPerSecond for AMC files, which do not state it.
  double frames_per_second = 0.0;
  /// Where the clip was listed, for messages ("M.tsv:5", a manifest's file and line); empty: nowhere.
  std::string origin;
};

/// The frame rate assumed for AMC files (CMU's capture rate).
inline constexpr double kAcclaimFramesPerSecond = 120.0;

/// A clip's frame rate: `given` when > 0 (MotionSource::frames_per_second), else the file's own
/// (`file_rate`, a BVH file's Frame Time), else kAcclaimFramesPerSecond. Its durations for the
/// resolution policy are (frames - 1) / this.
double clip_frame_rate(double file_rate, double given = 0.0);

/// Parses every clip (each distinct ASF text once, only the frames of its range:
/// mocap::parse_amc_frames) and builds its curve. Errors name the clip and file. With `seconds`,
/// also gives each curve's duration ((samples - 1) / frame rate), which the resolution policy
/// (align/resolution_policy.hpp) uses to treat clips of different frame rates alike. `threads`
/// (core/parallel_for.hpp) parses and builds the clips in parallel; the curves and the error
/// reported (the first bad clip's, in order) do not depend on it.
std::vector<curve::DiscreteCurve> build_curves(const std::vector<MotionSource>& motions,
                                               const StudyOptions& options, std::vector<double>* seconds = nullptr,
                                               int threads = 1);

/// The joints build_curves uses with `options` for these skeletons (one per clip, `files` name
/// them): `options.joints`, narrowed to those every skeleton maps with joints_available (under
/// `mirror`, to those whose mirror partners are kept too).
std::vector<std::string> study_joints(const std::vector<const mocap::Skeleton*>& skeletons,
                                      const std::vector<std::string>& files, const StudyOptions& options);

/// The pair distance of a study, with each curve's per-curve work done once at construction
/// (DP: align::prepare_curve; log-signature: the normalised log-signature). `pair(i, j)` for
/// i < j is the value distance_matrix() puts at (i, j), bit for bit; it is safe to call from
/// several threads. `names` (one per curve) is needed only with first_curve_by_name; `seconds`
/// (one per curve, from build_curves; empty = unknown) goes to the resolution policy; `mirrored`
/// (build_mirrored_curves of the same clips) is needed only with options.mirror. It keeps its
/// own copies of what it needs (the curves may go after construction). `threads` (core/
/// parallel_for.hpp) computes the log-signatures or prepares the DP curves in parallel; the
/// values do not depend on it.
class StudyPairs {
 public:
  StudyPairs(const std::vector<curve::DiscreteCurve>& curves, const StudyOptions& options,
             const std::vector<std::string>& names = {}, const std::vector<double>& seconds = {},
             const std::vector<curve::DiscreteCurve>& mirrored = {}, int threads = 1);
  int size() const { return n_; }
  double operator()(int i, int j) const;

 private:
  int n_ = 0;
  StudyOptions options_;
  std::vector<std::string> names_;
  std::vector<align::PreparedCurve> prepared_;  // DP; with mirror, the mirrors follow at n..2n-1
  std::vector<VectorXd> unit_features_;         // log-signature; likewise
  double between(int a, int b) const;           // indices into prepared_ / unit_features_
};

/// The curves of the mirrored clips (mocap/mirror.hpp), built like build_curves.
std::vector<curve::DiscreteCurve> build_mirrored_curves(const std::vector<MotionSource>& motions,
                                                        const StudyOptions& options, int threads = 1);

/// The distance matrix of the curves under `options` (DP: each curve prepared once, then
/// align::align_prepared per pair at the resolution policy's common sample count; log-signature:
/// one log-signature per curve, then (4.28)). `names`, `seconds` and `mirrored` as for StudyPairs.
RowMatrix distance_matrix(const std::vector<curve::DiscreteCurve>& curves, const StudyOptions& options,
                          const analysis::DistanceMatrixOptions& matrix = {},
                          const std::vector<std::string>& names = {}, const std::vector<double>& seconds = {},
                          const std::vector<curve::DiscreteCurve>& mirrored = {});

/// build_curves (and build_mirrored_curves when options.mirror) then distance_matrix, with the
/// motions' names and durations.
RowMatrix motion_distance_matrix(const std::vector<MotionSource>& motions, const StudyOptions& options,
                                 const analysis::DistanceMatrixOptions& matrix = {});

}  // namespace lieshape::study
