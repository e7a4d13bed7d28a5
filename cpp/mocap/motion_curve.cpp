#include "mocap/motion_curve.hpp"

#include <set>

#include "core/error.hpp"

namespace lieshape::mocap {

using curve::DiscreteCurve;
using lie::GroupKind;
using lie::ProductElement;
using lie::ProductGroup;

void check_frame_range(const FrameRange& range, int frames, const std::string& what) {
  if (frames < 2)
    throw InvalidArgument(what + ": the clip has " + std::to_string(frames) + (frames == 1 ? " frame" : " frames") +
                          "; a motion curve needs at least 2");
  if (range.start < 0 || range.end > frames || range.end - range.start < 2)
    throw InvalidArgument(what + ": frame range [" + std::to_string(range.start) + ", " +
                          std::to_string(range.end) + ") is not a range of >= 2 frames within [0, " +
                          std::to_string(frames) + ")");
}

std::vector<std::string> default_curve_joints(const Skeleton& skeleton) {
  std::vector<std::string> names;
  for (const Bone& b : skeleton.bones) {
    bool rotates = false;
    for (Dof d : b.dofs) rotates = rotates || is_rotation(d);
    if (rotates) names.push_back(b.name);
  }
  return names;
}

const std::vector<std::string>& thesis_joint_names() {
  static const std::vector<std::string> names = {
      "ltibia",   "root",      "lfoot",     "upperback", "rfoot",     "head",     "rradius",
      "rfemur",   "lfemur",    "lradius",   "lwrist",    "rtibia",    "lowerneck", "thorax",
      "lclavicle", "rclavicle", "upperneck", "lowerback", "rhumerus",  "lhumerus", "rwrist"};
  return names;
}

std::vector<std::string> thesis_slot_joints() {
  std::vector<std::string> slots = {""};
  for (const std::string& j : thesis_joint_names()) slots.push_back(j);
  slots.push_back("");
  return slots;
}

namespace {

std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : " ") + n;
  return escape(out, 400);
}

std::vector<int> resolve_joints(const Skeleton& skeleton, const std::vector<std::string>& wanted,
                                const char* what) {
  const std::vector<std::string> names = wanted.empty() ? default_curve_joints(skeleton) : wanted;
  if (names.empty()) throw InvalidArgument(std::string(what) + ": no joints selected");
  std::vector<int> idx;
  std::set<int> seen;
  for (const std::string& n : names) {
    const int i = skeleton.find_bone(n);
    if (i < 0) {
      std::string have;
      for (const Bone& b : skeleton.bones) have += (have.empty() ? "" : " ") + b.name;
      throw InvalidArgument(std::string(what) + ": the skeleton has no joint " + quote(n) +
                            " (the joint list asks for: " + join_names(names) +
                            "; the skeleton has: " + escape(have, 400) +
                            "; choose joints with --joints in the CLI or the 'joints' option in the package)");
    }
    if (!seen.insert(i).second)
      throw InvalidArgument(std::string(what) + ": joint " + quote(n) + " selected twice");
    idx.push_back(i);
  }
  return idx;
}

void check_inputs(const Skeleton& skeleton, const Motion& motion, const FrameRange& range,
                  const char* what) {
  check_motion_matches(skeleton, motion, what);
  check_frame_range(range, motion.frames(), what);
}

}  // namespace

DiscreteCurve joint_rotation_curve(const Skeleton& skeleton, const Motion& motion,
                                   const FrameRange& range, const RotationCurveOptions& options) {
  check_inputs(skeleton, motion, range, "joint rotations");
  const std::vector<int> joints = resolve_joints(skeleton, options.joints, "joint rotations");
  const ProductGroup group{GroupKind::SO3, static_cast<int>(joints.size())};
  std::vector<ProductElement> points;
  points.reserve(static_cast<size_t>(range.size()));
  for (int f = range.start; f < range.end; ++f) {
    ProductElement g(group);
    const auto values = motion.frame(f);
    for (size_t i = 0; i < joints.size(); ++i) {
      const Bone& bone = skeleton.bones[static_cast<size_t>(joints[i])];
      const double* v = values.data() + motion.offsets[static_cast<size_t>(joints[i])];
      g.rotation(static_cast<int>(i)) =
          options.rotation == JointRotation::Local ? local_rotation(bone, v) : amc_rotation(bone, v);
    }
    points.push_back(std::move(g));
  }
  return DiscreteCurve::uniform(group, std::move(points));
}

DiscreteCurve thesis_rotation_curve(const Skeleton& skeleton, const Motion& motion,
                                    const FrameRange& range) {
  check_inputs(skeleton, motion, range, "thesis joint rotations");
  const std::vector<int> joints = resolve_joints(skeleton, thesis_joint_names(), "thesis joint rotations");
  const ProductGroup group{GroupKind::SO3, kThesisSlots};
  std::vector<ProductElement> points;
  points.reserve(static_cast<size_t>(range.size()));
  for (int f = range.start; f < range.end; ++f) {
    ProductElement g(group);  // slots 0 and 22 stay the identity
    const auto values = motion.frame(f);
    for (size_t i = 0; i < joints.size(); ++i) {
      const Bone& bone = skeleton.bones[static_cast<size_t>(joints[i])];
      g.rotation(static_cast<int>(i) + 1) =
          amc_rotation(bone, values.data() + motion.offsets[static_cast<size_t>(joints[i])]);
    }
    points.push_back(std::move(g));
  }
  return curve::right_translate_to_identity(DiscreteCurve::uniform(group, std::move(points)));
}

DiscreteCurve joint_pose_curve(const Skeleton& skeleton, const Motion& motion,
                               const FrameRange& range, const PoseCurveOptions& options) {
  check_inputs(skeleton, motion, range, "joint poses");
  const std::vector<int> joints = resolve_joints(skeleton, options.joints, "joint poses");
  const ProductGroup group{GroupKind::SE3, static_cast<int>(joints.size())};
  FkOptions fk;
  fk.length_scale = options.length_scale;
  std::vector<ProductElement> points;
  points.reserve(static_cast<size_t>(range.size()));
  for (int f = range.start; f < range.end; ++f) {
    const std::vector<BonePose> poses = forward_kinematics(skeleton, motion.frame(f), fk);
    ProductElement g(group);
    for (size_t i = 0; i < joints.size(); ++i) {
      const BonePose& p = poses[static_cast<size_t>(joints[i])];
      g.rotation(static_cast<int>(i)) = p.rotation;
      g.translation(static_cast<int>(i)) = p.start;
    }
    points.push_back(std::move(g));
  }
  return DiscreteCurve::uniform(group, std::move(points));
}

}  // namespace lieshape::mocap
